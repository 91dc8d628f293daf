// Footsteps: eq. 4 and eq. 5 on hand-worked cases, and the foot-distance constraint.
#include "stride/gait/footsteps.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core_errors.h"

namespace stride::gait {
namespace {

class FootstepsTest : public test::CoreTest {};

TEST_F(FootstepsTest, Eq4ByHand) {
  // p(0) = right foot (0, -0.037); s_x = 0.05, s_y = 0.074: feet alternate left/right.
  const float sx[] = {0.05f, 0.05f, 0.05f, 0.0f};
  const float sy[] = {0.074f, 0.074f, 0.074f, 0.074f};
  float x[4], y[4];
  ASSERT_EQ(straight_footsteps(0.0f, -0.037f, sx, sy, 4, x, y), Status::kOk);
  const float ex[] = {0.05f, 0.10f, 0.15f, 0.15f};
  const float ey[] = {0.037f, -0.037f, 0.037f, -0.037f};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(x[i], ex[i], 1e-6f);
    EXPECT_NEAR(y[i], ey[i], 1e-6f);
  }
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(straight_footsteps(0.0f, 0.0f, nullptr, sy, 1, x, y), Status::kInvalidArgument);
}

TEST_F(FootstepsTest, TurningWithoutTurnsIsEq4) {
  const Footstep start{Side::kRight, 0.0f, -0.037f, 0.0f};
  const StepCommand steps[] = {{0.05f, 0.074f, 0.0f}, {0.05f, 0.074f, 0.0f}, {0.0f, 0.074f, 0.0f}};
  FootstepList list;
  std::size_t clipped = 99;
  ASSERT_EQ(turning_footsteps(start, steps, 3, FootDistanceLimits{}, list, clipped), Status::kOk);
  EXPECT_EQ(clipped, 0u);
  ASSERT_EQ(list.count, 3u);
  const float sx[] = {0.05f, 0.05f, 0.0f}, sy[] = {0.074f, 0.074f, 0.074f};
  float x[3], y[3];
  ASSERT_EQ(straight_footsteps(0.0f, -0.037f, sx, sy, 3, x, y), Status::kOk);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(list.steps[i].x_m, x[i], 1e-6f);
    EXPECT_NEAR(list.steps[i].y_m, y[i], 1e-6f);
  }
  EXPECT_EQ(list.steps[0].side, Side::kLeft);
  EXPECT_EQ(list.steps[1].side, Side::kRight);
}

TEST_F(FootstepsTest, Eq5ByHand) {
  // Left foot at the origin heading 0. Step 1 (right): 0.05 forward, turning 0.3 rad
  // (heading for this step is the sum of *previous* turns: 0). Step 2 (left): 0.05 forward
  // along heading 0.3, lateral 0.074 to the left of that heading.
  const Footstep start{Side::kLeft, 0.0f, 0.0f, 0.0f};
  const StepCommand steps[] = {{0.05f, 0.074f, 0.3f}, {0.05f, 0.074f, 0.0f}};
  FootstepList list;
  std::size_t clipped = 0;
  ASSERT_EQ(turning_footsteps(start, steps, 2, FootDistanceLimits{}, list, clipped), Status::kOk);
  EXPECT_NEAR(list.steps[0].x_m, 0.05f, 1e-6f);
  EXPECT_NEAR(list.steps[0].y_m, -0.074f, 1e-6f);
  EXPECT_NEAR(list.steps[0].yaw_rad, 0.3f, 1e-6f);
  const float c = std::cos(0.3f), s = std::sin(0.3f);
  EXPECT_NEAR(list.steps[1].x_m, 0.05f + c * 0.05f - s * 0.074f, 1e-6f);
  EXPECT_NEAR(list.steps[1].y_m, -0.074f + s * 0.05f + c * 0.074f, 1e-6f);
  EXPECT_NEAR(list.steps[1].yaw_rad, 0.3f, 1e-6f);
}

TEST_F(FootstepsTest, FootDistanceConstraintHoldsOverRandomTurns) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> sx(-0.15f, 0.15f), sy(-0.05f, 0.2f), turn(-0.6f, 0.6f);
  const FootDistanceLimits limits{0.06f, 0.14f};
  std::size_t total_clipped = 0;
  for (int trial = 0; trial < 200; ++trial) {
    StepCommand steps[kMaxFootsteps];
    for (auto& step : steps) step = {sx(rng), sy(rng), turn(rng)};
    const Footstep start{Side::kRight, 0.0f, -0.037f, 0.0f};
    FootstepList list;
    std::size_t clipped = 0;
    ASSERT_EQ(turning_footsteps(start, steps, kMaxFootsteps, limits, list, clipped), Status::kOk);
    total_clipped += clipped;
    Footstep previous = start;
    for (std::size_t n = 0; n < list.count; ++n) {
      const float d = foot_distance_m(previous, list.steps[n]);
      ASSERT_GE(d, limits.min_m) << trial << " " << n;
      ASSERT_LE(d, limits.max_m) << trial << " " << n;
      previous = list.steps[n];
    }
  }
  EXPECT_GT(total_clipped, 0u) << "the random commands must exercise the clipping";
  StepCommand too_many[kMaxFootsteps + 1] = {};
  FootstepList list;
  std::size_t clipped = 0;
  expect_core_error(Status::kCapacityExceeded);
  EXPECT_EQ(turning_footsteps(Footstep{}, too_many, kMaxFootsteps + 1, limits, list, clipped),
            Status::kCapacityExceeded);
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(
      turning_footsteps(Footstep{}, too_many, 1, FootDistanceLimits{0.1f, 0.05f}, list, clipped),
      Status::kInvalidArgument);
}

}  // namespace
}  // namespace stride::gait
