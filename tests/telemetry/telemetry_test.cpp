// LCM telemetry: every channel's type round-trips over memq:// (subscribe first, handleTimeout),
// a file:// log is read back message by message with LCM's own event-log reader (stamped by
// LCM's clock or by the caller's), encoding
// allocates nothing, and a bad URL is one clear error. Never a multicast address.
#include "stride/host/telemetry.h"

#include <gtest/gtest.h>
#include <lcm/eventlog.h>

#include <unistd.h>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "allocation_guard.h"
#include "stride/decision_t.hpp"
#include "stride/heading_t.hpp"
#include "stride/host/error.h"
#include "stride/imu_t.hpp"
#include "stride/plan_t.hpp"
#include "stride/servo_cmd_t.hpp"
#include "stride/truth_t.hpp"
#include "stride/vision_t.hpp"

namespace stride::host {
namespace {

vision_t make_vision(int n) {
  vision_t m{};
  m.utime = 1000 + n;
  m.frame_number = n;
  m.line_found = true;
  m.line_offset_m = 0.01f * static_cast<float>(n);
  m.blob_used = 2;
  m.blob_box_px[1][3] = static_cast<int16_t>(n);
  m.blob_lambda[7] = 0.5f;
  return m;
}

servo_cmd_t make_servo(int n) {
  servo_cmd_t m{};
  m.utime = 2000 + n;
  for (int j = 0; j < 24; ++j) m.target_rad[j] = 0.001f * static_cast<float>(j + n);
  m.move_time_ms = 40;
  m.motion_code = -1;
  m.link = servo_cmd_t::LINK_STREAMING;
  m.retries = n;
  return m;
}

template <typename T>
std::vector<std::uint8_t> encoded(const T& m) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(m.getEncodedSize()));
  EXPECT_EQ(m.encode(bytes.data(), 0, static_cast<int>(bytes.size())), m.getEncodedSize());
  return bytes;
}

struct Received {
  std::map<std::string, std::vector<std::vector<std::uint8_t>>> by_channel;
  void handle(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    const auto* data = static_cast<const std::uint8_t*>(rbuf->data);
    by_channel[channel].emplace_back(data, data + rbuf->data_size);
  }
};

TEST(Telemetry, TheHeadingRoundTripsOverMemq) {
  Telemetry telemetry("memq://");
  Received received;
  telemetry.lcm()->subscribe(kChannelHeading, &Received::handle, &received);
  heading_t heading{};
  heading.utime = 120000;
  heading.yaw_rate_rad_s = -0.25f;
  heading.bias_rad_s = 0.01f;
  heading.heading_rad = 1.5f;
  heading.valid = true;
  ASSERT_TRUE(telemetry.publish(kChannelHeading, heading));
  for (int n = 0; n < 20 && received.by_channel.empty(); ++n) telemetry.lcm()->handleTimeout(50);
  ASSERT_EQ(received.by_channel.size(), 1u);
  heading_t h{};
  const auto& hb = received.by_channel[kChannelHeading].at(0);
  ASSERT_EQ(h.decode(hb.data(), 0, static_cast<int>(hb.size())), static_cast<int>(hb.size()));
  EXPECT_EQ(h.utime, 120000);
  EXPECT_FLOAT_EQ(h.yaw_rate_rad_s, -0.25f);
  EXPECT_FLOAT_EQ(h.heading_rad, 1.5f);
  EXPECT_TRUE(h.valid);
  EXPECT_EQ(heading.getEncodedSize(), 30);
}

