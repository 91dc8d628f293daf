// The chained library: every walk ends in the state the next one begins in (the same joint
// positions, the same COM state), so the player goes from one to the next without a join;
// walk_start leaves standing and walk_stop returns to it; the patterns stay balanced, within the
// joint limits and the servo speed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <utility>
#include <vector>

#include "allocation_guard.h"
#include "core_errors.h"
#include "stride/gait/basic_motions.h"
#include "stride/gait/keyframe_player.h"
#include "stride/gait/walking_pattern.h"

namespace stride::gait {
namespace {

constexpr RobotModel kModel = hit2_fixture();
constexpr float kMinMarginM = 0.015f;  // ZMP at least 1.5 cm inside the support polygon
// The joints at a handover, one motion's last keyframe against the next one's first (the
// player joins without a transition under 1e-5 rad).
constexpr float kHandoverJointToleranceRad = 1e-5f;

class ChainedWalkTest : public test::CoreTest {
 protected:
  static void SetUpTestSuite() {
    const GaitParams gait;
    ASSERT_EQ(compute_preview_gains(gait.control_period_s, com_height_m(kModel, gait),
                                    gait.zmp_weight, gait.jerk_weight, 100, gains_),
              Status::kOk);
    library_ = std::make_unique<MotionLibrary>();
    auto scratch = std::make_unique<LibraryScratch>();
    std::size_t failed = 0;
    ASSERT_EQ(build_chained_library(kModel, gait, LibraryParams{}, gains_, *scratch, *library_,
                                    reports_, failed),
              Status::kOk)
        << failed;
    ASSERT_EQ(walking_handover(kModel, gait, gains_, LibraryParams{}.step_length_m, handover_),
              Status::kOk);
  }
  static void TearDownTestSuite() { library_.reset(); }

  static const Motion& motion(BasicMotion m) {
    const Motion* found = find_motion(*library_, basic_motion_name(m));
    EXPECT_NE(found, nullptr) << basic_motion_name(m);
    return *found;
  }

  // The motions whose end hands over walking, and those whose start takes it.
  static std::vector<BasicMotion> ending_walking() {
    std::vector<BasicMotion> out;
    for (BasicMotion m : kChainedMotions) {
      if (chained_motion_ends(m).ends_walking) out.push_back(m);
    }
    return out;
  }
  static std::vector<BasicMotion> beginning_walking() {
    std::vector<BasicMotion> out;
    for (BasicMotion m : kChainedMotions) {
      if (chained_motion_ends(m).begins_walking) out.push_back(m);
    }
    return out;
  }

