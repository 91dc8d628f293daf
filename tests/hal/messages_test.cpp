// Payloads of the streaming link: round trips within the wire's quantum, ranges, malformed input.
#include "stride/hal/c3024/messages.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core_errors.h"
#include "stride/hal/c3024/link_config.h"

namespace stride::hal::c3024 {
namespace {

class MessagesTest : public stride::test::CoreTest {};

TEST_F(MessagesTest, SetTargetsRoundTripsWithinHalfAQuantum) {
  JointArray<float> target{};
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    target[j] = -3.2f + 6.4f * static_cast<float>(j) / static_cast<float>(kNumJoints - 1);
  }
  Frame frame;
  ASSERT_EQ(make_set_targets(target, 480, frame), Status::kOk);
  EXPECT_EQ(frame.length, 50);
  EXPECT_EQ(frame.payload[0], 480 & 0xFF);  // little-endian move time
  EXPECT_EQ(frame.payload[1], 480 >> 8);
  JointArray<float> back{};
  std::uint16_t move_time_ms = 0;
  ASSERT_EQ(parse_set_targets(frame, back, move_time_ms), Status::kOk);
  EXPECT_EQ(move_time_ms, 480);
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    EXPECT_NEAR(back[j], target[j], 0.5e-4f + 1e-6f) << kJointNames[j];
  }
}

TEST_F(MessagesTest, AngleRangeIsPlusMinus3Point2767Rad) {
  std::int16_t wire = 0;
  EXPECT_EQ(angle_to_wire(3.2767f, wire), Status::kOk);
  EXPECT_EQ(wire, 32767);
  EXPECT_EQ(angle_to_wire(-3.2767f, wire), Status::kOk);
  EXPECT_EQ(wire, -32767);
  EXPECT_EQ(angle_to_wire(3.3f, wire), Status::kOutOfRange);
  EXPECT_EQ(angle_to_wire(std::numeric_limits<float>::quiet_NaN(), wire), Status::kOutOfRange);
  EXPECT_EQ(wire, -32767);  // untouched
  EXPECT_EQ(angle_to_wire(std::numeric_limits<float>::infinity(), wire), Status::kOutOfRange);
}

TEST_F(MessagesTest, UnencodableTargetLeavesFrameUntouched) {
  JointArray<float> target{};
  target[index(Joint::kLeftKnee)] = 4.0f;
  Frame frame;
  frame.command = 0x33;
  expect_core_error(Status::kOutOfRange);
  EXPECT_EQ(make_set_targets(target, 0, frame), Status::kOutOfRange);
  EXPECT_EQ(frame.command, 0x33);
}

TEST_F(MessagesTest, StatusReplyRoundTrips) {
  JointArray<ServoStatus> status{};
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    status[j].position_rad = 0.1f * static_cast<float>(j) - 1.0f;
    status[j].responding = j % 3 != 0;
    status[j].torque_on = j % 2 == 0;
    status[j].torque_nm = 0.25f * static_cast<float>(j) - 2.9f;
  }
  status[5].torque_nm = 100.0f;  // saturates at 127 units
  Frame frame;
  make_status_reply(status, frame);
  EXPECT_EQ(frame.length, 96);
  JointArray<ServoStatus> back{};
  ASSERT_EQ(parse_status_reply(frame, back), Status::kOk);
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    EXPECT_NEAR(back[j].position_rad, status[j].position_rad, 0.6e-4f);
    EXPECT_EQ(back[j].responding, status[j].responding);
    EXPECT_EQ(back[j].torque_on, status[j].torque_on);
    if (j != 5) {
      EXPECT_NEAR(back[j].torque_nm, status[j].torque_nm, 0.0125f + 1e-5f);
    }
  }
  EXPECT_NEAR(back[5].torque_nm, 127 * kLoadUnitNm, 1e-5f);
}

TEST_F(MessagesTest, MalformedPayloadsAreCorrupt) {
  Frame frame;
  make_set_torque(true, frame);
  bool on = false;
  ASSERT_EQ(parse_set_torque(frame, on), Status::kOk);
  EXPECT_TRUE(on);
  frame.payload[0] = 2;
  EXPECT_EQ(parse_set_torque(frame, on), Status::kCorrupt);
  JointArray<ServoStatus> status{};
  make_status_reply(status, frame);
  frame.length = 95;
  EXPECT_EQ(parse_status_reply(frame, status), Status::kCorrupt);
  PingInfo info;
  make_ping_reply({kProtocolVersion, 24, 1, 2}, frame);
  ASSERT_EQ(parse_ping_reply(frame, info), Status::kOk);
  EXPECT_EQ(info.servo_count, 24);
  EXPECT_EQ(info.firmware_minor, 2);
  frame.command = reply_to(Command::kReadStatus);
  EXPECT_EQ(parse_ping_reply(frame, info), Status::kCorrupt);
}

TEST_F(MessagesTest, TiltReplyRoundTrips) {
  Frame frame;
  make_tilt_reply({0.1234f, -0.5f}, frame);
  EXPECT_EQ(frame.length, 4);
  Tilt tilt;
  ASSERT_EQ(parse_tilt_reply(frame, tilt), Status::kOk);
  EXPECT_NEAR(tilt.roll_rad, 0.1234f, 0.6e-4f);
  EXPECT_NEAR(tilt.pitch_rad, -0.5f, 0.6e-4f);
  frame.length = 3;
  EXPECT_EQ(parse_tilt_reply(frame, tilt), Status::kCorrupt);
}

TEST_F(MessagesTest, WireTimeAt8N1) {
  // 57-byte SET_TARGETS frame: 570 bit times.
  EXPECT_EQ(wire_time_us(57, 9600), 59375u);
  EXPECT_EQ(wire_time_us(57, 115200), 4948u);
  EXPECT_EQ(frame_bytes(kSetTargetsPayloadBytes), 57u);
  EXPECT_EQ(frame_bytes(kStatusPayloadBytes), 103u);
}

}  // namespace
}  // namespace stride::hal::c3024
