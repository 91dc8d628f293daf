// The local planner of docs/method.md §8 (paper §3.3): choose at most n basic motions that take the
// robot from where it stands (the origin of its own frame) to a local goal pose, spending the
// least energy. Two planners share one problem and one answer rule:
//
//  - plan_exact():  branch and bound over all sequences, provably the docs/method.md §8 answer
//                   (within a node budget: past it, the best sequence found so far, flagged);
//  - plan_random(): the paper's randomised planner (draw, keep if closer, collect feasible
//                   sequences, take the cheapest), seeded so that runs repeat.
//
// The answer rule (docs/method.md §8). A sequence's end pose is composed left to right from the
// origin in the planner's integer arithmetic (fixed_pose.h: micro-metres and a binary angle).
// It "reaches" the goal when its end position lies within pos_tol_m of the goal position and
// its heading within angle_tol_rad of the goal heading, both compared in that arithmetic
// (make_goal_rule(), goal_error()). Among sequences of 0..horizon motions (the empty sequence
// included: a goal already within tolerance costs nothing) of the motions `motions` allows,
// opening with one first_motions allows, the answer is the reaching one of
// least total energy; ties go to fewer motions, then to the lexicographically smaller list of
// motion indices. If none reaches, the answer is the sequence whose end pose is nearest the
// goal, by miss = distance + angle_weight_m_per_rad * |heading error| in whole micro-metres
// (miss_um()), then least energy, then fewer motions, then lower indices.
//
// Energies are compared in whole micro-units (energy_units(): each motion's energy rounded once
// to 1e-6 of its unit), whose sums are exact: the same motions in another order have equal
// energies, and a tie goes to the rule's next key.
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
#include "stride/planner/fixed_pose.h"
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

/// The largest |dx_m|, |dy_m| of a motion and |x_m|, |y_m| of a goal, metres: what
/// config::kMaxHorizon motions and the goal span fits the integer micro-metres of fixed_pose.h.
inline constexpr float kMaxStepM = 10.0f;
inline constexpr float kMaxGoalM = 1000.0f;

/// The largest miss weight, metres per radian (the miss's integer terms stay inside 64 bits).
inline constexpr float kMaxAngleWeightMPerRad = 100.0f;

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

/// The exact planner's default node budget: poses it may compute before it gives up with the
/// best sequence so far. Horizon 3 over config::kMaxMotions motions never needs as many; a
/// horizon 6 search that does stops within the ARM budget of docs/bench-arm.md.
inline constexpr std::uint32_t kDefaultMaxNodes = 100000;

/// How often (in nodes) the exact planner asks PlanRequest::expired.
inline constexpr std::uint32_t kExpiryPollNodes = 1024;

/// A motion mask holding every motion: as PlanRequest::first_motions, any may open a plan; as
/// ::motions, any may be in one.
inline constexpr std::uint32_t kAnyMotion = ~std::uint32_t{0};
static_assert(config::kMaxMotions <= 32, "a motion mask holds one bit per motion");

/// What to plan for.
struct PlanRequest {
  math::Pose2 goal{};                 ///< local goal in the robot frame
  std::size_t horizon = 3;            ///< at most this many motions, 1..config::kMaxHorizon
  float pos_tol_m = 0.03f;            ///< position tolerance, metres (>= 0)
  float angle_tol_rad = 0.17453293f;  ///< heading tolerance, radians (>= 0; default 10 deg)
  float angle_weight_m_per_rad = kDefaultAngleWeightMPerRad;  ///< miss weight (0..100)
  /// The motions a sequence may open with, bit k for motion k (at least one of the table's):
  /// a receding horizon plays only a plan's first motion, so the caller may rule some out.
  std::uint32_t first_motions = kAnyMotion;
  /// The motions a sequence may hold anywhere, bit k for motion k.
  std::uint32_t motions = kAnyMotion;
  /// Exact planner: at most this many nodes (>= 1; the empty sequence is the first). The
  /// deterministic bound: the same request gives the same answer on every machine.
  std::uint32_t max_nodes = kDefaultMaxNodes;
  /// Exact planner, optional time budget (host): polled every kExpiryPollNodes nodes with
  /// `expired_context`; true stops the search as the node budget does.
  bool (*expired)(const void* context) = nullptr;
  const void* expired_context = nullptr;  ///< passed to `expired`
};

