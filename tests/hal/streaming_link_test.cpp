// StreamingLink over a fake port with a scripted board: every command, retries after lost and
// corrupted replies, stale replies skipped, NAKs and dead lines reported, counters exact.
#include "stride/hal/c3024/streaming_link.h"

#include <gtest/gtest.h>

#include <vector>

#include "core_errors.h"
#include "fake_serial.h"

namespace stride::hal::c3024 {
namespace {

using hal::test::FakeClock;
using hal::test::FakePort;

// A minimal board: decodes requests and answers as the firmware would, with scripted faults.
struct ScriptedBoard {
  FrameDecoder decoder;
  JointArray<float> targets{};
  std::uint16_t move_time_ms = 0;
  bool torque = false;
  int executed_set_targets = 0;
  int drop_replies = 0;      // drop the next N replies
  int corrupt_replies = 0;   // flip a payload bit in the next N replies
  bool stale_first = false;  // send a reply with the wrong seq before the right one
  bool nak_next = false;
  std::uint8_t last_seq = 0;

  std::vector<std::uint8_t> on_bytes(const std::uint8_t* data, std::size_t size) {
    std::vector<std::uint8_t> out;
    Frame request;
    for (std::size_t n = 0; n < size; ++n) {
      EXPECT_EQ(decoder.push(data[n]), Status::kOk);
      while (decoder.next(request)) answer(request, out);
    }
    return out;
  }

  void emit(const Frame& reply, std::vector<std::uint8_t>& out) {
    std::uint8_t bytes[kMaxFrameBytes];
    std::size_t size = 0;
    EXPECT_EQ(encode_frame(reply, bytes, sizeof bytes, size), Status::kOk);
    if (drop_replies > 0) {
      --drop_replies;
      return;
    }
    if (corrupt_replies > 0) {
      --corrupt_replies;
      bytes[size - 3] ^= 0x10;
    }
    out.insert(out.end(), bytes, bytes + size);
  }

  void answer(const Frame& request, std::vector<std::uint8_t>& out) {
    Frame reply;
    reply.seq = request.seq;
    if (nak_next) {
      nak_next = false;
      make_nak(request.command, NakCode::kBadValue, reply);
      emit(reply, out);
      return;
    }
    switch (static_cast<Command>(request.command)) {
      case Command::kPing: make_ping_reply({kProtocolVersion, 24, 0, 3}, reply); break;
      case Command::kSetTargets:
        if (request.seq != last_seq) {  // a retransmission is acknowledged, not re-executed
          EXPECT_EQ(parse_set_targets(request, targets, move_time_ms), Status::kOk);
          ++executed_set_targets;
        }
        make_ack(Command::kSetTargets, reply);
        break;
      case Command::kSetTorque:
        EXPECT_EQ(parse_set_torque(request, torque), Status::kOk);
        make_ack(Command::kSetTorque, reply);
        break;
      case Command::kReadStatus: {
        JointArray<ServoStatus> status{};
        for (std::size_t j = 0; j < kNumJoints; ++j) {
          status[j] = {true, torque, targets[j], 0.1f};
        }
        make_status_reply(status, reply);
        break;
      }
      default: make_nak(request.command, NakCode::kUnknownCommand, reply); break;
    }
    last_seq = request.seq;
    if (stale_first) {
      stale_first = false;
      Frame stale = reply;
      stale.seq = static_cast<std::uint8_t>(request.seq + 100);
      emit(stale, out);
    }
    emit(reply, out);
  }
};

class StreamingLinkTest : public stride::test::CoreTest {
 protected:
  StreamingLinkTest()
      : port_(clock_,
              [this](const std::uint8_t* d, std::size_t n) { return board_.on_bytes(d, n); }),
        link_(port_, clock_, config()) {}

  static LinkConfig config() {
    LinkConfig c;
    c.kind = LinkKind::kStreaming;
    c.baud = 115200;
    c.reply_timeout_ms = 20;
    c.retries = 2;
    return c;
  }

  JointArray<float> pose() const {
    JointArray<float> t{};
    for (std::size_t j = 0; j < kNumJoints; ++j) t[j] = 0.01f * static_cast<float>(j);
    return t;
  }

