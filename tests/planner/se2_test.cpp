// SE(2) helpers against hand-computed transforms and their algebraic laws.
#include "stride/math/se2.h"

#include <gtest/gtest.h>

#include <random>

namespace stride::math {
namespace {

constexpr float kEps = 1e-5f;

void expect_pose_near(const Pose2& a, const Pose2& b) {
  EXPECT_NEAR(a.x_m, b.x_m, kEps);
  EXPECT_NEAR(a.y_m, b.y_m, kEps);
  EXPECT_NEAR(wrap_angle(a.theta_rad - b.theta_rad), 0.0f, kEps);
}

TEST(Se2, WrapAngleLandsInMinusPiToPi) {
  EXPECT_EQ(wrap_angle(0.5f), 0.5f);  // in range: untouched
  EXPECT_EQ(wrap_angle(kPi), kPi);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, kEps);
  EXPECT_NEAR(wrap_angle(3.0f * kPi / 2.0f), -kPi / 2.0f, kEps);
  EXPECT_NEAR(wrap_angle(-3.0f * kPi / 2.0f), kPi / 2.0f, kEps);
  EXPECT_NEAR(wrap_angle(100.0f), 100.0f - 32.0f * kPi, 1e-4f);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> any(-50.0f, 50.0f);
  for (int i = 0; i < 1000; ++i) {
    const float a = any(rng);
    const float w = wrap_angle(a);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    EXPECT_NEAR(std::sin(w), std::sin(a), 1e-4f);
    EXPECT_NEAR(std::cos(w), std::cos(a), 1e-4f);
  }
}

TEST(Se2, ComposeMovesInTheFrameOfTheFirstPose) {
  // Facing left (+90 deg) at (1, 2), a step 0.5 forward lands at (1, 2.5).
  const Pose2 a{1.0f, 2.0f, kPi / 2.0f};
  expect_pose_near(compose(a, Pose2{0.5f, 0.0f, 0.0f}), Pose2{1.0f, 2.5f, kPi / 2.0f});
  // A step to the left from there goes towards -x.
  expect_pose_near(compose(a, Pose2{0.0f, 0.5f, 0.0f}), Pose2{0.5f, 2.0f, kPi / 2.0f});
  // Turns add and wrap.
  expect_pose_near(compose(Pose2{0, 0, 3.0f}, Pose2{0, 0, 0.5f}), Pose2{0, 0, 3.5f - kTwoPi});
}

TEST(Se2, ComposeWithPrecomputedTrigIsBitIdentical) {
  const Pose2 a{0.3f, -0.2f, 1.1f};
  const Pose2 b{0.06f, 0.01f, -0.3f};
  const Pose2 p = compose(a, b);
  const Pose2 q = compose(a, std::cos(a.theta_rad), std::sin(a.theta_rad), b);
  EXPECT_EQ(p.x_m, q.x_m);
  EXPECT_EQ(p.y_m, q.y_m);
  EXPECT_EQ(p.theta_rad, q.theta_rad);
}

TEST(Se2, InverseAndRelativeUndoCompose) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> pos(-2.0f, 2.0f);
  std::uniform_real_distribution<float> ang(-kPi, kPi);
  for (int i = 0; i < 200; ++i) {
    const Pose2 a{pos(rng), pos(rng), ang(rng)};
    const Pose2 b{pos(rng), pos(rng), ang(rng)};
    const Pose2 c{pos(rng), pos(rng), ang(rng)};
    expect_pose_near(compose(a, inverse(a)), Pose2{});
    expect_pose_near(compose(inverse(a), a), Pose2{});
    expect_pose_near(relative(a, compose(a, b)), b);
    expect_pose_near(compose(compose(a, b), c), compose(a, compose(b, c)));  // associative
  }
}

TEST(Se2, DistancesAndAngles) {
  EXPECT_FLOAT_EQ(distance_m(Pose2{1, 1, 0}, Pose2{4, 5, 2}), 5.0f);
  EXPECT_NEAR(angle_between_rad(Pose2{0, 0, 3.0f}, Pose2{0, 0, -3.0f}), kTwoPi - 6.0f, kEps);
  EXPECT_NEAR(deg_to_rad(180.0f), kPi, kEps);
  EXPECT_NEAR(rad_to_deg(kPi / 2.0f), 90.0f, 1e-4f);
}

}  // namespace
}  // namespace stride::math
