// One cycle of the marathon as the robot runs it (paper §3.3-3.4): the decision of
// marathon_decision.h says what to do and where the line leads; the local planner picks the
// least-energy basic motions toward that local goal; the first of them is played, and the next
// cycle plans again from what the camera then sees (a receding horizon).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "stride/config.h"
#include "stride/decision/marathon_decision.h"
#include "stride/decision/param_ranges.h"
#include "stride/math/se2.h"
#include "stride/planner/local_planner.h"
#include "stride/status.h"

namespace stride::decision {

inline constexpr std::size_t kIntentCount = static_cast<std::size_t>(Intent::kStop) + 1;

/// No motion for this intent in the library.
inline constexpr std::int16_t kNoMotion = -1;

/// How the controller plans toward the decision's goal (planner::PlanRequest without its goal),
/// each in its closed range [min, max]. The defaults are the tuning that runs
/// (data/marathon.yaml holds the same values under `plan:`).
struct PlanParams {
  /// Plan with the exact planner (true) or play the decision's intent directly (false).
  bool use_planner = true;
  std::size_t horizon = 3;  // at most this many motions a plan [1, config::kMaxHorizon]
  // The goal is met within these: it is looked at again after one motion, and a tighter
  // position bought side-steps the next look would not have needed; a looser heading let a
  // veer meet a goal straight ahead as well as the straight motion did, and the robot wove.
  float pos_tol_m = 0.08f;                                             // m, >= 0 [0, 1]
  float angle_tol_rad = 0.104719758f;                                  // 6 deg, >= 0 [0, pi]
  float angle_weight_m_per_rad = planner::kDefaultAngleWeightMPerRad;  // the miss's heading
                                                                       // weight, m/rad [0, 10]
  // The exact planner's node budget: past it, the best plan so far [1, 4e9].
  std::uint32_t max_nodes = planner::kDefaultMaxNodes;
  // Which motions a plan may hold and open with (only its first motion is played): a motion
  // that takes the robot back farther than step_back_m is a step back, ruled out while the goal
  // is ahead (a turn on the spot drifts back a few millimetres); in follow and curve modes the
  // first motion walks on farther than walk_on_m. m [0, 1]
  float step_back_m = 0.05f;
  float walk_on_m = 0.05f;
  // A motion that turns more than side_turn_rad, or moves sideways more than side_shift_m, to
  // one side goes that way: no plan opens that way against the decision's correction, and
  // beside a straight line a correction's plan opens with a motion that goes its way (turns,
  // for a turn; moves, for a side step). The straight motions veer by a few tenths of a degree
  // and drift by a few millimetres. rad [0, pi], m [0, 1]
  float side_turn_rad = 0.05f;
  float side_shift_m = 0.02f;
};

/// Key, field and range of each PlanParams field (see param_ranges.h).
template <class P, class F>
if_params_t<P, PlanParams> visit_params(P& p, F&& f) {
  f("use_planner", p.use_planner, false, true);
  f("horizon", p.horizon, std::size_t{1}, config::kMaxHorizon);
  f("pos_tol_m", p.pos_tol_m, 0.0f, 1.0f);
  f("angle_tol_rad", p.angle_tol_rad, 0.0f, math::kPi);
  f("angle_weight_m_per_rad", p.angle_weight_m_per_rad, 0.0f, 10.0f);
  f("max_nodes", p.max_nodes, std::uint32_t{1}, std::uint32_t{4000000000u});
  f("step_back_m", p.step_back_m, 0.0f, 1.0f);
  f("walk_on_m", p.walk_on_m, 0.0f, 1.0f);
  f("side_turn_rad", p.side_turn_rad, 0.0f, math::kPi);
  f("side_shift_m", p.side_shift_m, 0.0f, 1.0f);
}

/// kOutOfRange naming the first field outside its range.
Status validate(const PlanParams& params);

/// The plan request for `goal` under `params`.
planner::PlanRequest plan_request(const PlanParams& params, const math::Pose2& goal);

/// Constant configuration of the controller.
struct ControllerConfig {
  DecisionParams decision{};
  /// Horizon and tolerances of the plans, and whether to plan at all (the intent's motion is
  /// also played when the library has no measured energies).
  PlanParams plan{};
  /// Index in the motion table of the motion that carries out each intent (kNoMotion: none;
  /// kStop always plays nothing).
  std::array<std::int16_t, kIntentCount> intent_motion{};
};

/// The name of the library motion that carries out `intent` (include/stride/gait/basic_motions.h),
/// from which intent_motion is filled; nullptr for kStop, which plays nothing.
const char* intent_motion_name(Intent intent);

/// What one cycle chose.
struct ControllerStep {
  Decision decision{};
  planner::Plan plan{};             // meaningful when planned
  bool planned = false;             // the planner chose `motion`
  std::int16_t motion = kNoMotion;  // index to play next; kNoMotion: stand still
};

/// Checks the configuration against the table: the decision's parameters, every intent's motion
/// index inside the table, and (when planning) the plan request. kInvalidArgument or
/// kOutOfRange otherwise.
Status validate(const ControllerConfig& config, const planner::MotionTable& table);

/// Runs one cycle. Errors only from the planner (the step then falls back to the intent's
/// motion and the error is returned after `out` is filled, so the robot never stalls silently).
Status control_step(const ControllerConfig& config, const planner::MotionTable& table,
                    MarathonState& state, const LineCue& line, const MarkerCue& marker,
                    const TiltCue& tilt, bool finish_crossed, ControllerStep& out,
                    const HeadingCue& heading = {});

}  // namespace stride::decision
