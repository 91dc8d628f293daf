// The local planner of docs/method.md §8 (paper §3.3): choose at most n basic motions that take the
// robot from where it stands (the origin of its own frame) to a local goal pose, spending the
// least energy. Two planners share one problem and one answer rule:
//
//  - plan_exact():  branch and bound over all sequences, provably the docs/method.md §8 answer;
//  - plan_random(): the paper's randomised planner (draw, keep if closer, collect feasible
//                   sequences, take the cheapest), seeded so that runs repeat.
//
// The answer rule (docs/method.md §8). A sequence "reaches" the goal when its end pose lies within
// pos_tol_m of the goal position and within angle_tol_rad of the goal heading. Among sequences
// of 0..horizon motions (the empty sequence included: a goal already within tolerance costs
// nothing), the answer is the reaching one of least total energy; ties go to fewer motions, then
// to the lexicographically smaller list of motion indices. If none reaches, the answer is the
// sequence whose end pose is nearest the goal, by miss = distance_m + angle_weight_m_per_rad *
// |heading error|, then least energy, then fewer motions, then lower indices.
//
// Energies are compared in whole micro-units (energy_units(): each motion's energy rounded once
// to 1e-6 of its unit), whose sums are exact: the same motions in another order have equal
// energies, and a tie goes to the rule's next key. End poses are composed left to right from the
// identity with math::compose(), exactly as a plain enumeration would, so "reaches" and
// "nearest" refer to those float values.
//
// Nothing here allocates; the library size and the horizon are bounded by config::kMaxMotions
// and config::kMaxHorizon.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "stride/config.h"
#include "stride/math/se2.h"
#include "stride/status.h"

namespace stride::planner {

/// One basic motion M(k, t, d, theta, e) of the paper, as the planner sees it: its displacement
/// as a relative pose in the robot's frame at the motion's start, its duration and its energy
/// (docs/method.md §7; any consistent unit, non-negative). k is the motion's index in the table.
struct BasicMotion {
  float dx_m = 0.0f;        ///< forward displacement, metres
  float dy_m = 0.0f;        ///< leftward displacement, metres
  float dtheta_rad = 0.0f;  ///< turn, radians, |dtheta_rad| <= pi, counter-clockwise positive
  float duration_s = 0.0f;  ///< time to execute, seconds (>= 0; not used by the answer rule)
  float energy = 0.0f;      ///< measured energy E of docs/method.md §7 (0..kMaxEnergy)
};

/// The largest energy of one motion (in its unit), so that micro-unit sums fit 64 bits.
inline constexpr float kMaxEnergy = 1e9f;

/// An energy in the answer rule's whole micro-units (docs/method.md §8).
inline std::int64_t energy_units(float energy) {
  return static_cast<std::int64_t>(std::llround(static_cast<double>(energy) * 1e6));
}

/// Micro-units back in the motions' unit.
inline float energy_of_units(std::int64_t units) {
  return static_cast<float>(static_cast<double>(units) * 1e-6);
}

/// A read-only view of the motion library: `count` motions at `motions`.
struct MotionTable {
  const BasicMotion* motions = nullptr;  ///< first motion
  std::size_t count = 0;                 ///< 1..config::kMaxMotions
};

/// Default weight of the heading error in the miss measure: 0.2 m per radian, so that the
/// default tolerances (0.03 m, 10 deg = 0.035 m) weigh about the same.
inline constexpr float kDefaultAngleWeightMPerRad = 0.2f;

/// What to plan for.
struct PlanRequest {
  math::Pose2 goal{};                 ///< local goal in the robot frame
  std::size_t horizon = 3;            ///< at most this many motions, 1..config::kMaxHorizon
  float pos_tol_m = 0.03f;            ///< position tolerance, metres (>= 0)
  float angle_tol_rad = 0.17453293f;  ///< heading tolerance, radians (>= 0; default 10 deg)
  float angle_weight_m_per_rad = kDefaultAngleWeightMPerRad;  ///< miss weight (>= 0)
};

/// Settings of the random planner.
struct RandomPlannerParams {
  std::uint64_t seed = 1;            ///< PRNG seed: same seed, same answer
  std::uint32_t samples = 2000;      ///< budget: motion draws in total over all trials (>= 1)
  std::uint32_t max_rejections = 0;  ///< draws without progress before a trial is abandoned;
                                     ///< 0 means 4 x the number of motions
};

/// A planned sequence and how it was found.
struct Plan {
  std::array<std::uint8_t, config::kMaxHorizon> motion{};  ///< motion indices, in order
  std::size_t count = 0;                                   ///< motions used, 0..horizon
  bool reached = false;                                    ///< end pose within both tolerances
  float energy = 0.0f;                                     ///< total energy of the sequence
  std::int64_t energy_units = 0;                           ///< the same in micro-units
  math::Pose2 end_pose{};                                  ///< end pose in the robot frame
  float miss = 0.0f;            ///< distance_m + weight * |heading error| at the end pose
  std::uint32_t evaluated = 0;  ///< poses computed (exact: search nodes; random: draws)
};

/// How far a pose is from the goal: distance, heading error, and whether within tolerance.
struct GoalError {
  float distance_m = 0.0f;  ///< distance between the positions
  float angle_rad = 0.0f;   ///< |heading error|, radians in [0, pi]
  float miss = 0.0f;        ///< distance_m + angle_weight_m_per_rad * angle_rad
  bool reached = false;     ///< distance_m <= pos_tol_m and angle_rad <= angle_tol_rad
};

/// The goal error of `end_pose` under `request`: the one definition both planners (and any
/// oracle) use for "reaches" and "nearest".
inline GoalError goal_error(const math::Pose2& end_pose, const PlanRequest& request) {
  GoalError e;
  e.distance_m = math::distance_m(end_pose, request.goal);
  e.angle_rad = math::angle_between_rad(end_pose, request.goal);
  e.miss = e.distance_m + request.angle_weight_m_per_rad * e.angle_rad;
  e.reached = e.distance_m <= request.pos_tol_m && e.angle_rad <= request.angle_tol_rad;
  return e;
}

/// Checks a motion table and a request: kInvalidArgument for an empty table, a null table, a
/// motion with non-finite fields, |dtheta_rad| > pi, negative duration, an energy outside
/// 0..kMaxEnergy, a non-finite
/// goal, or negative/non-finite tolerances or weight; kCapacityExceeded for more than
/// config::kMaxMotions motions; kOutOfRange for a horizon of 0 or above config::kMaxHorizon.
Status validate(const MotionTable& table, const PlanRequest& request);

/// The exact planner: the answer of docs/method.md §8, found by depth-first branch and bound with
/// admissible energy and miss bounds (see exact_planner.cpp). Errors as validate(); `out` is
/// untouched on error.
Status plan_exact(const MotionTable& table, const PlanRequest& request, Plan& out);

/// The paper's random planner (paper §3.3, steps 1-9): each trial starts at the origin and draws
/// motions uniformly; a draw is kept when it brings the miss strictly down, and the trial ends
/// when the goal is reached (a feasible sequence), when `horizon` motions are kept, or after
/// `max_rejections` draws in a row without progress. Trials repeat until `samples` draws are
/// spent; the answer rule above picks among every sequence the trials kept. Its answer is never
/// better than plan_exact()'s. Errors as validate(), and kInvalidArgument for samples == 0.
Status plan_random(const MotionTable& table, const PlanRequest& request,
                   const RandomPlannerParams& params, Plan& out);

}  // namespace stride::planner
