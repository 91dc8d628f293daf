// The marathon controller (decision + local planner) in closed loop on ideal cues: the robot's
// pose moves by each chosen motion's displacement, and the cues are computed from that pose.
// Physics and vision are left out on purpose: this checks that the logic converges.
#include "stride/decision/marathon_controller.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "allocation_guard.h"
#include "core_errors.h"
#include "stride/math/se2.h"

namespace stride::decision {
namespace {

using math::kPi;

enum MotionId : std::int16_t { kFwd, kLeft, kRight, kTurnL, kTurnR, kCurveL, kCurveR, kCount };

// The shipped HIT-2 library's intent motions (data/motions/hit2.yaml, measured displacements
// and energies): 0.37 m strides, 4 cm side steps, 18 deg turns, 0.37 m curves of 20 deg.
constexpr float kDeg = kPi / 180.0f;
constexpr std::array<planner::BasicMotion, kCount> kMotions = {{
    {0.3705811f, 0.002260943f, -0.29415768f * kDeg, 3.0f, 11.218621f},
    {-0.00041543282f, 0.04123954f, -0.13699426f * kDeg, 1.4f, 7.1754265f},
    {-0.00019021037f, -0.04139645f, 0.1625529f * kDeg, 1.4f, 7.296512f},
    {-0.012481876f, 0.0020451953f, 17.537006f * kDeg, 1.4f, 31.889984f},
    {-0.017125858f, -0.0052271974f, -18.967216f * kDeg, 1.4f, 32.840714f},
    {0.36909992f, 0.056044687f, 20.527342f * kDeg, 3.0f, 10.865936f},
    {0.36850023f, -0.05530229f, -20.428455f * kDeg, 3.0f, 10.9730625f},
}};

// The shipped tuning (the defaults, which data/marathon.yaml equals); the decision's motion
// steps are the defaults too, derived from these motions.
ControllerConfig make_config(bool use_planner) {
  ControllerConfig config;
  config.plan.use_planner = use_planner;
  config.intent_motion[static_cast<std::size_t>(Intent::kForward)] = kFwd;
  config.intent_motion[static_cast<std::size_t>(Intent::kSideLeft)] = kLeft;
  config.intent_motion[static_cast<std::size_t>(Intent::kSideRight)] = kRight;
  config.intent_motion[static_cast<std::size_t>(Intent::kTurnLeft)] = kTurnL;
  config.intent_motion[static_cast<std::size_t>(Intent::kTurnRight)] = kTurnR;
  config.intent_motion[static_cast<std::size_t>(Intent::kCurveLeft)] = kCurveL;
  config.intent_motion[static_cast<std::size_t>(Intent::kCurveRight)] = kCurveR;
  config.intent_motion[static_cast<std::size_t>(Intent::kStop)] = kNoMotion;
  return config;
}

const planner::MotionTable kTable{kMotions.data(), kMotions.size()};

// Ideal cues of a circle of radius r centred at (0, r) (the robot starts at the origin facing
// +x, the circle runs counter-clockwise): offset and heading at the robot, and the bend seen over
// the next 0.3 m.
LineCue circle_cue(const math::Pose2& pose, float radius_m) {
  const float dx = pose.x_m, dy = pose.y_m - radius_m;
  const float distance = std::sqrt(dx * dx + dy * dy);
  const float tangent = std::atan2(dy, dx) + kPi / 2.0f;
  LineCue cue;
  cue.found = true;
  cue.heading_rad = math::wrap_angle(tangent - pose.theta_rad);
  // Positive offset: the line is to the robot's left, i.e. the robot is outside the circle.
  cue.offset_m = (distance - radius_m) / std::cos(cue.heading_rad);
  cue.curve_rad = 0.3f / radius_m;
  return cue;
}

LineCue straight_cue(const math::Pose2& pose) {
  LineCue cue;
  cue.found = true;
  cue.heading_rad = math::wrap_angle(-pose.theta_rad);
  cue.offset_m = -pose.y_m / std::cos(pose.theta_rad);
  return cue;
}

class MarathonControllerTest : public test::CoreTest {};

TEST_F(MarathonControllerTest, ConfigurationIsChecked) {
  EXPECT_EQ(validate(make_config(true), kTable), Status::kOk);
  ControllerConfig bad = make_config(false);
  bad.intent_motion[0] = 40;
  expect_core_error(Status::kOutOfRange);
  EXPECT_EQ(validate(bad, kTable), Status::kOutOfRange);
  ControllerConfig no_forward = make_config(false);
  no_forward.intent_motion[static_cast<std::size_t>(Intent::kForward)] = kNoMotion;
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(validate(no_forward, kTable), Status::kInvalidArgument);
}

TEST_F(MarathonControllerTest, OffsetStartConvergesOntoAStraightLine) {
  for (const bool use_planner : {true, false}) {
    const ControllerConfig config = make_config(use_planner);
    MarathonState state;
    math::Pose2 pose{0.0f, 0.15f, -0.2f};  // 15 cm left of the line, heading away
    for (int cycle = 0; cycle < 80; ++cycle) {
      ControllerStep step;
      ASSERT_EQ(control_step(config, kTable, state, straight_cue(pose), {}, {}, false, step),
                Status::kOk);
      ASSERT_NE(step.motion, kNoMotion);
      const auto& m = kMotions[static_cast<std::size_t>(step.motion)];
      pose = math::compose(pose, math::Pose2{m.dx_m, m.dy_m, m.dtheta_rad});
    }
    // Within about the plans' position tolerance (8 cm) of the line.
    EXPECT_LT(std::fabs(pose.y_m), 0.1f) << "planner " << use_planner;
    EXPECT_LT(std::fabs(pose.theta_rad), 0.2f) << "planner " << use_planner;
    EXPECT_GT(pose.x_m, 1.0f) << "planner " << use_planner;
  }
}

TEST_F(MarathonControllerTest, FollowsThePapersCircleWithinTheRule) {
  // The paper's test: a 6.2 m circle. Walk it once on ideal cues; the deviation must stay well
  // inside the 0.50 m rule, and the robot must come round.
  const float radius = 6.2f / (2.0f * kPi);
  for (const bool use_planner : {true, false}) {
    const ControllerConfig config = make_config(use_planner);
    MarathonState state;
    math::Pose2 pose{};
    float worst = 0.0f, swept = 0.0f, last_angle = -kPi / 2.0f;
    int cycles = 0;
    for (; cycles < 400 && swept < 2.0f * kPi; ++cycles) {
      ControllerStep step;
      ASSERT_EQ(control_step(config, kTable, state, circle_cue(pose, radius), {}, {}, false, step),
                Status::kOk);
      ASSERT_NE(step.motion, kNoMotion);
      const auto& m = kMotions[static_cast<std::size_t>(step.motion)];
      pose = math::compose(pose, math::Pose2{m.dx_m, m.dy_m, m.dtheta_rad});
      const float angle = std::atan2(pose.y_m - radius, pose.x_m);
      swept += math::wrap_angle(angle - last_angle);
      last_angle = angle;
      const float r = std::hypot(pose.x_m, pose.y_m - radius);
      worst = std::fmax(worst, std::fabs(r - radius));
    }
    EXPECT_GE(swept, 2.0f * kPi) << "planner " << use_planner << " after " << cycles;
    EXPECT_LT(worst, 0.15f) << "planner " << use_planner;
  }
}

TEST_F(MarathonControllerTest, PlannerChoosesTheCheapestReachingMotionsTowardTheGoal) {
  const ControllerConfig config = make_config(true);
  MarathonState state;
  ControllerStep step;
  LineCue ahead;  // runs on out of view: aimed at lookahead_open_m, which two strides reach
  ahead.found = true;
  ahead.runs_out_of_view = true;
  ASSERT_EQ(control_step(config, kTable, state, ahead, {}, {}, false, step), Status::kOk);
  EXPECT_TRUE(step.planned);
  EXPECT_EQ(step.motion, kFwd) << "straight ahead, forward steps are the cheapest way";
  EXPECT_TRUE(step.plan.reached);
}

TEST_F(MarathonControllerTest, APlanThatOpensWithAStepBackIsNotPlayed) {
  // A cheap step back and a long stride: the goal 0.8 m ahead is reached only by the two
  // together, the step back first (the long stride alone overshoots it). The next cycle would
  // aim 0.8 m on from wherever the step back took the robot, so the robot walks by the intent.
  enum : std::int16_t { kFwdShort, kBack, kLong, kTableSize };
  const std::array<planner::BasicMotion, kTableSize> motions = {{
      {0.37f, 0.0f, 0.0f, 3.0f, 11.0f},
      {-0.12f, 0.0f, 0.0f, 1.4f, 1.0f},
      {0.92f, 0.0f, 0.2f * kDeg, 3.0f, 5.0f},
  }};
  const planner::MotionTable table{motions.data(), motions.size()};
  ControllerConfig config = make_config(true);
  config.intent_motion.fill(kNoMotion);
  config.intent_motion[static_cast<std::size_t>(Intent::kForward)] = kFwdShort;
  ASSERT_EQ(validate(config, table), Status::kOk);
  LineCue ahead;  // runs on out of view: aimed at lookahead_open_m (0.8 m)
  ahead.found = true;
  ahead.runs_out_of_view = true;
  MarathonState state;
  ControllerStep step;
  ASSERT_EQ(control_step(config, table, state, ahead, {}, {}, false, step), Status::kOk);
  ASSERT_TRUE(step.plan.reached);
  ASSERT_EQ(step.plan.count, 2u);
  ASSERT_EQ(step.plan.motion[0], kBack) << "the planner's cheapest reaching plan";
  EXPECT_FALSE(step.planned);
  EXPECT_EQ(step.motion, kFwdShort);
}

TEST_F(MarathonControllerTest, StoppedModesPlayNothing) {
  const ControllerConfig config = make_config(true);
  MarathonState state;
  ControllerStep step;
  ASSERT_EQ(control_step(config, kTable, state, straight_cue({}), {}, {}, true, step), Status::kOk);
  EXPECT_EQ(step.decision.mode, Mode::kFinished);
  EXPECT_EQ(step.motion, kNoMotion);
}

TEST_F(MarathonControllerTest, ACycleDoesNotAllocate) {
  const ControllerConfig config = make_config(true);
  MarathonState state;
  ControllerStep step;
  const LineCue cue = straight_cue(math::Pose2{0.0f, 0.1f, 0.3f});
  STRIDE_EXPECT_NO_ALLOCATION((void)control_step(config, kTable, state, cue, {}, {}, false, step));
}

}  // namespace
}  // namespace stride::decision
