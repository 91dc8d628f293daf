// The termios back-end and both C3024 links against stride-servo-emu's emulator on a real
// pseudo-terminal, in-process on its own thread: every command, every injected fault recovered or
// reported, no lost command reported as sent, link timing at each baud rate. Every wait is
// bounded by the link's timeouts, so nothing can hang.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "c3024/emulator.h"
#include "stride/hal/c3024/c3024_bus.h"
#include "stride/hal/c3024/streaming_link.h"
#include "stride/hal/linux/monotonic_clock.h"
#include "stride/hal/linux/termios_serial_port.h"

namespace stride::hal::c3024 {
namespace {

using emu::C3024Emulator;
using emu::Fault;
using emu::FaultConfig;

LinkConfig streaming_config(std::uint32_t baud = 115200) {
  LinkConfig c;
  c.kind = LinkKind::kStreaming;
  c.baud = baud;
  c.reply_timeout_ms = 20;
  c.retries = 2;
  return c;
}

JointArray<float> pose(float base) {
  JointArray<float> t{};
  for (std::size_t j = 0; j < kNumJoints; ++j) t[j] = base + 0.001f * static_cast<float>(j);
  return t;
}

// No core-error fixture here: with random faults the number of reported failures is what the
// test measures, so it checks each Status itself.
class C3024PtyTest : public ::testing::Test {
 protected:
  void start(LinkKind kind, std::uint32_t baud, bool pace, FaultConfig faults = {}) {
    emulator_ = std::make_unique<C3024Emulator>(kind, baud, pace, faults);
    emulator_->start();
    ASSERT_EQ(port_.open(emulator_->device_path().c_str(), baud), Status::kOk);
  }
  void TearDown() override {
    port_.close();
    if (emulator_) emulator_->stop();
  }

