// The exact planner of docs/method.md §8 (local_planner.h): depth-first branch and bound over
// sequences.
//
// Phase 1 looks for the best reaching sequence. At a node (a prefix p with end pose P and energy
// E_p that does not itself reach), any reaching extension p + q, q = (m_1 .. m_k), 1 <= k <= rem,
// satisfies, with r_i = |(dx_i, dy_i)| (a motion moves the position by exactly r_i, whatever the
// heading) and t_i = |dtheta_i|:
//   (a) sum r_i >= d_need = dist(P, goal) - pos_tol   (triangle inequality: the end position is
//       within pos_tol of the goal, and the path from P to it has length at most sum r_i);
//   (b) sum t_i >= a_need = |wrap(goal.theta - P.theta)| - angle_tol   (the circle distance obeys
//       the triangle inequality and the net turn is at most sum t_i);
//   (c) k >= k_min = max(1, ceil(d_need / r_max), ceil(a_need / t_max)), so k_min <= rem is needed;
//   (d) (a) and (b) at once: (sum r_i, sum t_i) is a sum of at most rem points (r_j, t_j), so it
//       lies in rem * conv({(r_j, t_j)} and (0, 0)); (d_need, a_need) must be dominated by a
//       point of that polygon (checked on its upper-right boundary, see shortfall()).
// Its energy is then E_p + sum e_i with, for every (u, v) >= 0 such that u r_j + v t_j <= e_j for
// every motion j (a point of the dual of the LP "min sum e_i x_i s.t. sum r_i x_i >= d_need,
// sum t_i x_i >= a_need, x >= 0"):
//   sum e_i >= u sum r_i + v sum t_i >= u d_need + v a_need          (weak LP duality)
//   sum e_i >= k_min * e_min.
// So LB = max(k_min e_min, max over a set of dual points of u d_need + v a_need) never exceeds the
// energy of any reaching extension: the bound is admissible, and pruning a node whose E_p + LB
// cannot beat the incumbent never loses the answer. The incumbent is beaten only by a smaller
// energy, or an equal energy with fewer motions, or an equal energy and count with lower indices:
// pruned() tests exactly that, so the order in which children are visited does not change the
// answer. They are visited by increasing bound, the most promising first, which finds a good
// incumbent early.
// A node that reaches is not extended: extensions cost at least as much (energies are >= 0 and
// the micro-unit sums are exact) and have more motions.
//
// The maths above is in real numbers; the planner's poses are floats and its bounds too. To stay
// exact for the objective, d_need and a_need are reduced by a slack far above the rounding of
// <= 8 compositions, the energy bound is shrunk by a relative 1e-4 and by the rounding of each
// motion's energy to micro-units, and ties in the bound are not pruned unless the tie rule
// already decides them.
//
// Phase 2 (only when nothing reaches) looks for the nearest end pose. For an extension of at most
// rem motions with (D, A) = (sum r_i, sum t_i): dist_end >= dist(P, goal) - D and angle_end >=
// angle(P, goal) - A (same triangle inequalities), so miss_end >= max(0, dist - D) +
// w max(0, angle - A) >= the minimum of that over (D, A) in the polygon of (d): an admissible
// bound on the miss. Nodes whose bound exceeds the incumbent's miss are pruned. The incumbent
// starts as a greedy walk and children are visited nearest first; every node is compared by the
// full rule, so neither changes the answer, only how soon the bound bites.
#include <cmath>

#include "exact_bounds.h"
#include "plan_rule.h"
#include "stride/planner/local_planner.h"

namespace stride::planner {
namespace {

using detail::better_nearest;
using detail::better_reaching;
using detail::Bounds;
using detail::larger;
using detail::lex_less;
using detail::make_bounds;
using detail::motion_pose;
using detail::record;
using detail::shortfall;
using math::Pose2;

constexpr float kEnergyShrink = 1.0f - 1e-4f;  // relative slack on energy bounds
// Absolute slack on energy bounds: half a micro-unit of rounding per motion of the horizon.
constexpr float kUnitsSlack = 0.5e-6f * static_cast<float>(config::kMaxHorizon);
constexpr float kSlackRad = 1e-4f;  // absolute slack on angle bounds

// Inserts child `i` at the end of order[0..count) and moves it forward past every child of a
// larger key (an insertion sort step: equal keys keep their visiting order).
template <typename Key>
void insert_ordered(std::array<std::uint8_t, config::kMaxMotions>& order, std::size_t count,
                    std::size_t i, Key key) {
  std::size_t k = count;
  while (k > 0 && key(order[k - 1]) > key(i)) {
    order[k] = order[k - 1];
    --k;
  }
  order[k] = static_cast<std::uint8_t>(i);
}

class ExactSearch {
 public:
  ExactSearch(const MotionTable& table, const PlanRequest& request)
      : motions_(table.motions), n_(table.count), request_(request) {
    make_bounds(table, request, bounds_);
    for (std::size_t i = 0; i < n_; ++i) units_[i] = energy_units(motions_[i].energy);
  }