/// Motion `index`'s bit in PlanRequest::first_motions and ::motions.
inline constexpr std::uint32_t motion_bit(std::size_t index) { return std::uint32_t{1} << index; }

/// Whether `request` lets a sequence hold motion `index` anywhere ...
inline bool may_hold(const PlanRequest& request, std::size_t index) {
  return (request.motions & motion_bit(index)) != 0u;
}

/// ... and open with it.
inline bool may_open_with(const PlanRequest& request, std::size_t index) {
  return may_hold(request, index) && (request.first_motions & motion_bit(index)) != 0u;
}

/// Whether `request` lets a sequence hold motion `index` at `position` (0: the first).
inline bool may_place(const PlanRequest& request, std::size_t index, std::size_t position) {
  return position == 0 ? may_open_with(request, index) : may_hold(request, index);
}

/// Settings of the random planner.
struct RandomPlannerParams {
  std::uint64_t seed = 1;            ///< PRNG seed: same seed, same answer
  std::uint32_t samples = 2000;      ///< budget: motion draws in total over all trials (>= 1)
  std::uint32_t max_rejections = 0;  ///< draws without progress before a trial is abandoned;
                                     ///< 0 means 4 x the number of motions
};

/// How a plan was found.
enum class PlanStatus : std::uint8_t {
  kExact,   ///< the answer rule's answer, proven (reaching or, if none reaches, the nearest)
  kBudget,  ///< the budget ran out: the best sequence found so far, not proven best
  kNone,    ///< the budget ran out before any sequence beat standing still: no plan
};

/// A planned sequence and how it was found.
struct Plan {
  std::array<std::uint8_t, config::kMaxHorizon> motion{};  ///< motion indices, in order
  std::size_t count = 0;                                   ///< motions used, 0..horizon
  bool reached = false;                                    ///< end pose within both tolerances
  float energy = 0.0f;                                     ///< total energy of the sequence
  std::int64_t energy_units = 0;                           ///< the same in micro-units
  math::Pose2 end_pose{};                  ///< end pose in the robot frame (to_float of end_fixed)
  FixedPose end_fixed{};                   ///< the same in the planner's arithmetic
  float miss = 0.0f;                       ///< miss_um in metres
  std::int64_t miss_um = 0;                ///< distance + weight * |heading error| at the end pose
  std::uint32_t evaluated = 0;             ///< poses computed (exact: search nodes; random: draws)
  PlanStatus status = PlanStatus::kExact;  ///< proven, or what the budget left
};

/// A motion's displacement in the planner's arithmetic.
inline FixedPose fixed_step(const BasicMotion& m) {
  return FixedPose{to_um(m.dx_m), to_um(m.dy_m), to_bam(m.dtheta_rad)};
}

/// The end pose of `count` motions `seq` of `table`, composed left to right from the origin.
inline FixedPose end_pose(const MotionTable& table, const std::uint8_t* seq, std::size_t count) {
  FixedPose pose;
  for (std::size_t i = 0; i < count; ++i) pose = compose(pose, fixed_step(table.motions[seq[i]]));
  return pose;
}

/// A request's goal and tolerances in the planner's arithmetic.
struct GoalRule {
  FixedPose goal{};
  std::uint32_t pos_tol_um = 0;     ///< whole micro-metres (pos_tol_m rounded, at most 2^31 - 1)
  std::uint64_t pos_tol2_um2 = 0;   ///< its square
  std::uint32_t angle_tol_bam = 0;  ///< binary angle (angle_tol_rad rounded, at most pi)
  std::uint64_t weight_um = 0;      ///< angle_weight_m_per_rad as micro-metres per half turn
};

/// The rule of `request` (validated).
inline GoalRule make_goal_rule(const PlanRequest& request) {
  GoalRule r;
  r.goal = to_fixed(request.goal);
  const double tol_um = static_cast<double>(request.pos_tol_m) * 1e6;
  r.pos_tol_um =
      static_cast<std::uint32_t>(std::llround(tol_um < 2147483647.0 ? tol_um : 2147483647.0));
  r.pos_tol2_um2 = static_cast<std::uint64_t>(r.pos_tol_um) * r.pos_tol_um;
  const double tol_bam =
      static_cast<double>(request.angle_tol_rad) / math::kPiDouble * 2147483648.0;
  r.angle_tol_bam =
      static_cast<std::uint32_t>(std::llround(tol_bam < 2147483648.0 ? tol_bam : 2147483648.0));
  r.weight_um = static_cast<std::uint64_t>(
      std::llround(static_cast<double>(request.angle_weight_m_per_rad) * math::kPiDouble * 1e6));
  return r;
}