  static inline PreviewGains gains_;
  static inline std::unique_ptr<MotionLibrary> library_;
  static inline std::array<MotionReport, kNumChainedMotions> reports_{};
  static inline WalkingHandover handover_;
};

// Mean joint velocity over keyframe segment `k` (from keyframe k to k + 1).
float segment_velocity(const Motion& m, std::size_t k, std::size_t j) {
  return (m.keyframes[k + 1].angle_rad[j] - m.keyframes[k].angle_rad[j]) /
         (m.keyframes[k + 1].time_s - m.keyframes[k].time_s);
}

TEST_F(ChainedWalkTest, LibraryHoldsTheWalksTheirStartAndStopAndTheCorrections) {
  EXPECT_EQ(library_->count, kNumChainedMotions);
  for (const char* name :
       {"forward", "forward_long", "forward_short", "curve_left", "curve_right", "curve_left_long",
        "curve_right_long", "veer_left_long", "veer_right_long", "walk_start", "walk_stop",
        "backward", "left", "right", "turn_left", "turn_right", "turn_left_walk",
        "turn_right_walk"}) {
    EXPECT_NE(find_motion(*library_, name), nullptr) << name;
  }
  // The handover: the COM between the feet, moving forward at about the stride's speed.
  const float stride_speed_m_s = LibraryParams{}.step_length_m / GaitParams{}.step_time_s;
  // The curves turn their way; the straight walks walk a stride per step.
  EXPECT_GT(motion(BasicMotion::kCurveLeft).displacement.dtheta_rad, 0.2f);
  EXPECT_LT(motion(BasicMotion::kCurveRight).displacement.dtheta_rad, -0.2f);
  EXPECT_GT(motion(BasicMotion::kVeerLeftLong).displacement.dtheta_rad, 0.1f);
  EXPECT_LT(motion(BasicMotion::kVeerRightLong).displacement.dtheta_rad, -0.1f);
  EXPECT_NEAR(motion(BasicMotion::kForwardLong).displacement.dx_m,
              12.0f * LibraryParams{}.step_length_m, 1e-5f);
  // Between the feet the COM swings through fastest: above the mean speed, below twice it.
  EXPECT_GT(handover_.com_vx_m_s, stride_speed_m_s);
  EXPECT_LT(handover_.com_vx_m_s, 2.0f * stride_speed_m_s);
  EXPECT_LT(std::fabs(handover_.com_x_m), 0.5f * LibraryParams{}.step_length_m);
  EXPECT_LT(std::fabs(handover_.com_y_m), 0.5f * GaitParams{}.foot_separation_m);
}

// The walking turns turn as far as the spot turns, in four steps, and advance less than a
// stride's walk of the same steps would.
TEST_F(ChainedWalkTest, WalkingTurnsTurnAtWalkingPaceNearlyOnTheSpot) {
  const LibraryParams params;
  const Motion& left = motion(BasicMotion::kTurnLeftWalk);
  const Motion& right = motion(BasicMotion::kTurnRightWalk);
  EXPECT_EQ(left.chain, Chain::kWalk);
  EXPECT_EQ(right.chain, Chain::kWalk);
  EXPECT_NEAR(left.displacement.dtheta_rad, params.turn_rad, 1e-5f);
  EXPECT_NEAR(right.displacement.dtheta_rad, -params.turn_rad, 1e-5f);
  EXPECT_NEAR(left.duration_s, 4.0f * GaitParams{}.step_time_s, 1e-5f);
  for (const Motion* m : {&left, &right}) {
    EXPECT_GT(m->displacement.dx_m, 0.0f) << m->name.data();
    EXPECT_LT(m->displacement.dx_m, 2.0f * params.step_length_m) << m->name.data();
  }
}

TEST_F(ChainedWalkTest, EveryWalkEndsInTheJointsEveryWalkBeginsWith) {
  float worst_rad = 0.0f;
  for (BasicMotion a : ending_walking()) {
    const Motion& from = motion(a);
    const auto& last = from.keyframes[from.keyframe_count - 1].angle_rad;
    for (BasicMotion b : beginning_walking()) {
      const auto& first = motion(b).keyframes[0].angle_rad;
      for (std::size_t j = 0; j < kNumJoints; ++j) {
        const float gap = std::fabs(last[j] - first[j]);
        worst_rad = std::fmax(worst_rad, gap);
        ASSERT_LE(gap, kHandoverJointToleranceRad)
            << basic_motion_name(a) << " -> " << basic_motion_name(b) << " " << kJointNames[j];
      }
    }
  }
  RecordProperty("worst_handover_gap_rad", std::to_string(worst_rad));
}

TEST_F(ChainedWalkTest, JointVelocityAtAHandoverChangesAsInASteadyWalk) {
  // The keyframes' mean velocity changes from one segment to the next by the walk's
  // acceleration. Across a handover it changes as it does in the middle of a double support
  // inside forward_long (the same instant of a steady walk), within kVelocityToleranceRadS.
  constexpr float kVelocityToleranceRadS = 0.005f;
  const Motion& steady = motion(BasicMotion::kForwardLong);
  const std::size_t per_step = static_cast<std::size_t>(
      std::lround(GaitParams{}.step_time_s / GaitParams{}.keyframe_period_s));
  const std::size_t at = 4 * per_step;  // a handover instant inside the walk (even steps)
  float worst_rad_s = 0.0f, largest_step_rad_s = 0.0f;
  for (BasicMotion a : ending_walking()) {
    const Motion& from = motion(a);
    for (BasicMotion b : beginning_walking()) {
      const Motion& to = motion(b);
      for (std::size_t j = 0; j < kNumJoints; ++j) {
        const float across =
            segment_velocity(to, 0, j) - segment_velocity(from, from.keyframe_count - 2, j);
        const float inside = segment_velocity(steady, at, j) - segment_velocity(steady, at - 1, j);
        largest_step_rad_s = std::fmax(largest_step_rad_s, std::fabs(across));
        worst_rad_s = std::fmax(worst_rad_s, std::fabs(across - inside));
        EXPECT_NEAR(across, inside, kVelocityToleranceRadS)
            << basic_motion_name(a) << " -> " << basic_motion_name(b) << " " << kJointNames[j];
      }
    }
  }
  RecordProperty("handover_velocity_step_rad_s", std::to_string(largest_step_rad_s));
  RecordProperty("handover_velocity_step_off_steady_rad_s", std::to_string(worst_rad_s));
  std::printf("velocity step at a handover: up to %.4f rad/s, %.4f rad/s off a steady walk's\n",
              static_cast<double>(largest_step_rad_s), static_cast<double>(worst_rad_s));
}

// The COM of a pattern's sample `k` and its velocity (one-sided towards the pattern's
// inside), in the frame of the feet there.
struct FrameCom {
  float x_m, y_m, vx_m_s, vy_m_s;
};

FrameCom com_in_feet_frame(const WalkingPattern& p, std::size_t k, std::size_t inside) {
  const PatternSample& s = p.samples[k];
  const float fx = 0.5f * (s.feet[0].x_m + s.feet[1].x_m);
  const float fy = 0.5f * (s.feet[0].y_m + s.feet[1].y_m);
  const float yaw = 0.5f * (s.feet[0].yaw_rad + s.feet[1].yaw_rad);
  const float c = std::cos(yaw), sn = std::sin(yaw);
  const PatternSample& o = p.samples[inside];
  const float sign = inside > k ? 1.0f : -1.0f;
  const float vx = sign * (o.com_x_m - s.com_x_m) / p.period_s;
  const float vy = sign * (o.com_y_m - s.com_y_m) / p.period_s;
  const float dx = s.com_x_m - fx, dy = s.com_y_m - fy;
  return FrameCom{c * dx + sn * dy, -sn * dx + c * dy, c * vx + sn * vy, -sn * vx + c * vy};
}

TEST_F(ChainedWalkTest, EveryWalkingEndIsInTheHandoverState) {
  const GaitParams gait;
  const LibraryParams params;
  auto pattern = std::make_unique<WalkingPattern>();
  for (BasicMotion m : kChainedMotions) {
    const PatternEnds ends = chained_motion_ends(m);
    if (!ends.begins_walking && !ends.ends_walking) continue;
    ASSERT_EQ(plan_basic_motion(kModel, gait, params, gains_, m, &handover_, *pattern), Status::kOk)
        << basic_motion_name(m);
    EXPECT_EQ(pattern->clipped_steps, 0u) << basic_motion_name(m);
    const std::size_t n = pattern->count;
    // One sample's velocity differs from the state's by half a sample of acceleration.
    const float velocity_tolerance = std::fabs(handover_.com_ax_m_s2) * pattern->period_s +
                                     std::fabs(handover_.com_ay_m_s2) * pattern->period_s + 1e-4f;
    if (ends.begins_walking) {
      const FrameCom c = com_in_feet_frame(*pattern, 0, 1);
      EXPECT_NEAR(c.x_m, handover_.com_x_m, 1e-5f) << basic_motion_name(m);
      EXPECT_NEAR(c.y_m, handover_.com_y_m, 1e-5f) << basic_motion_name(m);
      EXPECT_NEAR(c.vx_m_s, handover_.com_vx_m_s, velocity_tolerance) << basic_motion_name(m);
      EXPECT_NEAR(c.vy_m_s, handover_.com_vy_m_s, velocity_tolerance) << basic_motion_name(m);
      // The feet as walking_feet places them: the frame of the motion's start.
      const StartFeet feet = walking_feet(gait, params.step_length_m);
      EXPECT_NEAR(pattern->samples[0].feet[1].x_m, feet.swing.x_m, 1e-6f);
      EXPECT_NEAR(pattern->samples[0].feet[0].x_m, feet.stance.x_m, 1e-6f);
      EXPECT_NEAR(pattern->samples[0].feet[0].y_m, feet.stance.y_m, 1e-6f);
    }
    if (ends.ends_walking) {
      const FrameCom c = com_in_feet_frame(*pattern, n - 1, n - 2);
      EXPECT_NEAR(c.x_m, handover_.com_x_m, 1e-5f) << basic_motion_name(m);
      EXPECT_NEAR(c.y_m, handover_.com_y_m, 1e-5f) << basic_motion_name(m);
      EXPECT_NEAR(c.vx_m_s, handover_.com_vx_m_s, velocity_tolerance) << basic_motion_name(m);
      EXPECT_NEAR(c.vy_m_s, handover_.com_vy_m_s, velocity_tolerance) << basic_motion_name(m);
      const PatternSample& s = pattern->samples[n - 1];
      EXPECT_TRUE(s.support[0] && s.support[1]) << basic_motion_name(m);
      EXPECT_NEAR(s.feet[0].yaw_rad, s.feet[1].yaw_rad, 1e-6f) << basic_motion_name(m);
    }
  }
}

TEST_F(ChainedWalkTest, EveryMotionIsBalancedWithinLimitsAndTheServoSpeed) {
  const GaitParams gait;
  for (std::size_t i = 0; i < kNumChainedMotions; ++i) {
    const char* name = basic_motion_name(kChainedMotions[i]);
    EXPECT_GE(reports_[i].zmp_margin_m, kMinMarginM) << name;
    EXPECT_LE(reports_[i].peak_speed_fraction, gait.speed_margin) << name;
    EXPECT_GE(reports_[i].sole_clearance_m, gait.foot_distance.clearance_m - 3e-4f) << name;
    EXPECT_GT(reports_[i].worst_limit_gap_rad, 0.0f) << name;
  }
}

TEST_F(ChainedWalkTest, StartWalksStopReturnsToStandingWithoutAJoin) {
  const GaitParams gait;
  JointArray<float> stand{};
  ASSERT_EQ(standing_pose(kModel, gait, stand), Status::kOk);
  const Motion& start = motion(BasicMotion::kWalkStart);
  const Motion& stop = motion(BasicMotion::kWalkStop);
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    EXPECT_NEAR(start.keyframes[0].angle_rad[j], stand[j], 2e-4f) << kJointNames[j];
    EXPECT_NEAR(stop.keyframes[stop.keyframe_count - 1].angle_rad[j], stand[j], 2e-4f)
        << kJointNames[j];
  }
  // start, every walk, stop: played back to back, with no transition between them and the
  // speed limiter idle; the ticks are the durations' sum.
  std::vector<const Motion*> sequence = {&start};
  for (BasicMotion m : beginning_walking()) {
    if (chained_motion_ends(m).ends_walking) sequence.push_back(&motion(m));
  }
  sequence.push_back(&stop);
  KeyframePlayer player(kModel, PlayerParams{});
  player.reset(start.keyframes[0].angle_rad);
  ASSERT_EQ(player.play_now(start), Status::kOk);
  std::size_t next = 1;
  long ticks = 0, expected = 0;
  for (const Motion* m : sequence) expected += std::lround(m->duration_s / 0.01f);
  JointArray<float> q{};
  while (player.busy()) {
    if (next < sequence.size() && player.current() == sequence[next - 1]) {
      if (player.enqueue(*sequence[next]) == Status::kOk) ++next;
    }
    STRIDE_EXPECT_NO_ALLOCATION(player.tick(q));
    ++ticks;
  }
  EXPECT_EQ(next, sequence.size());
  EXPECT_EQ(ticks, expected);
  EXPECT_EQ(player.speed_limited_ticks(), 0u);
  EXPECT_EQ(player.motions_completed(), sequence.size());
  for (std::size_t j = 0; j < kNumJoints; ++j) EXPECT_NEAR(q[j], stand[j], 2e-4f);
  // The displacements compose: start and stop walk half a stride each beyond their feet.
  const float stride_m = LibraryParams{}.step_length_m;
  EXPECT_NEAR(start.displacement.dx_m, 1.5f * stride_m, 1e-5f);
  EXPECT_NEAR(stop.displacement.dx_m, 0.5f * stride_m, 1e-5f);
  EXPECT_NEAR(motion(BasicMotion::kForward).displacement.dx_m, 6.0f * stride_m, 1e-5f);
}

// At step timings whose steps alone would hand over between two keyframes, walk_start's first
// double support is stretched by less than a keyframe: the library builds, and the start ends
// in the joints forward begins with.
TEST_F(ChainedWalkTest, AStartHandsOverOnAKeyframeAtAnyStepTiming) {
  for (const auto& [step_time_s, double_support] :
       {std::pair{0.44f, 0.1f}, std::pair{0.44f, 0.15f}, std::pair{0.46f, 0.15f}}) {
    GaitParams gait;
    gait.step_time_s = step_time_s;
    gait.double_support_ratio = double_support;
    auto library = std::make_unique<MotionLibrary>();
    auto scratch = std::make_unique<LibraryScratch>();
    std::array<MotionReport, kNumChainedMotions> reports{};
    std::size_t failed = 0;
    ASSERT_EQ(build_chained_library(kModel, gait, LibraryParams{}, gains_, *scratch, *library,
                                    reports, failed),
              Status::kOk)
        << step_time_s << " " << double_support << ": motion " << failed;
    const Motion* start = find_motion(*library, basic_motion_name(BasicMotion::kWalkStart));
    const Motion* forward = find_motion(*library, basic_motion_name(BasicMotion::kForward));
    ASSERT_NE(start, nullptr);
    ASSERT_NE(forward, nullptr);
    for (std::size_t j = 0; j < kNumJoints; ++j) {
      EXPECT_NEAR(start->keyframes[start->keyframe_count - 1].angle_rad[j],
                  forward->keyframes[0].angle_rad[j], kHandoverJointToleranceRad)
          << step_time_s << " " << double_support << " " << kJointNames[j];
    }
  }
}

TEST_F(ChainedWalkTest, PlanningAllocatesNothingAndRejectsABrokenParity) {
  const GaitParams gait;
  auto pattern = std::make_unique<WalkingPattern>();
  const StepCommand steady{LibraryParams{}.step_length_m, gait.foot_separation_m, 0.0f};
  const std::array<StepCommand, 3> steps = {steady, steady, steady};
  STRIDE_EXPECT_NO_ALLOCATION(
      EXPECT_EQ(plan_chained_walk(kModel, gait, gains_, handover_, PatternEnds{true, true},
                                  steps.data(), 2, *pattern),
                Status::kOk));
  expect_core_error(Status::kInvalidArgument);  // three steps end on the left foot
  EXPECT_EQ(plan_chained_walk(kModel, gait, gains_, handover_, PatternEnds{true, true},
                              steps.data(), 3, *pattern),
            Status::kInvalidArgument);
  expect_core_error(Status::kInvalidArgument);  // the last step turns
  const std::array<StepCommand, 2> turning = {steady,
                                              StepCommand{steady.s_x_m, steady.s_y_m, 0.1f}};
  EXPECT_EQ(plan_chained_walk(kModel, gait, gains_, handover_, PatternEnds{true, true},
                              turning.data(), 2, *pattern),
            Status::kInvalidArgument);
  expect_core_error(Status::kInvalidArgument);  // no handover stride
  EXPECT_EQ(plan_chained_walk(kModel, gait, gains_, WalkingHandover{}, PatternEnds{true, false},
                              steps.data(), 1, *pattern),
            Status::kInvalidArgument);
}

}  // namespace
}  // namespace stride::gait