  void run(Plan& out) {
    const Pose2 origin{};
    const GoalError root = goal_error(origin, request_);
    evaluated_ = 1;
    record(best_, seq_.data(), 0, 0, origin, root);
    if (!root.reached) {
      have_best_ = false;
      reach(0, origin, 0, root);
      if (!have_best_) {
        record(best_, seq_.data(), 0, 0, origin, root);  // the empty sequence is a candidate
        greedy_incumbent(origin, root);
        nearest(0, origin, 0, root);
      }
    }
    out = best_;
    out.evaluated = evaluated_;
  }

 private:
  // Phase 1 below a non-reaching node at `depth` with end pose `pose` and energy `energy`
  // (micro-units).
  void reach(std::size_t depth, const Pose2& pose, std::int64_t energy, const GoalError& error) {
    float at_least = 0.0f;
    if (!reach_bound(depth, energy, error, at_least) || pruned(depth, at_least)) return;
    const float c = std::cos(pose.theta_rad);
    const float s = std::sin(pose.theta_rad);
    std::array<Pose2, config::kMaxMotions> child;
    std::array<GoalError, config::kMaxMotions> child_error;
    std::array<float, config::kMaxMotions> child_bound;
    std::array<std::uint8_t, config::kMaxMotions> order;
    std::size_t open = 0;
    for (std::size_t i = 0; i < n_; ++i) {
      child[i] = math::compose(pose, c, s, motion_pose(motions_[i]));
      const std::int64_t child_energy = energy + units_[i];
      seq_[depth] = static_cast<std::uint8_t>(i);
      ++evaluated_;
      child_error[i] = goal_error(child[i], request_);
      if (child_error[i].reached) {
        if (!have_best_ || better_reaching(child_energy, depth + 1, seq_.data(), best_)) {
          record(best_, seq_.data(), depth + 1, child_energy, child[i], child_error[i]);
          have_best_ = true;
        }
        continue;
      }
      if (!reach_bound(depth + 1, child_energy, child_error[i], child_bound[i])) continue;
      // The most promising first.
      insert_ordered(order, open++, i, [&](std::size_t j) { return child_bound[j]; });
    }
    for (std::size_t k = 0; k < open; ++k) {
      const std::size_t i = order[k];
      seq_[depth] = static_cast<std::uint8_t>(i);
      if (pruned(depth + 1, child_bound[i])) continue;
      reach(depth + 1, child[i], energy + units_[i], child_error[i]);
    }
  }

  // False when no extension of the node can reach (a)-(d); else `at_least` = a lower bound on
  // the energy of any reaching extension, shrunk for rounding.
  bool reach_bound(std::size_t depth, std::int64_t energy, const GoalError& error,
                   float& at_least) {
    const std::size_t rem = request_.horizon - depth;
    if (rem == 0) return false;
    const float d_need = error.distance_m - request_.pos_tol_m - bounds_.slack_m;
    const float a_need = error.angle_rad - request_.angle_tol_rad - kSlackRad;
    const float frem = static_cast<float>(rem);
    float k_min = 1.0f;
    if (d_need > 0.0f) {
      if (d_need > frem * bounds_.r_max) return false;  // (a), (c): too far for rem motions
      k_min = larger(k_min, std::ceil(d_need / bounds_.r_max - 1e-3f));
    }
    if (a_need > 0.0f) {
      if (a_need > frem * bounds_.t_max) return false;  // (b), (c): too much turn
      k_min = larger(k_min, std::ceil(a_need / bounds_.t_max - 1e-3f));
    }
    const float dn = larger(d_need, 0.0f);
    const float an = larger(a_need, 0.0f);
    // (d): (d_need, a_need) must lie under rem times the frontier. The threshold only absorbs
    // the rounding of shortfall() itself.
    if ((dn > 0.0f || an > 0.0f) &&
        shortfall(bounds_, dn, an, frem, 1.0f) > 1e-5f * (1.0f + dn + an)) {
      return false;
    }
    float lb = k_min * bounds_.e_min;
    for (std::size_t k = 0; k < bounds_.dual_points; ++k) {
      lb = larger(lb, bounds_.u[k] * dn + bounds_.v[k] * an);
    }
    at_least = (energy_of_units(energy) + lb) * kEnergyShrink - kUnitsSlack;
    return true;
  }

