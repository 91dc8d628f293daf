// The motion-code link and the C3024Bus over both links (fake port, fake clock).
#include "stride/hal/c3024/motion_code_link.h"

#include <gtest/gtest.h>

#include <vector>

#include "core_errors.h"
#include "fake_serial.h"
#include "stride/hal/c3024/c3024_bus.h"

namespace stride::hal::c3024 {
namespace {

using hal::test::FakeClock;
using hal::test::FakePort;

class MotionCodeLinkTest : public stride::test::CoreTest {
 protected:
  MotionCodeLinkTest()
      : port_(clock_, [this](const std::uint8_t* d, std::size_t n) {
          std::vector<std::uint8_t> out;
          for (std::size_t k = 0; k < n; ++k) {
            received_.push_back(d[k]);
            if (noise_) out.push_back(0x00);
            if (ignore_ > 0) {
              --ignore_;
              continue;
            }
            out.push_back(d[k]);
          }
          return out;
        }) {
    config_.kind = LinkKind::kMotionCode;
    config_.reply_timeout_ms = 100;
    config_.retries = 1;
    config_.torque_off_code = 99;
  }

  FakeClock clock_;
  FakePort port_;
  LinkConfig config_;
  std::vector<std::uint8_t> received_;
  int ignore_ = 0;
  bool noise_ = false;
};

TEST_F(MotionCodeLinkTest, EchoAcknowledges) {
  MotionCodeLink link(port_, clock_, config_);
  ASSERT_EQ(link.play(12), Status::kOk);
  EXPECT_EQ(received_, std::vector<std::uint8_t>{12});
  EXPECT_EQ(link.counters().sent, 1u);
}

TEST_F(MotionCodeLinkTest, BusyBoardIsRetriedThenReported) {
  MotionCodeLink link(port_, clock_, config_);
  ignore_ = 1;
  ASSERT_EQ(link.play(3), Status::kOk);
  EXPECT_EQ(link.counters().retries, 1u);
  EXPECT_EQ(link.counters().timeouts, 1u);
  ignore_ = 2;
  expect_core_error(Status::kTimeout);
  EXPECT_EQ(link.play(4), Status::kTimeout);
  EXPECT_EQ(link.counters().failures, 1u);
  EXPECT_EQ(link.counters().sent, 1u);
}

TEST_F(MotionCodeLinkTest, OtherBytesAreNotAnEcho) {
  MotionCodeLink link(port_, clock_, config_);
  noise_ = true;
  ASSERT_EQ(link.play(7), Status::kOk);
  EXPECT_EQ(link.counters().wrong_echo, 1u);
  port_.rx.push_back(7);  // a stale echo must not acknowledge the next code
  port_.rx.push_back(8);
  noise_ = false;
  ignore_ = 2;
  expect_core_error(Status::kTimeout);
  EXPECT_EQ(link.play(7), Status::kTimeout);
}

TEST_F(MotionCodeLinkTest, CodeAboveMaximumIsRefused) {
  MotionCodeLink link(port_, clock_, config_);
  expect_core_error(Status::kOutOfRange);
  EXPECT_EQ(link.play(200), Status::kOutOfRange);
  EXPECT_TRUE(received_.empty());
}

TEST_F(MotionCodeLinkTest, BusOverMotionCodesAnswersNotSupportedForTargets) {
  C3024Bus bus(port_, clock_, config_);
  JointArray<float> targets{};
  JointArray<ServoStatus> status{};
  EXPECT_EQ(bus.set_targets(targets, 10), Status::kNotSupported);
  EXPECT_EQ(bus.read_status(status), Status::kNotSupported);
  EXPECT_EQ(bus.set_torque(true), Status::kNotSupported);  // no torque_on_code configured
  EXPECT_EQ(bus.set_torque(false), Status::kOk);           // plays code 99
  EXPECT_EQ(received_, std::vector<std::uint8_t>{99});
  EXPECT_EQ(bus.play_motion(5), Status::kOk);
  EXPECT_FALSE(bus.supports_targets());
  C3024TiltSensor tilt_sensor(bus);
  Tilt tilt;
  EXPECT_EQ(tilt_sensor.read(tilt), Status::kNotSupported);
}

TEST_F(MotionCodeLinkTest, BusOverStreamingRefusesMotionCodes) {
  config_.kind = LinkKind::kStreaming;
  C3024Bus bus(port_, clock_, config_);
  EXPECT_TRUE(bus.supports_targets());
  EXPECT_EQ(bus.play_motion(5), Status::kNotSupported);
  EXPECT_TRUE(received_.empty());
}

TEST(LinkConfig, Validation) {
  LinkConfig c;
  EXPECT_TRUE(valid(c));
  c.baud = 12345;
  EXPECT_FALSE(valid(c));
  c.baud = 115200;
  c.reply_timeout_ms = 0;
  EXPECT_FALSE(valid(c));
  c.reply_timeout_ms = 10;
  c.retries = 11;
  EXPECT_FALSE(valid(c));
}

}  // namespace
}  // namespace stride::hal::c3024
