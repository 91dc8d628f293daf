// The connector of docs/method.md §6 (and why the paper's literal eq. 6 fails), the keyframe player
// at 100 Hz, and the bounded tilt correction.
#include "stride/gait/keyframe_player.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "allocation_guard.h"
#include "core_errors.h"

namespace stride::gait {
namespace {

class KeyframePlayerTest : public test::CoreTest {};

constexpr RobotModel kModel = hit2_fixture();

TEST_F(KeyframePlayerTest, RaisedCosineReachesTheTargetWithZeroEndVelocity) {
  const float from = -0.3f, to = 0.9f, duration = 0.4f;
  EXPECT_FLOAT_EQ(connector_angle(Connector::kRaisedCosine, from, to, 0.0f), from);
  EXPECT_FLOAT_EQ(connector_angle(Connector::kRaisedCosine, from, to, 1.0f), to);
  EXPECT_NEAR(connector_velocity(Connector::kRaisedCosine, from, to, duration, 0.0f), 0.0f, 1e-6f);
  EXPECT_NEAR(connector_velocity(Connector::kRaisedCosine, from, to, duration, 1.0f), 0.0f, 1e-6f);
  float previous = from;
  for (int i = 1; i <= 100; ++i) {
    const float tau = static_cast<float>(i) / 100.0f;
    const float angle = connector_angle(Connector::kRaisedCosine, from, to, tau);
    EXPECT_GE(angle, previous) << "monotonic at tau " << tau;
    // The derivative formula agrees with a finite difference of the angle.
    const float h = 1e-3f;
    if (i < 100) {
      const float fd = (connector_angle(Connector::kRaisedCosine, from, to, tau + h) -
                        connector_angle(Connector::kRaisedCosine, from, to, tau - h)) /
                       (2.0f * h * duration);
      EXPECT_NEAR(connector_velocity(Connector::kRaisedCosine, from, to, duration, tau), fd, 2e-2f);
    }
    previous = angle;
  }
}

TEST_F(KeyframePlayerTest, PaperEq6AsPrintedNeverReachesTheTarget) {
  const float from = 0.0f, to = 1.0f;
  // It returns to the start at tau = 1 and gets only half way at its best.
  EXPECT_NEAR(connector_angle(Connector::kPaperEq6, from, to, 1.0f), from, 1e-6f);
  float best = 0.0f;
  for (int i = 0; i <= 100; ++i) {
    best = std::fmax(
        best, connector_angle(Connector::kPaperEq6, from, to, static_cast<float>(i) / 100.0f));
  }
  EXPECT_NEAR(best, 0.5f, 1e-4f);
  // And its velocity at the ends is not zero: chained keyframes would jerk.
  EXPECT_GT(std::fabs(connector_velocity(Connector::kPaperEq6, from, to, 0.4f, 0.0f)), 1.0f);
}

// A two-keyframe motion on one joint, then back.
std::unique_ptr<Motion> ramp(const char* name, float from, float to, float duration_s) {
  auto motion = std::make_unique<Motion>();
  EXPECT_EQ(set_name(motion->name, name), Status::kOk);
  Keyframe a, b;
  a.angle_rad[index(Joint::kRightKnee)] = from;
  b.time_s = duration_s;
  b.angle_rad[index(Joint::kRightKnee)] = to;
  EXPECT_EQ(add_keyframe(*motion, a), Status::kOk);
  EXPECT_EQ(add_keyframe(*motion, b), Status::kOk);
  motion->duration_s = duration_s;
  return motion;
}

TEST_F(KeyframePlayerTest, PlaysKeyframesAtTheControlRateAndChainsMotions) {
  KeyframePlayer player(kModel, PlayerParams{});
  player.reset(JointArray<float>{});
  const auto up = ramp("up", 0.0f, 0.6f, 0.5f);
  const auto down = ramp("down", 0.6f, 0.0f, 0.3f);
  ASSERT_EQ(player.enqueue(*up), Status::kOk);
  ASSERT_EQ(player.enqueue(*down), Status::kOk);
  EXPECT_EQ(player.enqueue(*down), Status::kCapacityExceeded);
  expect_core_error(Status::kCapacityExceeded);
  JointArray<float> q{};
  const std::size_t knee = index(Joint::kRightKnee);
  float previous = 0.0f, previous_speed = 0.0f;
  int ticks = 0;
  float peak = 0.0f;
  while (player.busy() && ticks < 1000) {
    player.tick(q);
    ++ticks;
    const float speed = (q[knee] - previous) / 0.01f;
    // Peak acceleration of the 0.3 s raised cosine: 0.6 pi^2 / (2 0.3^2) = 33 rad/s^2.
    EXPECT_LE(std::fabs(speed - previous_speed), 0.4f) << "no velocity jumps at tick " << ticks;
    if (ticks == 25) {
      EXPECT_NEAR(q[knee], 0.3f, 1e-5f) << "half way at mid-time";
    }
    if (ticks == 50) {
      EXPECT_NEAR(q[knee], 0.6f, 1e-6f) << "keyframe reached at its time";
    }
    peak = std::fmax(peak, q[knee]);
    previous_speed = speed;
    previous = q[knee];
  }
  EXPECT_EQ(ticks, 80) << "0.5 s + 0.3 s with no join between matching ends";
  EXPECT_NEAR(q[knee], 0.0f, 1e-6f);
  EXPECT_NEAR(peak, 0.6f, 1e-6f);
  EXPECT_EQ(player.motions_completed(), 2u);
  EXPECT_EQ(player.speed_limited_ticks(), 0u);
}

TEST_F(KeyframePlayerTest, JoinsFromAnyPoseSmoothlyAndWithinSpeed) {
  KeyframePlayer player(kModel, PlayerParams{});
  JointArray<float> start{};
  start[index(Joint::kRightKnee)] = 1.2f;  // far from the motion's first keyframe (0)
  player.reset(start);
  const auto up = ramp("up", 0.0f, 0.6f, 0.5f);
  ASSERT_EQ(player.play_now(*up), Status::kOk);
  JointArray<float> q{};
  float previous = 1.2f;
  float max_speed = 0.0f;
  int join_ticks = 0;
  while (player.busy()) {
    player.tick(q);
    if (player.current() != nullptr && player.motion_time_s() == 0.0f) ++join_ticks;
    max_speed = std::fmax(max_speed, std::fabs(q[index(Joint::kRightKnee)] - previous) / 0.01f);
    previous = q[index(Joint::kRightKnee)];
  }
  // Join time so the raised cosine's peak is half the servo speed: pi/2 * 1.2 / 3.74 = 0.504 s.
  EXPECT_EQ(join_ticks, 51);
  EXPECT_LE(max_speed, 0.5f * kHsr5990VelocityRadS);
  EXPECT_NEAR(q[index(Joint::kRightKnee)], 0.6f, 1e-6f);
  EXPECT_EQ(player.speed_limited_ticks(), 0u);
}

TEST_F(KeyframePlayerTest, SpeedLimiterHoldsBackAndCounts) {
  KeyframePlayer player(kModel, PlayerParams{});
  player.reset(JointArray<float>{});
  const auto fast = ramp("fast", 0.0f, 1.0f, 0.02f);  // 50 rad/s asked: the servo gives 7.48
  ASSERT_EQ(player.play_now(*fast), Status::kOk);
  JointArray<float> q{}, last{};
  int ticks = 0;
  while (player.busy() && ticks < 100) {
    player.tick(q);
    ++ticks;
    for (std::size_t j = 0; j < kNumJoints; ++j) {
      EXPECT_LE(std::fabs(q[j] - last[j]), kModel.max_velocity_rad_s[j] * 0.01f + 1e-6f);
    }
    last = q;
  }
  EXPECT_GT(player.speed_limited_ticks(), 0u);
  EXPECT_NEAR(q[index(Joint::kRightKnee)], 1.0f, 1e-6f) << "it still gets there";
  EXPECT_EQ(ticks, 14) << "1 rad at 0.0748 rad per tick";
}

TEST_F(KeyframePlayerTest, TicksWithoutTheHeap) {
  KeyframePlayer player(kModel, PlayerParams{});
  const auto up = ramp("up", 0.3f, 0.6f, 0.5f);
  JointArray<float> q{};
  STRIDE_EXPECT_NO_ALLOCATION({
    player.reset(JointArray<float>{});
    if (ok(player.enqueue(*up)) && ok(player.enqueue(*up))) {
      while (player.busy()) player.tick(q);
    }
  });
  EXPECT_EQ(player.motions_completed(), 2u);
}

TEST_F(KeyframePlayerTest, RejectsInvalidMotions) {
  KeyframePlayer player(kModel, PlayerParams{});
  Motion broken;  // no name, no keyframes
  EXPECT_EQ(player.enqueue(broken), Status::kInvalidArgument);
  EXPECT_EQ(player.play_now(broken), Status::kInvalidArgument);
  expect_core_error(Status::kInvalidArgument);
  expect_core_error(Status::kInvalidArgument);
  EXPECT_FALSE(player.busy());
}

TEST_F(KeyframePlayerTest, TiltCorrectionIsBoundedSignedAndKeepsLimits) {
  const TiltCorrection correction{0.5f, 0.5f, 0.05f};
  JointArray<float> q{};
  std::size_t limited = 9;
  ASSERT_EQ(apply_tilt_correction(kModel, correction, 0.04f, -0.02f, q, limited), Status::kOk);
  EXPECT_EQ(limited, 0u);
  EXPECT_NEAR(q[index(Joint::kRightAnklePitch)], 0.02f, 1e-7f);  // leaning forward: toes down
  EXPECT_NEAR(q[index(Joint::kLeftAnklePitch)], 0.02f, 1e-7f);
  EXPECT_NEAR(q[index(Joint::kRightAnkleRoll)], -0.01f, 1e-7f);
  EXPECT_EQ(q[index(Joint::kRightKnee)], 0.0f) << "only the ankles move";
  JointArray<float> big{};
  ASSERT_EQ(apply_tilt_correction(kModel, correction, 3.0f, -3.0f, big, limited), Status::kOk);
  EXPECT_NEAR(big[index(Joint::kLeftAnklePitch)], 0.05f, 1e-7f) << "bounded";
  EXPECT_NEAR(big[index(Joint::kLeftAnkleRoll)], -0.05f, 1e-7f);
  JointArray<float> at_limit{};
  at_limit[index(Joint::kRightAnklePitch)] = 1.19f;
  ASSERT_EQ(apply_tilt_correction(kModel, correction, 1.0f, 0.0f, at_limit, limited), Status::kOk);
  EXPECT_FLOAT_EQ(at_limit[index(Joint::kRightAnklePitch)], 1.2f);
  EXPECT_EQ(limited, 1u);
  JointArray<float> untouched{};
  EXPECT_EQ(apply_tilt_correction(kModel, correction, std::nanf(""), 0.0f, untouched, limited),
            Status::kInvalidArgument);
  EXPECT_EQ(untouched, JointArray<float>{});
}

}  // namespace
}  // namespace stride::gait