  MonotonicClock clock_;
  TermiosSerialPort port_;
  std::unique_ptr<C3024Emulator> emulator_;
};

TEST_F(C3024PtyTest, EveryStreamingCommandOverThePty) {
  start(LinkKind::kStreaming, 115200, false);
  C3024Bus bus(port_, clock_, streaming_config());
  StreamingLink link(port_, clock_, streaming_config());
  PingInfo info;
  ASSERT_EQ(link.ping(info), Status::kOk);
  EXPECT_EQ(info.protocol_version, kProtocolVersion);
  EXPECT_EQ(info.servo_count, kNumJoints);
  ASSERT_EQ(bus.set_torque(true), Status::kOk);
  EXPECT_TRUE(emulator_->torque_on());
  const JointArray<float> target = pose(0.2f);
  ASSERT_EQ(bus.set_targets(target, 30), Status::kOk);
  ASSERT_EQ(emulator_->executed().size(), 1u);
  EXPECT_EQ(emulator_->executed()[0].move_time_ms, 30);
  std::this_thread::sleep_for(std::chrono::milliseconds(60));
  JointArray<ServoStatus> status{};
  ASSERT_EQ(bus.read_status(status), Status::kOk);
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    EXPECT_TRUE(status[j].responding);
    EXPECT_TRUE(status[j].torque_on);
    EXPECT_NEAR(status[j].position_rad, target[j], 1e-4f) << kJointNames[j];
  }
  ASSERT_EQ(bus.set_torque(false), Status::kOk);
  EXPECT_FALSE(emulator_->torque_on());
  emulator_->set_tilt({0.05f, -0.12f});
  C3024TiltSensor tilt_sensor(bus);
  Tilt tilt;
  ASSERT_EQ(tilt_sensor.read(tilt), Status::kOk);
  EXPECT_NEAR(tilt.roll_rad, 0.05f, 1e-4f);
  EXPECT_NEAR(tilt.pitch_rad, -0.12f, 1e-4f);
  const LinkCounters c = bus.streaming().counters();
  EXPECT_EQ(c.completed, 5u);
  EXPECT_EQ(c.timeouts + c.crc_errors + c.resyncs + c.stale_replies + c.failures, 0u);
}

TEST_F(C3024PtyTest, EachInjectedFaultIsRecovered) {
  start(LinkKind::kStreaming, 115200, false, FaultConfig{0, 0, 0, 0, 50, 0, 0, -1, 1});
  StreamingLink link(port_, clock_, streaming_config());
  struct Case {
    Fault fault;
    const char* name;
  };
  const Case cases[] = {{Fault::kDrop, "drop"},
                        {Fault::kCorrupt, "corrupt"},
                        {Fault::kTruncate, "truncate"},
                        {Fault::kGarbage, "garbage"},
                        {Fault::kDelay, "delay"}};
  for (const Case& c : cases) {
    const LinkCounters before = link.counters();
    const std::size_t executed_before = emulator_->executed().size();
    emulator_->force({c.fault});
    ASSERT_EQ(link.set_targets(pose(0.1f), 10), Status::kOk) << c.name;
    EXPECT_EQ(emulator_->executed().size(), executed_before + 1) << c.name << ": executed once";
    const LinkCounters after = link.counters();
    if (c.fault == Fault::kGarbage) {
      EXPECT_GT(after.resyncs, before.resyncs) << c.name;  // recovered without a retry
    } else {
      // A delay of 50 ms outlasts one 34 ms attempt (20 ms + wire time) but not two.
      // (At least: a loaded machine may add a spurious timeout, never remove this one.)
      EXPECT_GE(after.retries, before.retries + 1) << c.name;
      EXPECT_GE(after.timeouts, before.timeouts + 1) << c.name;
    }
  }
  const emu::EmulatorStats s = emulator_->stats();
  EXPECT_EQ(s.dropped + s.corrupted + s.truncated + s.garbage_bursts + s.delayed, 5u);
  // Drop, corrupt and truncate are each completed by a retransmission the board answers from its
  // cache without re-executing (the delay case is completed by the late original).
  EXPECT_GE(s.duplicates, 3u);
  EXPECT_EQ(link.counters().failures, 0u);
}

TEST_F(C3024PtyTest, NoLostCommandIsReportedAsSent) {
  FaultConfig faults;
  faults.drop_rate = 0.08;
  faults.corrupt_rate = 0.08;
  faults.truncate_rate = 0.05;
  faults.garbage_rate = 0.05;
  faults.request_byte_loss = 0.002;
  faults.seed = 4242;
  start(LinkKind::kStreaming, 115200, false, faults);
  LinkConfig config = streaming_config();
  config.reply_timeout_ms = 10;
  config.retries = 1;  // few retries, so some commands do fail and must say so
  StreamingLink link(port_, clock_, config);
  const int kCommands = 200;
  std::vector<float> acknowledged;
  int failed = 0;
  for (int n = 0; n < kCommands; ++n) {
    const float marker = 0.001f * static_cast<float>(n);  // joint 0 identifies the command
    const Status status = link.set_targets(pose(marker), 0);
    if (status == Status::kOk) {
      acknowledged.push_back(marker);
    } else {
      EXPECT_TRUE(status == Status::kTimeout || status == Status::kInvalidArgument)
          << to_string(status);
      ++failed;
    }
  }
  const auto executed = emulator_->executed();
  for (float marker : acknowledged) {
    bool found = false;
    for (const emu::Executed& e : executed)
      found = found || std::fabs(e.target_rad[0] - marker) < 5e-5f;
    EXPECT_TRUE(found) << "command " << marker << " acknowledged but never executed";
  }
  const LinkCounters c = link.counters();
  EXPECT_EQ(c.completed, acknowledged.size());
  EXPECT_EQ(c.failures + c.naks, static_cast<std::uint32_t>(failed));
  EXPECT_GT(c.retries, 10u);
  EXPECT_GT(c.crc_errors, 5u);
  EXPECT_GT(acknowledged.size(), 100u);  // about 186 on an idle machine
  std::printf(
      "[ faults  ] %d commands: %zu acknowledged, %d reported failed; link: %u timeouts, "
      "%u retries, %u crc errors, %u resyncs, %u stale; board executed %zu\n",
      kCommands, acknowledged.size(), failed, c.timeouts, c.retries, c.crc_errors, c.resyncs,
      c.stale_replies, executed.size());
}

TEST_F(C3024PtyTest, DeadServoIsReportedNotResponding) {
  FaultConfig faults;
  faults.dead_servo = static_cast<int>(index(Joint::kLeftKnee));
  start(LinkKind::kStreaming, 115200, false, faults);
  StreamingLink link(port_, clock_, streaming_config());
  ASSERT_EQ(link.set_targets(pose(0.3f), 0), Status::kOk);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  JointArray<ServoStatus> status{};
  ASSERT_EQ(link.read_status(status), Status::kOk);
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    EXPECT_EQ(status[j].responding, j != index(Joint::kLeftKnee)) << kJointNames[j];
  }
  EXPECT_NEAR(status[index(Joint::kLeftKnee)].position_rad, 0.0f, 1e-4f);  // it did not move
}

TEST_F(C3024PtyTest, BoardGoneIsAnIoErrorNotAHang) {
  start(LinkKind::kStreaming, 115200, false);
  StreamingLink link(port_, clock_, streaming_config());
  emulator_->stop();  // closes the pty master: the slave sees a hang-up
  const auto t0 = std::chrono::steady_clock::now();
  const Status status = link.set_torque(true);
  const auto elapsed = std::chrono::steady_clock::now() - t0;
  EXPECT_TRUE(status == Status::kIoError || status == Status::kTimeout) << to_string(status);
  EXPECT_LT(elapsed, std::chrono::milliseconds(500));
}

