// The exact planner of docs/method.md §8 (local_planner.h): iterative deepening branch and bound
// over sequences, in the integer arithmetic of fixed_pose.h.
//
// Pass L (L = 1 .. horizon) visits the sequences of exactly L motions, depth first, children in
// increasing energy; shorter sequences were candidates in earlier passes. Every sequence of a
// pass is compared with the incumbent by the full answer rule, so neither the order of the
// passes nor that of the children changes the answer, only how soon the bounds bite. A prefix
// that reaches is not extended: its extensions cost at least as much (energies are >= 0 and
// micro-unit sums are exact) and have more motions.
//
// The bounds, for a prefix of d motions with end pose P, energy E and goal error (dist, angle),
// and rem = L - d motions still to add:
//  - A motion moves the position by at most r_j = isqrt(dx_j^2 + dy_j^2) + 2 micro-metres
//    (its length, plus the rounding of each rotated coordinate and of cos and sin), whatever
//    the heading, and turns by exactly t_j binary-angle units. So after rem motions the
//    distance to the goal is at least dist - rem r_max and the heading error at least
//    angle - rem t_max (triangle inequalities, in the plane and on the circle).
//  - Reaching needs dist <= pos_tol + rem r_max and angle <= angle_tol + rem t_max; the first
//    is tested on squares (d2 <= (pos_tol + rem r_max)^2), so no square root is taken.
//  - Once a sequence reaches, every sequence of pass L costs at least E + rem e_min; a prefix
//    whose bound exceeds the incumbent's energy, or equals it when the incumbent is shorter or
//    has lower indices, is pruned, and pass L is not started when L e_min already loses.
//  - While none reaches, a prefix that cannot reach is pruned when its miss bound,
//    max(0, floor(dist - rem r_max)) + heading term of max(0, angle - rem t_max), exceeds the
//    incumbent's miss; again tested on squares.
// All of it is integer arithmetic, so the bounds are exact: nothing is shrunk for rounding.
//
// The node budget (request.max_nodes, and request.expired on the host) stops the search with
// the incumbent: by the same rule the best of every sequence visited, status kBudget.
#include <cstdint>

#include "plan_rule.h"
#include "stride/planner/local_planner.h"

namespace stride::planner {
namespace {

using detail::better_nearest;
using detail::better_reaching;
using detail::lex_less;
using detail::record;

class ExactSearch {
 public:
  ExactSearch(const MotionTable& table, const PlanRequest& request)
      : n_(table.count), request_(request), rule_(make_goal_rule(request)) {
    std::uint64_t r_max = 0;
    std::uint64_t t_max = 0;
    e_min_ = energy_units(table.motions[0].energy);
    for (std::size_t i = 0; i < n_; ++i) {
      const BasicMotion& m = table.motions[i];
      step_[i] = fixed_step(m);
      units_[i] = energy_units(m.energy);
      const std::int64_t dx = step_[i].x_um;
      const std::int64_t dy = step_[i].y_um;
      const std::uint64_t r = isqrt(static_cast<std::uint64_t>(dx * dx + dy * dy)) + 2u;
      const std::uint64_t t = bam_between(0u, step_[i].theta_bam);
      if (r > r_max) r_max = r;
      if (t > t_max) t_max = t;
      if (units_[i] < e_min_) e_min_ = units_[i];
      // Children in increasing energy, equal energies by index (an insertion sort).
      std::size_t k = i;
      while (k > 0 && units_[order_[k - 1]] > units_[i]) {
        order_[k] = order_[k - 1];
        --k;
      }
      order_[k] = static_cast<std::uint8_t>(i);
    }
    for (std::size_t rem = 0; rem <= config::kMaxHorizon; ++rem) {
      cover_um_[rem] = rem * r_max;
      turn_bam_[rem] = rem * t_max;
      const std::uint64_t reach_um = rule_.pos_tol_um + cover_um_[rem];
      reach2_um2_[rem] = reach_um * reach_um;
    }
  }

  void run(Plan& out) {
    const FixedPose origin;
    const GoalError root = goal_error(origin, rule_);
    nodes_ = 1;
    record(best_, seq_.data(), 0, 0, origin, root, miss_um(root, rule_));
    have_reach_ = root.reached;
    if (!root.reached) {
      for (limit_ = 1; limit_ <= request_.horizon && !stopped_; ++limit_) {
        // Every sequence of this pass costs limit_ e_min or more and is longer than the
        // incumbent: at that energy it already loses.
        if (have_reach_ && static_cast<std::int64_t>(limit_) * e_min_ >= best_.energy_units) {
          break;
        }
        expand(0, origin, 0);
      }
    }
    out = best_;
    out.evaluated = nodes_;
    out.status = !stopped_                            ? PlanStatus::kExact
                 : best_.count == 0 && !best_.reached ? PlanStatus::kNone
                                                      : PlanStatus::kBudget;
  }