/// How far a pose is from the goal, and whether within tolerance.
struct GoalError {
  std::uint64_t distance2_um2 = 0;  ///< squared distance between the positions
  std::uint32_t angle_bam = 0;      ///< |heading error|, binary angle in [0, 2^31]
  bool reached = false;             ///< both within the rule's tolerances
};

/// The goal error of `end_pose` under `rule`: the one definition both planners (and any
/// oracle) use for "reaches".
inline GoalError goal_error(const FixedPose& end_pose, const GoalRule& rule) {
  GoalError e;
  const std::int64_t dx = static_cast<std::int64_t>(rule.goal.x_um) - end_pose.x_um;
  const std::int64_t dy = static_cast<std::int64_t>(rule.goal.y_um) - end_pose.y_um;
  e.distance2_um2 = static_cast<std::uint64_t>(dx * dx) + static_cast<std::uint64_t>(dy * dy);
  e.angle_bam = bam_between(end_pose.theta_bam, rule.goal.theta_bam);
  e.reached = e.distance2_um2 <= rule.pos_tol2_um2 && e.angle_bam <= rule.angle_tol_bam;
  return e;
}

/// The heading term of the miss, micro-metres (rounded down).
inline std::int64_t angle_miss_um(std::uint32_t angle_bam, const GoalRule& rule) {
  return static_cast<std::int64_t>((rule.weight_um * angle_bam) >> 31);
}

/// The miss of a goal error, micro-metres: the whole micro-metres of the distance (rounded
/// down) plus the heading term: the one definition of "nearest".
inline std::int64_t miss_um(const GoalError& e, const GoalRule& rule) {
  return static_cast<std::int64_t>(isqrt(e.distance2_um2)) + angle_miss_um(e.angle_bam, rule);
}

/// Checks a motion table and a request: kInvalidArgument for an empty table, a null table, a
/// motion with non-finite fields, |dtheta_rad| > pi, |dx_m| or |dy_m| > kMaxStepM, negative
/// duration, an energy outside 0..kMaxEnergy, a non-finite goal or one beyond kMaxGoalM,
/// negative/non-finite tolerances, a weight outside 0..kMaxAngleWeightMPerRad, a node budget
/// of 0, or first_motions that let no motion of the table open a sequence; kCapacityExceeded
/// for more than config::kMaxMotions motions; kOutOfRange for a horizon of 0 or above
/// config::kMaxHorizon.
Status validate(const MotionTable& table, const PlanRequest& request);

/// The exact planner: the answer of docs/method.md §8, found by iterative deepening branch and
/// bound with admissible energy and miss bounds (see exact_planner.cpp); status kExact. When
/// request.max_nodes or request.expired stops it first, the best sequence found so far by the
/// same rule, status kBudget (kNone when that is still the empty sequence and it does not
/// reach). Errors as validate(); `out` is untouched on error.
Status plan_exact(const MotionTable& table, const PlanRequest& request, Plan& out);

/// The paper's random planner (paper §3.3, steps 1-9): each trial starts at the origin and draws
/// motions uniformly; a draw is kept when it brings the miss strictly down, and the trial ends
/// when the goal is reached (a feasible sequence), when `horizon` motions are kept, or after
/// `max_rejections` draws in a row without progress. Trials repeat until `samples` draws are
/// spent; the answer rule above picks among every sequence the trials kept. Its answer is never
/// better than plan_exact()'s; status kExact only when the empty sequence reaches, else kBudget
/// (kNone when no kept sequence beat standing still). The node budget and `expired` do not
/// apply (`samples` is its budget). Errors as validate(), and kInvalidArgument for
/// samples == 0.
Status plan_random(const MotionTable& table, const PlanRequest& request,
                   const RandomPlannerParams& params, Plan& out);

}  // namespace stride::planner
