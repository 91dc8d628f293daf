// The marathon controller (decision + local planner) in closed loop on ideal cues: the robot's
// pose moves by each chosen motion's displacement, and the cues are computed from that pose.
// Physics and vision are left out on purpose: this checks that the logic converges.
#include "stride/decision/marathon_controller.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "allocation_guard.h"
#include "core_errors.h"
#include "stride/math/se2.h"

namespace stride::decision {
namespace {

using math::kPi;

enum MotionId : std::int16_t { kFwd, kLeft, kRight, kTurnL, kTurnR, kCurveL, kCurveR, kCount };

// The standing HIT-2 library's intent motions (data/motions/hit2_standing.yaml, measured
// displacements and energies): 0.37 m strides, 4 cm side steps, 18 deg turns, 0.37 m curves of 20
// deg.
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
  config.intent_motion[static_cast<std::size_t>(Intent::kStepBack)] = kNoMotion;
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
  ControllerConfig no_step_back = make_config(false);
  no_step_back.decision.steps.step_back_m = 0.11f;
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(validate(no_step_back, kTable), Status::kInvalidArgument);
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

TEST_F(MarathonControllerTest, APlanHoldsNoStepBackWhileTheGoalIsAhead) {
  // A cheap step back and a long stride: the goal 0.8 m ahead is reached most cheaply by the
  // two together (the long stride alone overshoots it). The next cycle would aim 0.8 m on from
  // wherever the played motion took the robot: a step back first is never followed by the
  // stride, and a step back after the stride is never played, so the stride overshoots.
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
  EXPECT_TRUE(step.planned);
  EXPECT_TRUE(step.plan.reached) << "two short strides reach it";
  ASSERT_EQ(step.plan.count, 2u);
  EXPECT_EQ(step.plan.motion[0], kFwdShort);
  EXPECT_EQ(step.plan.motion[1], kFwdShort);
  EXPECT_EQ(step.motion, kFwdShort);
  // With a step back counted from 0.15 m on (data/marathon.yaml, plan.step_back_m), the
  // 0.12 m one is allowed, and the cheaper plan holds it.
  config.plan.step_back_m = 0.15f;
  MarathonState again;
  ASSERT_EQ(control_step(config, table, again, ahead, {}, {}, false, step), Status::kOk);
  ASSERT_TRUE(step.planned);
  bool backs = false;
  for (std::size_t k = 0; k < step.plan.count; ++k) backs = backs || step.plan.motion[k] == kBack;
  EXPECT_TRUE(backs);
}

// The standing HIT-2 library whole (data/motions/hit2_standing.yaml: measured displacements,
// energies).
constexpr std::array<planner::BasicMotion, 15> kHit2Motions = {{
    {0.39193192f, -0.000723419f, -0.3602261f * kDeg, 3.0f, 7.8164644f},      // forward
    {-0.11013976f, 0.0009246372f, 0.13275732f * kDeg, 2.2f, 5.924127f},      // backward
    {0.0036272218f, 0.04097639f, 0.3934373f * kDeg, 1.4f, 4.8652654f},       // left
    {0.003566057f, -0.04098779f, -0.456341f * kDeg, 1.4f, 4.875967f},        // right
    {0.0034862054f, 0.0019963717f, 19.739798f * kDeg, 1.8f, 5.009469f},      // turn_left
    {0.00354003f, -0.0020108463f, -19.669409f * kDeg, 1.8f, 5.0095816f},     // turn_right
    {0.3930152f, 0.06459274f, 19.92817f * kDeg, 3.0f, 8.378462f},            // curve_left
    {0.39280993f, -0.06444325f, -19.908112f * kDeg, 3.0f, 8.374102f},        // curve_right
    {0.045668367f, -4.6552013e-05f, -0.024116814f * kDeg, 1.4f, 4.792035f},  // step_forward
    {0.8606153f, -0.0012753217f, -0.16720983f * kDeg, 5.4f, 8.5259f},        // forward_long
    {0.7972703f, 0.3008123f, 44.20023f * kDeg, 5.4f, 9.074881f},             // curve_left_long
    {0.7973703f, -0.30067003f, -44.141846f * kDeg, 5.4f, 9.075444f},         // curve_right_long
    {0.15523018f, 0.001440553f, -0.15419935f * kDeg, 1.8f, 6.663553f},       // forward_short
    {0.86107457f, 0.05453253f, 8.034631f * kDeg, 5.4f, 8.607938f},           // veer_left_long
    {0.8607487f, -0.053154897f, -7.9559326f * kDeg, 5.4f, 8.602504f},        // veer_right_long
}};

ControllerConfig make_hit2_config() {
  ControllerConfig config;
  config.intent_motion = {0, 4, 5, 2, 3, 6, 7, kNoMotion, kNoMotion};
  return config;
}

// The robot 0.3-0.45 m outside the 1 m circle of the marathon, at 30-50 deg to it, where the
// plans' goal (0.8 m on along the line) and the correction disagreed: each plan opened with a
// step back or a turn against the correction, only that motion was played, and the next look
// planned again from where it ended. The first planned motion turns the robot toward where the
// line runs (or not at all) and never steps back.
TEST_F(MarathonControllerTest, BesideTheCircleTheFirstPlannedMotionFollowsTheCorrection) {
  const planner::MotionTable table{kHit2Motions.data(), kHit2Motions.size()};
  const ControllerConfig config = make_hit2_config();
  ASSERT_EQ(validate(config, table), Status::kOk);
  const float radius = 1.0f;
  int corrections = 0;
  for (const float outside_m : {0.3f, 0.35f, 0.4f, 0.45f}) {
    for (const float angle_deg : {-50.0f, -40.0f, -30.0f, 30.0f, 40.0f, 50.0f}) {
      const math::Pose2 pose{0.0f, -outside_m, angle_deg * kDeg};
      LineCue cue = circle_cue(pose, radius);
      cue.curvature_per_m = 1.0f / radius;
      cue.runs_out_of_view = true;
      MarathonState state;
      ControllerStep step;
      ASSERT_EQ(control_step(config, table, state, cue, {}, {}, false, step), Status::kOk);
      ASSERT_TRUE(step.planned);
      const planner::BasicMotion& first = kHit2Motions[static_cast<std::size_t>(step.motion)];
      const std::string where = std::to_string(outside_m) + " m, " + std::to_string(angle_deg);
      EXPECT_GT(first.dx_m, -0.05f) << where << " deg: opens with a step back";
      const Intent intent = step.decision.intent;
      if (step.decision.mode != Mode::kCorrect) continue;
      ++corrections;
      const float side = intent == Intent::kTurnLeft || intent == Intent::kSideLeft ? 1.0f : -1.0f;
      EXPECT_GT(side * first.dtheta_rad, -0.05f) << where << " deg: turns against the correction";
    }
  }
  EXPECT_GT(corrections, 12) << "most of these poses are corrections";
}

// The chained HIT-2 library (data/motions/hit2.yaml, measured): the standing motions
// cost the walk_stop and walk_start around them too.
constexpr std::array<planner::BasicMotion, 14> kChainMotions = {{
    {0.4679756f, 5.9378883e-05f, 0.11779769f * kDeg, 2.4f, 9.32801f},   // forward
    {0.9359768f, -0.00062591245f, 0.11292963f * kDeg, 4.8f, 9.31888f},  // forward_long
    {0.15618552f, 1.492654e-05f, 0.064107046f * kDeg, 0.8f, 9.47009f},  // forward_short
    {0.45796543f, 0.08813697f, 20.430496f * kDeg, 2.4f, 9.73068f},      // curve_left
    {0.46169996f, -0.077127434f, -20.502638f * kDeg, 2.4f, 9.69406f},   // curve_right
    {0.80948687f, 0.390594f, 51.214897f * kDeg, 4.8f, 9.71279f},        // curve_left_long
    {0.81635f, -0.38682646f, -51.329613f * kDeg, 4.8f, 9.7045f},        // curve_right_long
    {0.9343492f, 0.0649331f, 8.040644f * kDeg, 4.8f, 9.35263f},         // veer_left_long
    {0.9352743f, -0.063535176f, -7.962445f * kDeg, 4.8f, 9.35856f},     // veer_right_long
    {-0.11013976f, 0.0009246372f, 0.13275732f * kDeg, 2.2f, 19.3855f},  // backward
    {0.0036272218f, 0.04097639f, 0.3934373f * kDeg, 1.4f, 18.3266f},    // left
    {0.003566057f, -0.04098779f, -0.456341f * kDeg, 1.4f, 18.3373f},    // right
    {0.0034862054f, 0.0019963717f, 19.739798f * kDeg, 1.8f, 18.4708f},  // turn_left
    {0.00354003f, -0.0020108463f, -19.66941f * kDeg, 1.8f, 18.4709f},   // turn_right
}};

// On the 1 m circle, on the line and facing along it: the goal 0.8 m on faces 61 deg left,
// past what the long curve turns, and the nearest plan readies the long curve with a side step
// and a step back. Only the side step would be played, and the next look would ask the same:
// where no correction is due, a plan opens by walking on.
TEST_F(MarathonControllerTest, WhereNoCorrectionIsDueAPlanOpensByWalkingOn) {
  const planner::MotionTable table{kChainMotions.data(), kChainMotions.size()};
  ControllerConfig config;
  config.intent_motion = {0, 12, 13, 10, 11, 3, 4, kNoMotion, kNoMotion};
  ASSERT_EQ(validate(config, table), Status::kOk);
  LineCue cue;
  cue.found = true;
  cue.offset_m = 0.018f;
  cue.heading_rad = 0.10f;
  cue.curve_rad = 0.3f;
  cue.curvature_per_m = 1.212f;
  cue.runs_out_of_view = true;
  MarathonState state;
  ControllerStep step;
  ASSERT_EQ(control_step(config, table, state, cue, {}, {}, false, step), Status::kOk);
  ASSERT_EQ(step.decision.mode, Mode::kCurve);
  ASSERT_TRUE(step.planned);
  EXPECT_GT(kChainMotions[static_cast<std::size_t>(step.motion)].dx_m, 0.05f)
      << "opens with motion " << step.motion;
}

// The controller of the chained library's motions (kChainMotions).
ControllerConfig chain_config() {
  ControllerConfig config;
  config.intent_motion = {0, 12, 13, 10, 11, 3, 4, kNoMotion, kNoMotion};
  EXPECT_EQ(validate(config, {kChainMotions.data(), kChainMotions.size()}), Status::kOk);
  return config;
}

// A first cycle's step from the pose at which a straight line, running on out of view, shows at
// `offset_m` and `heading_rad`.
ControllerStep step_beside_straight(const ControllerConfig& config, float offset_m,
                                    float heading_rad) {
  const math::Pose2 pose{0.0f, -offset_m * std::cos(heading_rad), -heading_rad};
  LineCue cue = straight_cue(pose);
  cue.runs_out_of_view = true;
  MarathonState state;
  ControllerStep step;
  EXPECT_EQ(control_step(config, {kChainMotions.data(), kChainMotions.size()}, state, cue, {}, {},
                         false, step),
            Status::kOk);
  return step;
}

// Beside a straight line (0.16 m off it, or facing 0.19 rad off it, as before a hurocup gap),
// a plan toward the goal 0.8 m on could open with forward_short and leave the side step or the
// turn to later motions, which never play: put off at every look, the robot walked 1.25 m on
// beside the line to its end. A correction's plan opens by making it.
TEST_F(MarathonControllerTest, ACorrectionsPlanOpensWithAMotionThatMakesIt) {
  const ControllerConfig config = chain_config();
  int corrections = 0;
  for (const float offset_m : {-0.16f, -0.1f, 0.0f, 0.08f, 0.12f, 0.16f}) {
    for (const float heading_rad : {-0.25f, -0.19f, 0.0f, 0.19f, 0.25f}) {
      const ControllerStep step = step_beside_straight(config, offset_m, heading_rad);
      if (step.decision.mode != Mode::kCorrect) continue;
      ++corrections;
      const Intent intent = step.decision.intent;
      const float side = intent == Intent::kTurnLeft || intent == Intent::kSideLeft ? 1.0f : -1.0f;
      const bool by_step = intent == Intent::kSideLeft || intent == Intent::kSideRight;
      const planner::BasicMotion& m = kChainMotions[static_cast<std::size_t>(step.motion)];
      const bool made = by_step ? side * m.dy_m > config.plan.side_shift_m
                                : side * m.dtheta_rad > config.plan.side_turn_rad;
      EXPECT_TRUE(made) << offset_m << " m, " << heading_rad << " rad: put off, motion "
                        << step.motion;
    }
  }
  EXPECT_GE(corrections, 20) << "all but the poses on the line and facing along it";
}

// Beside the straight after a bend, 25 deg off the line's direction: the plan that opened with
// the long curve (51 deg), the turn back to its later motions, swung the robot as far off on
// the other side at every look, over 5 m up to a gap whose marker it then missed. A
// correction's first motion turns (or steps) no farther than the goal, within the plan's
// tolerance.
TEST_F(MarathonControllerTest, ACorrectionsFirstMotionStopsAtTheGoal) {
  const ControllerConfig config = chain_config();
  int turns = 0;
  for (const float offset_m : {-0.08f, -0.03f, 0.0f, 0.03f, 0.08f}) {
    for (const float heading_rad : {-0.47f, -0.42f, -0.3f, 0.3f, 0.42f, 0.47f}) {
      const ControllerStep step = step_beside_straight(config, offset_m, heading_rad);
      const Decision& d = step.decision;
      if (d.mode != Mode::kCorrect || d.bend) continue;
      const planner::BasicMotion& m = kChainMotions[static_cast<std::size_t>(step.motion)];
      if (d.intent == Intent::kTurnLeft || d.intent == Intent::kTurnRight) {
        ++turns;
        const float side = d.intent == Intent::kTurnLeft ? 1.0f : -1.0f;
        EXPECT_GT(side * m.dtheta_rad, config.plan.side_turn_rad);
        EXPECT_LE(side * (m.dtheta_rad - d.goal_theta_rad), config.plan.angle_tol_rad)
            << offset_m << " m, " << heading_rad << " rad: motion " << step.motion
            << " turns past the goal's " << d.goal_theta_rad << " rad";
      } else if (d.intent == Intent::kSideLeft || d.intent == Intent::kSideRight) {
        const float side = d.intent == Intent::kSideLeft ? 1.0f : -1.0f;
        EXPECT_LE(side * (m.dy_m - d.goal_y_m), config.plan.pos_tol_m)
            << offset_m << " m, " << heading_rad << " rad: motion " << step.motion;
      }
    }
  }
  EXPECT_GE(turns, 20) << "every pose is a turn's correction";
}

// Beside a straight that bends ahead (a 1 m arc, seen as a bend beginning at the view's far
// end), the robot a little off the line: the plan toward the goal on the arc opened with the
// long veer away from the bend (0.9 m, -8 deg) as its side step, and walked blind off the arc.
// A first motion that walks past the view ends no farther from the goal's heading than the
// robot faces now.
TEST_F(MarathonControllerTest, AFirstMotionPastTheViewDoesNotTurnAwayFromTheGoal) {
  const ControllerConfig config = chain_config();
  const planner::MotionTable table{kChainMotions.data(), kChainMotions.size()};
  int blind = 0, checked = 0;
  for (const float offset_m : {-0.07f, -0.058f, -0.03f, 0.03f, 0.058f, 0.07f}) {
    for (const float heading_rad : {-0.1f, -0.07f, 0.0f, 0.07f, 0.1f}) {
      for (const float curvature_per_m : {-0.5f, -0.33f, 0.33f, 0.5f}) {
        LineCue cue;
        cue.found = true;
        cue.runs_out_of_view = true;
        cue.offset_m = offset_m;
        cue.heading_rad = heading_rad;
        cue.curvature_per_m = curvature_per_m;
        cue.curve_rad = 0.18f * curvature_per_m;
        MarathonState state;
        ControllerStep step;
        ASSERT_EQ(control_step(config, table, state, cue, {}, {}, false, step), Status::kOk);
        if (!step.planned) continue;
        ++checked;
        const planner::BasicMotion& m = kChainMotions[static_cast<std::size_t>(step.motion)];
        if (m.dx_m <= config.decision.lookahead_m) continue;
        ++blind;
        const float goal = step.decision.goal_theta_rad;
        EXPECT_LE(std::fabs(goal - m.dtheta_rad),
                  std::fmax(std::fabs(goal), config.plan.angle_tol_rad))
            << offset_m << " m, " << heading_rad << " rad, " << curvature_per_m << " 1/m: motion "
            << step.motion << " turns away from the goal's " << goal << " rad";
      }
    }
  }
  EXPECT_GE(checked, 100) << "nearly every pose gets a plan";
  EXPECT_GT(blind, 0) << "the long motions still play where they head where the line leads";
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
