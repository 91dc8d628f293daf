// The paper's random planner (paper §3.3 steps 1-9), as documented at plan_random() in
// local_planner.h.
#include "plan_rule.h"
#include "stride/planner/local_planner.h"
#include "stride/planner/pcg32.h"

namespace stride::planner {

using detail::better_nearest;
using detail::better_reaching;
using detail::record;

Status plan_random(const MotionTable& table, const PlanRequest& request,
                   const RandomPlannerParams& params, Plan& out) {
  const Status status = validate(table, request);
  if (!ok(status)) return status;
  if (params.samples == 0) {
    return report_error(Status::kInvalidArgument, "planner: random planner needs samples >= 1");
  }
  const std::size_t n = table.count;
  const std::uint32_t max_rejections =
      params.max_rejections != 0 ? params.max_rejections : static_cast<std::uint32_t>(4 * n);
  Pcg32 rng(params.seed);

  // Step 1: the library is installed; the miss of the start pose.
  const GoalRule rule = make_goal_rule(request);
  const FixedPose origin;
  const GoalError root = goal_error(origin, rule);
  const std::int64_t root_miss = miss_um(root, rule);
  std::array<std::uint8_t, config::kMaxHorizon> seq{};
  Plan reaching;  // cheapest feasible sequence so far
  bool have_reaching = root.reached;
  Plan nearest;  // nearest sequence so far (used when none is feasible)
  record(nearest, seq.data(), 0, 0, origin, root, root_miss);
  if (root.reached) reaching = nearest;

  std::uint32_t draws = 0;
  while (!root.reached && draws < params.samples) {
    // One trial: a sequence grown from the start pose.
    FixedPose pose = origin;
    std::int64_t energy = 0;  // micro-units
    std::int64_t miss = root_miss;
    std::size_t count = 0;
    std::uint32_t rejections = 0;
    CosSin cs;
    while (count < request.horizon && draws < params.samples) {
      // Step 2: draw a motion at random and execute it (on the model).
      const std::uint32_t k = rng.below(static_cast<std::uint32_t>(n));
      ++draws;
      if (!may_place(request, k, count)) {
        if (++rejections >= max_rejections) break;
        continue;
      }
      const FixedPose next = compose(pose, cs, fixed_step(table.motions[k]));
      // Step 3: its distance to the goal.
      const GoalError e = goal_error(next, rule);
      const std::int64_t next_miss = miss_um(e, rule);
      if (!(next_miss < miss)) {  // Step 6: not closer, draw again
        if (++rejections >= max_rejections) break;
        continue;
      }
      // Step 5: keep it, accumulate its energy.
      seq[count++] = static_cast<std::uint8_t>(k);
      pose = next;
      cs = cos_sin(pose.theta_bam);
      energy += energy_units(table.motions[k].energy);
      miss = next_miss;
      rejections = 0;
      if (better_nearest(miss, energy, count, seq.data(), nearest)) {
        record(nearest, seq.data(), count, energy, pose, e, miss);
      }
      // Steps 7-8: a feasible sequence; the cheapest of them is the answer.
      if (e.reached) {
        if (!have_reaching || better_reaching(energy, count, seq.data(), reaching)) {
          record(reaching, seq.data(), count, energy, pose, e, miss);
          have_reaching = true;
        }
        break;
      }
    }
  }
  out = have_reaching ? reaching : nearest;
  out.evaluated = draws;
  out.status = root.reached                     ? PlanStatus::kExact
               : out.count == 0 && !out.reached ? PlanStatus::kNone
                                                : PlanStatus::kBudget;
  return Status::kOk;
}

}  // namespace stride::planner