TEST(Telemetry, EveryChannelRoundTripsOverMemq) {
  Telemetry telemetry("memq://");
  Received received;
  const char* channels[] = {kChannelVision,   kChannelDecision, kChannelPlan,
                            kChannelServoCmd, kChannelImu,      kChannelTruth};
  for (const char* channel : channels) {
    telemetry.lcm()->subscribe(channel, &Received::handle, &received);  // subscribe first
  }
  decision_t decision{};
  decision.action = decision_t::ACTION_TURN_LEFT;
  decision.warning = true;
  decision.line_offset_m = -0.2f;
  plan_t plan{};
  plan.length = 3;
  plan.motion_id[2] = 5;
  plan.total_energy = 12.5f;
  imu_t imu{};
  imu.roll_rad = 0.05f;
  truth_t truth{};
  truth.x_m = 1.25;
  truth.off_track = true;
  ASSERT_TRUE(telemetry.publish(kChannelVision, make_vision(3)));
  ASSERT_TRUE(telemetry.publish(kChannelDecision, decision));
  ASSERT_TRUE(telemetry.publish(kChannelPlan, plan));
  ASSERT_TRUE(telemetry.publish(kChannelServoCmd, make_servo(4)));
  ASSERT_TRUE(telemetry.publish(kChannelImu, imu));
  ASSERT_TRUE(telemetry.publish(kChannelTruth, truth));
  for (int n = 0; n < 20 && received.by_channel.size() < 6; ++n) telemetry.lcm()->handleTimeout(50);
  ASSERT_EQ(received.by_channel.size(), 6u);

  vision_t vision{};
  const auto& v = received.by_channel[kChannelVision].at(0);
  ASSERT_EQ(vision.decode(v.data(), 0, static_cast<int>(v.size())), static_cast<int>(v.size()));
  EXPECT_EQ(vision.frame_number, 3);
  EXPECT_EQ(vision.blob_box_px[1][3], 3);
  EXPECT_FLOAT_EQ(vision.blob_lambda[7], 0.5f);
  decision_t d{};
  const auto& db = received.by_channel[kChannelDecision].at(0);
  ASSERT_GT(d.decode(db.data(), 0, static_cast<int>(db.size())), 0);
  EXPECT_EQ(d.action, decision_t::ACTION_TURN_LEFT);
  EXPECT_TRUE(d.warning);
  plan_t p{};
  const auto& pb = received.by_channel[kChannelPlan].at(0);
  ASSERT_GT(p.decode(pb.data(), 0, static_cast<int>(pb.size())), 0);
  EXPECT_EQ(p.motion_id[2], 5);
  EXPECT_FLOAT_EQ(p.total_energy, 12.5f);
  servo_cmd_t s{};
  const auto& sb = received.by_channel[kChannelServoCmd].at(0);
  ASSERT_GT(s.decode(sb.data(), 0, static_cast<int>(sb.size())), 0);
  EXPECT_FLOAT_EQ(s.target_rad[23], 0.027f);
  EXPECT_EQ(s.retries, 4);
  truth_t t{};
  const auto& tb = received.by_channel[kChannelTruth].at(0);
  ASSERT_GT(t.decode(tb.data(), 0, static_cast<int>(tb.size())), 0);
  EXPECT_DOUBLE_EQ(t.x_m, 1.25);
  EXPECT_TRUE(t.off_track);
  EXPECT_EQ(telemetry.published(), 6u);
  EXPECT_EQ(telemetry.errors(), 0u);

  std::printf(
      "[ sizes   ] encoded bytes: vision_t %d, decision_t %d, plan_t %d, servo_cmd_t %d, "
      "imu_t %d, truth_t %d\n",
      make_vision(0).getEncodedSize(), decision.getEncodedSize(), plan.getEncodedSize(),
      make_servo(0).getEncodedSize(), imu.getEncodedSize(), truth.getEncodedSize());
}

TEST(Telemetry, EncodingIntoTheFixedBufferAllocatesNothing) {
  const vision_t vision = make_vision(1);
  const servo_cmd_t servo = make_servo(1);
  alignas(8) std::uint8_t buffer[Telemetry::kBufferBytes];
  int encoded_bytes = 0;
  STRIDE_EXPECT_NO_ALLOCATION(for (int n = 0; n < 100; ++n) {
    encoded_bytes += vision.encode(buffer, 0, vision.getEncodedSize());
    encoded_bytes += servo.encode(buffer, 0, servo.getEncodedSize());
  });
  EXPECT_EQ(encoded_bytes, 100 * (vision.getEncodedSize() + servo.getEncodedSize()));
  EXPECT_LE(static_cast<std::size_t>(vision.getEncodedSize()), Telemetry::kBufferBytes);
}