TEST_F(C3024PtyTest, MotionCodesAreEchoedAndPlayed) {
  start(LinkKind::kMotionCode, 9600, true);
  emu::Keyframe k;
  k.angle_rad[index(Joint::kRightKnee)] = 0.5f;
  k.duration_ms = 150;
  emulator_->set_motion(5, {k, k});
  LinkConfig config;
  config.kind = LinkKind::kMotionCode;
  config.reply_timeout_ms = 60;
  config.retries = 0;
  C3024Bus bus(port_, clock_, config);
  ASSERT_EQ(bus.play_motion(5), Status::kOk);
  // Busy for 300 ms: a code sent now is not read by the board, so it is reported, not claimed.
  EXPECT_EQ(bus.play_motion(7), Status::kTimeout);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_NEAR(emulator_->servos()[index(Joint::kRightKnee)].position_rad, 0.5f, 1e-3f);
  ASSERT_EQ(bus.play_motion(7), Status::kOk);  // idle again; 7 is not stored: echoed, no motion
  EXPECT_EQ(emulator_->motions_played(), std::vector<std::uint8_t>{5});
  const emu::EmulatorStats s = emulator_->stats();
  EXPECT_EQ(s.codes_ignored_busy, 1u);
  EXPECT_EQ(s.unknown_codes, 1u);
  JointArray<float> targets{};
  EXPECT_EQ(bus.set_targets(targets, 0), Status::kNotSupported);
}

TEST_F(C3024PtyTest, LostEchoIsRetriedAndReported) {
  start(LinkKind::kMotionCode, 9600, false);
  LinkConfig config;
  config.kind = LinkKind::kMotionCode;
  config.reply_timeout_ms = 30;
  config.retries = 1;
  MotionCodeLink link(port_, clock_, config);
  emulator_->force({Fault::kDrop});
  ASSERT_EQ(link.play(9), Status::kOk);  // unknown code: board idle, answers the retry
  EXPECT_EQ(link.counters().retries, 1u);
  emulator_->force({Fault::kCorrupt});
  ASSERT_EQ(link.play(10), Status::kOk);
  EXPECT_GE(link.counters().wrong_echo, 1u);
}

// Round trip of each command, paced at the wire's speed: the numbers in docs/c3024-protocol.md.
TEST_F(C3024PtyTest, LinkTimingAtEachBaudRate) {
  for (std::uint32_t baud : {9600u, 57600u, 115200u}) {
    port_.close();
    if (emulator_) emulator_->stop();
    start(LinkKind::kStreaming, baud, true);
    LinkConfig config = streaming_config(baud);
    config.reply_timeout_ms = 200;  // measure, do not race the scheduler of a loaded machine
    StreamingLink link(port_, clock_, config);
    const int kRounds = baud == 9600 ? 2 : 5;
    double set_ms = 0;
    double read_ms = 0;
    for (int n = 0; n < kRounds; ++n) {
      auto t0 = std::chrono::steady_clock::now();
      ASSERT_EQ(link.set_targets(pose(0.0f), 0), Status::kOk);
      auto t1 = std::chrono::steady_clock::now();
      JointArray<ServoStatus> status{};
      ASSERT_EQ(link.read_status(status), Status::kOk);
      auto t2 = std::chrono::steady_clock::now();
      set_ms += std::chrono::duration<double, std::milli>(t1 - t0).count() / kRounds;
      read_ms += std::chrono::duration<double, std::milli>(t2 - t1).count() / kRounds;
    }
    const double set_wire_ms = wire_time_us(57 + 7, baud) / 1000.0;
    const double read_wire_ms = wire_time_us(7 + 103, baud) / 1000.0;
    EXPECT_GE(set_ms, set_wire_ms * 0.95) << baud;
    EXPECT_LT(set_ms, set_wire_ms + 200.0) << baud;
    EXPECT_GE(read_ms, read_wire_ms * 0.95) << baud;
    EXPECT_LT(read_ms, read_wire_ms + 200.0) << baud;
    std::printf(
        "[ timing  ] %6u baud: SET_TARGETS %.1f ms (wire %.1f), READ_STATUS %.1f ms "
        "(wire %.1f) -> max %.1f Hz set+read\n",
        baud, set_ms, set_wire_ms, read_ms, read_wire_ms, 1000.0 / (set_ms + read_ms));
  }
}

}  // namespace
}  // namespace stride::hal::c3024