 private:
  // The children of the prefix seq_[0..depth) ending at `pose` with `energy` (micro-units).
  void expand(std::size_t depth, const FixedPose& pose, std::int64_t energy) {
    const CosSin cs = cos_sin(pose.theta_bam);
    const std::size_t rem_after = limit_ - depth - 1;  // motions still to add below a child
    for (std::size_t k = 0; k < n_; ++k) {
      const std::size_t i = order_[k];
      if (!may_place(request_, i, depth)) continue;
      const std::int64_t child_energy = energy + units_[i];
      seq_[depth] = static_cast<std::uint8_t>(i);
      // Children come in increasing energy: once one cannot beat the incumbent, none can.
      if (have_reach_ && energy_loses(depth + 1, child_energy, rem_after)) break;
      if (out_of_budget()) return;
      ++nodes_;
      const FixedPose child = compose(pose, cs, step_[i]);
      const GoalError e = goal_error(child, rule_);
      if (rem_after == 0) {
        consider(child, child_energy, e);
        continue;
      }
      if (e.reached || !worth_extending(e, rem_after)) continue;
      expand(depth + 1, child, child_energy);
      if (stopped_) return;
    }
  }

  // True when no sequence of this pass through the prefix seq_[0..depth) with `energy` and
  // `rem` motions to add can beat the reaching incumbent.
  bool energy_loses(std::size_t depth, std::int64_t energy, std::size_t rem) const {
    const std::int64_t at_least = energy + static_cast<std::int64_t>(rem) * e_min_;
    if (at_least != best_.energy_units) return at_least > best_.energy_units;
    return best_.count < limit_ || lex_less(best_.motion.data(), seq_.data(), depth);
  }

  // False when no extension by `rem` motions can reach, nor (while none reaches) be nearer.
  bool worth_extending(const GoalError& e, std::size_t rem) const {
    const bool can_reach =
        e.distance2_um2 <= reach2_um2_[rem] && e.angle_bam <= rule_.angle_tol_bam + turn_bam_[rem];
    if (can_reach || have_reach_) return can_reach;
    const std::uint64_t turn = turn_bam_[rem];
    const auto angle = static_cast<std::uint32_t>(e.angle_bam > turn ? e.angle_bam - turn : 0u);
    const std::int64_t need = best_.miss_um - angle_miss_um(angle, rule_) + 1;
    if (need <= 0) return false;
    const std::uint64_t far_um = static_cast<std::uint64_t>(need) + cover_um_[rem];
    return e.distance2_um2 < far_um * far_um;
  }

  // A sequence of the pass's full length: a candidate by the answer rule.
  void consider(const FixedPose& pose, std::int64_t energy, const GoalError& e) {
    if (e.reached) {
      if (!have_reach_ || better_reaching(energy, limit_, seq_.data(), best_)) {
        record(best_, seq_.data(), limit_, energy, pose, e, miss_um(e, rule_));
        have_reach_ = true;
      }
      return;
    }
    if (have_reach_) return;
    // The square root only for a pose that may be as near as the incumbent.
    const std::int64_t heading_um = angle_miss_um(e.angle_bam, rule_);
    const std::int64_t room_um = best_.miss_um - heading_um;
    if (room_um < 0) return;
    const auto above = static_cast<std::uint64_t>(room_um) + 1u;
    if (e.distance2_um2 >= above * above) return;
    const std::int64_t miss = static_cast<std::int64_t>(isqrt(e.distance2_um2)) + heading_um;
    if (better_nearest(miss, energy, limit_, seq_.data(), best_)) {
      record(best_, seq_.data(), limit_, energy, pose, e, miss);
    }
  }

  bool out_of_budget() {
    if (nodes_ >= request_.max_nodes ||
        ((nodes_ & (kExpiryPollNodes - 1)) == 0 && request_.expired != nullptr &&
         request_.expired(request_.expired_context))) {
      stopped_ = true;
    }
    return stopped_;
  }

  std::size_t n_;
  const PlanRequest& request_;
  GoalRule rule_;
  std::array<FixedPose, config::kMaxMotions> step_{};
  std::array<std::int64_t, config::kMaxMotions> units_{};  // the motions' energies, micro-units
  std::array<std::uint8_t, config::kMaxMotions> order_{};  // motion indices by energy
  std::int64_t e_min_ = 0;
  // Per number of motions still to add: the most they move (micro-metres) and turn (binary
  // angle), and the squared distance from which they cannot reach.
  std::array<std::uint64_t, config::kMaxHorizon + 1> cover_um_{};
  std::array<std::uint64_t, config::kMaxHorizon + 1> turn_bam_{};
  std::array<std::uint64_t, config::kMaxHorizon + 1> reach2_um2_{};
  std::size_t limit_ = 0;  // the pass's sequence length
  std::array<std::uint8_t, config::kMaxHorizon> seq_{};
  Plan best_;
  bool have_reach_ = false;
  bool stopped_ = false;
  std::uint32_t nodes_ = 0;
};

}  // namespace

Status plan_exact(const MotionTable& table, const PlanRequest& request, Plan& out) {
  const Status status = validate(table, request);
  if (!ok(status)) return status;
  ExactSearch search(table, request);
  search.run(out);
  return Status::kOk;
}

}  // namespace stride::planner