TEST(Telemetry, FileLogIsReadBackMessageByMessage) {
  const std::string path =
      ::testing::TempDir() + "stride_telemetry_" + std::to_string(::getpid()) + ".lcm";
  std::remove(path.c_str());
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> sent;
  {
    Telemetry telemetry("file://" + path + "?mode=w");
    for (int n = 0; n < 25; ++n) {
      const vision_t v = make_vision(n);
      ASSERT_TRUE(telemetry.publish(kChannelVision, v));
      sent.emplace_back(kChannelVision, encoded(v));
      if (n % 5 == 0) {
        const servo_cmd_t s = make_servo(n);
        ASSERT_TRUE(telemetry.publish(kChannelServoCmd, s));
        sent.emplace_back(kChannelServoCmd, encoded(s));
      }
    }
  }  // closing the LCM instance flushes the log
  lcm_eventlog_t* log = lcm_eventlog_create(path.c_str(), "r");
  ASSERT_NE(log, nullptr);
  std::size_t n = 0;
  std::int64_t last_event = -1;
  std::int64_t last_time = 0;
  while (lcm_eventlog_event_t* event = lcm_eventlog_read_next_event(log)) {
    ASSERT_LT(n, sent.size());
    EXPECT_EQ(std::string(event->channel, static_cast<std::size_t>(event->channellen)),
              sent[n].first)
        << n;
    ASSERT_EQ(event->datalen, sent[n].second.size()) << n;
    const auto* data = static_cast<const std::uint8_t*>(event->data);
    EXPECT_TRUE(std::equal(data, data + event->datalen, sent[n].second.begin())) << n;
    EXPECT_GT(event->eventnum, last_event);
    EXPECT_GE(event->timestamp, last_time);
    last_event = event->eventnum;
    last_time = event->timestamp;
    lcm_eventlog_free_event(event);
    ++n;
  }
  lcm_eventlog_destroy(log);
  EXPECT_EQ(n, sent.size());
  EXPECT_EQ(n, 30u);
  std::remove(path.c_str());
}

TEST(Telemetry, CallerStampedLogCarriesTheCallersTime) {
  const std::string path =
      ::testing::TempDir() + "stride_sim_time_" + std::to_string(::getpid()) + ".lcm";
  std::remove(path.c_str());
  {
    Telemetry telemetry("file://" + path + "?mode=w", EventStamp::kCaller);
    EXPECT_EQ(telemetry.lcm(), nullptr);
    // 100 Hz for 30 simulated seconds, published in a fraction of that wall time.
    for (int tick = 0; tick < 3000; ++tick) {
      telemetry.set_event_utime(std::int64_t{10000} * tick);
      imu_t imu{};
      imu.utime = std::int64_t{10000} * tick;
      ASSERT_TRUE(telemetry.publish(kChannelImu, imu));
    }
    EXPECT_EQ(telemetry.published(), 3000u);
  }
  lcm_eventlog_t* log = lcm_eventlog_create(path.c_str(), "r");
  ASSERT_NE(log, nullptr);
  std::int64_t n = 0;
  while (lcm_eventlog_event_t* event = lcm_eventlog_read_next_event(log)) {
    EXPECT_EQ(event->eventnum, n);
    EXPECT_EQ(event->timestamp, 10000 * n);
    imu_t imu{};
    EXPECT_GT(imu.decode(event->data, 0, static_cast<int>(event->datalen)), 0);
    EXPECT_EQ(imu.utime, event->timestamp);
    lcm_eventlog_free_event(event);
    ++n;
  }
  lcm_eventlog_destroy(log);
  EXPECT_EQ(n, 3000);
  std::remove(path.c_str());
}

TEST(Telemetry, CallerStampedLogThatCannotBeWrittenIsOneClearError) {
  try {
    Telemetry telemetry("file:///nonexistent-dir/run.lcm?mode=w", EventStamp::kCaller);
    FAIL() << "expected Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/run.lcm"), std::string::npos)
        << e.what();
  }
}

TEST(Telemetry, CallerStampedLiveUrlsStillReachSubscribers) {
  Telemetry telemetry("memq://", EventStamp::kCaller);
  ASSERT_NE(telemetry.lcm(), nullptr);
  Received received;
  telemetry.lcm()->subscribe(kChannelImu, &Received::handle, &received);
  ASSERT_TRUE(telemetry.publish(kChannelImu, imu_t{}));
  for (int n = 0; n < 20 && received.by_channel.empty(); ++n) telemetry.lcm()->handleTimeout(50);
  EXPECT_EQ(received.by_channel.count(kChannelImu), 1u);
}

TEST(Telemetry, BadUrlIsOneClearError) {
  try {
    Telemetry telemetry("nosuchprovider://");
    FAIL() << "expected Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("nosuchprovider://"), std::string::npos) << e.what();
  }
}

TEST(Telemetry, LinkCountersGoIntoServoCommands) {
  hal::c3024::LinkCounters c;
  c.requests = 10;
  c.timeouts = 3;
  c.retries = 2;
  c.failures = 1;
  c.crc_errors = 4;
  c.resyncs = 5;
  servo_cmd_t m{};
  fill_link_counters(c, m);
  EXPECT_EQ(m.requests, 10);
  EXPECT_EQ(m.timeouts, 3);
  EXPECT_EQ(m.retries, 2);
  EXPECT_EQ(m.failures, 1);
  EXPECT_EQ(m.crc_errors, 4);
  EXPECT_EQ(m.resyncs, 5);
}

}  // namespace
}  // namespace stride::host