  FakeClock clock_;
  ScriptedBoard board_;
  FakePort port_;
  StreamingLink link_;
};

TEST_F(StreamingLinkTest, EveryCommandWorksOnACleanLine) {
  PingInfo info;
  ASSERT_EQ(link_.ping(info), Status::kOk);
  EXPECT_EQ(info.servo_count, 24);
  ASSERT_EQ(link_.set_torque(true), Status::kOk);
  EXPECT_TRUE(board_.torque);
  ASSERT_EQ(link_.set_targets(pose(), 120), Status::kOk);
  EXPECT_EQ(board_.move_time_ms, 120);
  EXPECT_NEAR(board_.targets[23], 0.23f, 1e-4f);
  JointArray<ServoStatus> status{};
  ASSERT_EQ(link_.read_status(status), Status::kOk);
  EXPECT_TRUE(status[3].torque_on);
  EXPECT_NEAR(status[10].position_rad, 0.10f, 1e-4f);
  const LinkCounters c = link_.counters();
  EXPECT_EQ(c.requests, 4u);
  EXPECT_EQ(c.completed, 4u);
  EXPECT_EQ(c.timeouts + c.retries + c.crc_errors + c.resyncs + c.stale_replies, 0u);
}

TEST_F(StreamingLinkTest, LostReplyIsRetriedWithTheSameSeqAndExecutedOnce) {
  board_.drop_replies = 1;
  ASSERT_EQ(link_.set_targets(pose(), 40), Status::kOk);
  EXPECT_EQ(board_.executed_set_targets, 1);
  const LinkCounters c = link_.counters();
  EXPECT_EQ(c.timeouts, 1u);
  EXPECT_EQ(c.retries, 1u);
  EXPECT_EQ(c.completed, 1u);
}

TEST_F(StreamingLinkTest, CorruptedReplyIsCountedAndRetried) {
  board_.corrupt_replies = 2;
  JointArray<ServoStatus> status{};
  ASSERT_EQ(link_.read_status(status), Status::kOk);
  const LinkCounters c = link_.counters();
  EXPECT_EQ(c.crc_errors, 2u);
  EXPECT_EQ(c.retries, 2u);
  EXPECT_GE(c.resyncs, 1u);
}

TEST_F(StreamingLinkTest, StaleReplyIsSkipped) {
  board_.stale_first = true;
  ASSERT_EQ(link_.set_torque(false), Status::kOk);
  EXPECT_EQ(link_.counters().stale_replies, 1u);
  EXPECT_EQ(link_.counters().retries, 0u);
}

TEST_F(StreamingLinkTest, SilentBoardIsATimeoutAfterAllRetries) {
  board_.drop_replies = 3;
  const std::uint64_t start_us = clock_.now_us();
  expect_core_error(Status::kTimeout);
  EXPECT_EQ(link_.set_targets(pose(), 40), Status::kTimeout);
  const LinkCounters c = link_.counters();
  EXPECT_EQ(c.timeouts, 3u);
  EXPECT_EQ(c.failures, 1u);
  EXPECT_EQ(c.completed, 0u);
  // Three attempts, each bounded by reply_timeout + the wire time of request and longest reply.
  const std::uint32_t wire_ms = (wire_time_us(57 + 103, 115200) + 999) / 1000;
  EXPECT_EQ(wire_ms, 14u);
  EXPECT_LE(clock_.now_us() - start_us, 3u * (20u + wire_ms) * 1000u);
  EXPECT_GE(clock_.now_us() - start_us, 3u * 20u * 1000u);
  EXPECT_EQ(port_.written.size(), 3u * 57u);  // the same frame three times
}

TEST_F(StreamingLinkTest, NakIsReportedNotRetried) {
  board_.nak_next = true;
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(link_.set_torque(true), Status::kInvalidArgument);
  EXPECT_EQ(link_.counters().naks, 1u);
  EXPECT_EQ(port_.written.size(), 8u);
}

TEST_F(StreamingLinkTest, DeadLineIsAnIoError) {
  port_.fail_writes = true;
  expect_core_error(Status::kIoError);
  EXPECT_EQ(link_.set_torque(true), Status::kIoError);
  EXPECT_EQ(link_.counters().io_errors, 1u);
}

TEST_F(StreamingLinkTest, UnencodableTargetsNeverReachTheLine) {
  JointArray<float> bad = pose();
  bad[0] = 10.0f;
  expect_core_error(Status::kOutOfRange);
  EXPECT_EQ(link_.set_targets(bad, 0), Status::kOutOfRange);
  EXPECT_TRUE(port_.written.empty());
}

}  // namespace
}  // namespace stride::hal::c3024