  // True when no extension of seq_[0..depth) whose energy is at least `at_least` can beat the
  // incumbent: a smaller energy is impossible, and at equal energy it needs fewer motions or,
  // with as many, lower indices (extensions have depth + 1 motions or more).
  bool pruned(std::size_t depth, float at_least) const {
    if (!have_best_) return false;
    if (at_least > best_.energy) return true;
    if (at_least < best_.energy) return false;
    if (depth + 1 > best_.count) return true;
    return depth + 1 == best_.count && lex_less(best_.motion.data(), seq_.data(), depth);
  }

  // Phase 2 starts from a good incumbent, so its bound prunes from the first node: the walk
  // that always takes the motion ending nearest the goal. It is only a candidate; the search
  // below compares every node by the full rule, so the answer does not depend on it.
  void greedy_incumbent(Pose2 pose, GoalError error) {
    std::int64_t energy = 0;
    for (std::size_t depth = 0; depth < request_.horizon; ++depth) {
      const float c = std::cos(pose.theta_rad);
      const float s = std::sin(pose.theta_rad);
      std::size_t pick = 0;
      Pose2 pick_pose;
      GoalError pick_error;
      for (std::size_t i = 0; i < n_; ++i) {
        const Pose2 child = math::compose(pose, c, s, motion_pose(motions_[i]));
        const GoalError e = goal_error(child, request_);
        ++evaluated_;
        if (i == 0 || e.miss < pick_error.miss) {
          pick = i;
          pick_pose = child;
          pick_error = e;
        }
      }
      if (!(pick_error.miss < error.miss)) break;  // no motion helps any more
      seq_[depth] = static_cast<std::uint8_t>(pick);
      energy += units_[pick];
      pose = pick_pose;
      error = pick_error;
      if (better_nearest(error.miss, energy, depth + 1, seq_.data(), best_)) {
        record(best_, seq_.data(), depth + 1, energy, pose, error);
      }
    }
  }

  // Phase 2: the node at `depth` is a candidate; then its extensions, unless none can be nearer.
  // Children are visited nearest first, so good incumbents come early.
  void nearest(std::size_t depth, const Pose2& pose, std::int64_t energy, const GoalError& error) {
    if (depth > 0 && better_nearest(error.miss, energy, depth, seq_.data(), best_)) {
      record(best_, seq_.data(), depth, energy, pose, error);
    }
    const std::size_t rem = request_.horizon - depth;
    if (rem == 0 || nearest_bound(error, rem) > best_.miss) return;
    const float c = std::cos(pose.theta_rad);
    const float s = std::sin(pose.theta_rad);
    std::array<Pose2, config::kMaxMotions> child;
    std::array<GoalError, config::kMaxMotions> child_error;
    std::array<std::uint8_t, config::kMaxMotions> order;
    for (std::size_t i = 0; i < n_; ++i) {
      child[i] = math::compose(pose, c, s, motion_pose(motions_[i]));
      child_error[i] = goal_error(child[i], request_);
      ++evaluated_;
      insert_ordered(order, i, i, [&](std::size_t j) { return child_error[j].miss; });
    }
    for (std::size_t k = 0; k < n_; ++k) {
      const std::size_t i = order[k];
      seq_[depth] = static_cast<std::uint8_t>(i);
      nearest(depth + 1, child[i], energy + units_[i], child_error[i]);
    }
  }

  // Lower bound on the miss of any sequence of at most `rem` more motions.
  float nearest_bound(const GoalError& error, std::size_t rem) const {
    return shortfall(bounds_, error.distance_m - bounds_.slack_m, error.angle_rad - kSlackRad,
                     static_cast<float>(rem), request_.angle_weight_m_per_rad);
  }

  const BasicMotion* motions_;
  std::size_t n_;
  std::array<std::int64_t, config::kMaxMotions> units_{};  // the motions' energies, micro-units
  const PlanRequest& request_;
  Bounds bounds_;
  std::array<std::uint8_t, config::kMaxHorizon> seq_{};
  Plan best_;
  bool have_best_ = false;
  std::uint32_t evaluated_ = 0;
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
