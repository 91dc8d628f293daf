// The local planners of docs/method.md §8. See local_planner.h for the problem and the answer rule.
//
// Exact planner: depth-first branch and bound over sequences.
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
// float addition is monotone) and have more motions.
//
// The maths above is in real numbers; the planner's values are floats. To stay exact for the
// float objective, d_need and a_need are reduced by a slack far above the rounding of <= 8
// compositions, the energy bound is shrunk by a relative 1e-4, and ties in the bound are not
// pruned unless the tie rule already decides them.
//
// Phase 2 (only when nothing reaches) looks for the nearest end pose. For an extension of at most
// rem motions with (D, A) = (sum r_i, sum t_i): dist_end >= dist(P, goal) - D and angle_end >=
// angle(P, goal) - A (same triangle inequalities), so miss_end >= max(0, dist - D) +
// w max(0, angle - A) >= the minimum of that over (D, A) in the polygon of (d): an admissible
// bound on the miss. Nodes whose bound exceeds the incumbent's miss are pruned. The incumbent
// starts as a greedy walk and children are visited nearest first; every node is compared by the
// full rule, so neither changes the answer, only how soon the bound bites.
//
// Random planner: paper §3.3 steps 1-9, as documented at plan_random() in the header.
#include "stride/planner/local_planner.h"

#include <cmath>

#include "stride/planner/pcg32.h"

namespace stride::planner {
namespace {

using math::Pose2;

constexpr float kEnergyShrink = 1.0f - 1e-4f;  // relative slack on energy bounds
constexpr float kSlackRad = 1e-4f;             // absolute slack on angle bounds
constexpr std::size_t kMaxDualPoints = 2 + config::kMaxMotions * (config::kMaxMotions - 1) / 2;

Pose2 motion_pose(const BasicMotion& m) { return Pose2{m.dx_m, m.dy_m, m.dtheta_rad}; }

bool finite(float v) { return std::isfinite(v); }

// True when a is lexicographically before b (same length n).
bool lex_less(const std::uint8_t* a, const std::uint8_t* b, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    if (a[i] != b[i]) return a[i] < b[i];
  }
  return false;
}

// The answer rule among reaching sequences: energy, then count, then indices.
bool better_reaching(float energy, std::size_t count, const std::uint8_t* seq, const Plan& best) {
  if (energy != best.energy) return energy < best.energy;
  if (count != best.count) return count < best.count;
  return lex_less(seq, best.motion.data(), count);
}

// The fallback rule: miss, then energy, count, indices.
bool better_nearest(float miss, float energy, std::size_t count, const std::uint8_t* seq,
                    const Plan& best) {
  if (miss != best.miss) return miss < best.miss;
  return better_reaching(energy, count, seq, best);
}

void record(Plan& plan, const std::uint8_t* seq, std::size_t count, float energy, const Pose2& pose,
            const GoalError& error) {
  for (std::size_t i = 0; i < count; ++i) plan.motion[i] = seq[i];
  for (std::size_t i = count; i < plan.motion.size(); ++i) plan.motion[i] = 0;
  plan.count = count;
  plan.energy = energy;
  plan.end_pose = pose;
  plan.miss = error.miss;
  plan.reached = error.reached;
}

// Per-library constants of the bounds.
struct Bounds {
  std::array<float, config::kMaxMotions> r{};  // |(dx, dy)|
  std::array<float, config::kMaxMotions> t{};  // |dtheta|
  float r_max = 0.0f;
  float t_max = 0.0f;
  float e_min = 0.0f;
  std::array<float, kMaxDualPoints> u{};  // dual points (u, v) of the energy LP
  std::array<float, kMaxDualPoints> v{};
  std::size_t dual_points = 0;
  float slack_m = 0.0f;
  // The upper-right (Pareto) boundary of conv({(r_i, t_i)} and (0, 0)), x rising, y falling:
  // k motions (or fewer) reach at most k times this in (sum r, sum t).
  std::array<float, config::kMaxMotions + 1> fx{};
  std::array<float, config::kMaxMotions + 1> fy{};
  std::size_t frontier = 0;
};

// min over (D, A) in k conv(frontier) of max(0, d - D) + weight max(0, a - A): how short of
// (d, a) in (translation, turn) the best k motions fall, with the two shortfalls weighted. The
// function is convex and piecewise linear on each edge, so the minimum lies at a vertex or where
// D = d or A = a on an edge.
float shortfall(const Bounds& b, float d, float a, float k, float weight) {
  auto f = [&](float x, float y) {
    return std::fmax(0.0f, d - x) + weight * std::fmax(0.0f, a - y);
  };
  float best = f(0.0f, 0.0f);
  for (std::size_t j = 0; j < b.frontier; ++j) {
    const float x = k * b.fx[j];
    const float y = k * b.fy[j];
    best = std::fmin(best, f(x, y));
    if (j + 1 == b.frontier) break;
    const float x2 = k * b.fx[j + 1];
    const float y2 = k * b.fy[j + 1];
    if (x < d && d < x2) {  // where the edge crosses D = d
      best = std::fmin(best, f(d, y + (d - x) / (x2 - x) * (y2 - y)));
    }
    if (y2 < a && a < y) {  // where the edge crosses A = a
      best = std::fmin(best, f(x + (y - a) / (y - y2) * (x2 - x), a));
    }
  }
  return best;
}

void make_frontier(Bounds& b, std::size_t n) {
  // Points sorted by (x, y), then Andrew's monotone chain for the upper hull.
  std::array<float, config::kMaxMotions + 1> px{};
  std::array<float, config::kMaxMotions + 1> py{};
  std::size_t count = 0;
  auto insert = [&](float x, float y) {
    std::size_t k = count++;
    while (k > 0 && (px[k - 1] > x || (px[k - 1] == x && py[k - 1] > y))) {
      px[k] = px[k - 1];
      py[k] = py[k - 1];
      --k;
    }
    px[k] = x;
    py[k] = y;
  };
  insert(0.0f, 0.0f);
  for (std::size_t i = 0; i < n; ++i) insert(b.r[i], b.t[i]);
  std::size_t h = 0;
  for (std::size_t i = 0; i < count; ++i) {
    while (h >= 2 && (b.fx[h - 1] - b.fx[h - 2]) * (py[i] - b.fy[h - 2]) -
                             (b.fy[h - 1] - b.fy[h - 2]) * (px[i] - b.fx[h - 2]) >=
                         0.0f) {
      --h;
    }
    b.fx[h] = px[i];
    b.fy[h] = py[i];
    ++h;
  }
  // Keep the part from the (last) highest vertex on: the Pareto boundary.
  std::size_t top = 0;
  for (std::size_t j = 0; j < h; ++j) {
    if (b.fy[j] >= b.fy[top]) top = j;
  }
  b.frontier = 0;
  for (std::size_t j = top; j < h; ++j) {
    b.fx[b.frontier] = b.fx[j];
    b.fy[b.frontier] = b.fy[j];
    ++b.frontier;
  }
}

// Scales (u, v) >= 0 down until u r_j + v t_j <= e_j for every motion, and keeps it unless a
// kept point dominates it.
void add_dual_point(Bounds& b, const BasicMotion* motions, std::size_t n, float u, float v) {
  if (!(u >= 0.0f) || !(v >= 0.0f) || !finite(u) || !finite(v)) return;
  float scale = 1.0f;
  for (std::size_t j = 0; j < n; ++j) {
    const float need = u * b.r[j] + v * b.t[j];
    if (need > motions[j].energy) {
      const float s = motions[j].energy / need;
      if (s < scale) scale = s;
    }
  }
  u *= scale;
  v *= scale;
  if (u == 0.0f && v == 0.0f) return;
  for (std::size_t k = 0; k < b.dual_points; ++k) {
    if (b.u[k] >= u && b.v[k] >= v) return;  // dominated
  }
  std::size_t kept = 0;  // drop the points the new one dominates
  for (std::size_t k = 0; k < b.dual_points; ++k) {
    if (!(u >= b.u[k] && v >= b.v[k])) {
      b.u[kept] = b.u[k];
      b.v[kept] = b.v[k];
      ++kept;
    }
  }
  if (kept < b.u.size()) {
    b.u[kept] = u;
    b.v[kept] = v;
    ++kept;
  }
  b.dual_points = kept;
}

void make_bounds(const MotionTable& table, const PlanRequest& request, Bounds& b) {
  const std::size_t n = table.count;
  const BasicMotion* m = table.motions;
  b.e_min = m[0].energy;
  for (std::size_t i = 0; i < n; ++i) {
    b.r[i] = std::sqrt(m[i].dx_m * m[i].dx_m + m[i].dy_m * m[i].dy_m);
    b.t[i] = std::fabs(m[i].dtheta_rad);
    if (b.r[i] > b.r_max) b.r_max = b.r[i];
    if (b.t[i] > b.t_max) b.t_max = b.t[i];
    if (m[i].energy < b.e_min) b.e_min = m[i].energy;
  }
  // Rounding of positions grows with their size: 1e-4 of the largest reachable extent.
  const float extent = std::fabs(request.goal.x_m) + std::fabs(request.goal.y_m) +
                       static_cast<float>(request.horizon) * b.r_max;
  b.slack_m = 1e-4f * (1.0f + extent);
  make_frontier(b, n);
  // Candidate dual points: one per constraint alone, one per pair of constraints made tight.
  for (std::size_t i = 0; i < n; ++i) {
    if (b.r[i] > 0.0f) add_dual_point(b, m, n, m[i].energy / b.r[i], 0.0f);
    if (b.t[i] > 0.0f) add_dual_point(b, m, n, 0.0f, m[i].energy / b.t[i]);
    for (std::size_t j = i + 1; j < n; ++j) {
      const float det = b.r[i] * b.t[j] - b.r[j] * b.t[i];
      if (std::fabs(det) <= 1e-12f) continue;
      const float u = (m[i].energy * b.t[j] - m[j].energy * b.t[i]) / det;
      const float v = (b.r[i] * m[j].energy - b.r[j] * m[i].energy) / det;
      add_dual_point(b, m, n, u, v);
    }
  }
}

class ExactSearch {
 public:
  ExactSearch(const MotionTable& table, const PlanRequest& request)
      : motions_(table.motions), n_(table.count), request_(request) {
    make_bounds(table, request, bounds_);
  }

  void run(Plan& out) {
    const Pose2 origin{};
    const GoalError root = goal_error(origin, request_);
    evaluated_ = 1;
    record(best_, seq_.data(), 0, 0.0f, origin, root);
    if (!root.reached) {
      have_best_ = false;
      reach(0, origin, 0.0f, root);
      if (!have_best_) {
        record(best_, seq_.data(), 0, 0.0f, origin, root);  // the empty sequence is a candidate
        greedy_incumbent(origin, root);
        nearest(0, origin, 0.0f, root);
      }
    }
    out = best_;
    out.evaluated = evaluated_;
  }

 private:
  // Phase 1 below a non-reaching node at `depth` with end pose `pose` and energy `energy`.
  // Phase 1 below a non-reaching node at `depth` with end pose `pose` and energy `energy`.
  void reach(std::size_t depth, const Pose2& pose, float energy, const GoalError& error) {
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
      const float child_energy = energy + motions_[i].energy;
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
      std::size_t k = open++;  // insertion sort by bound: the most promising first
      while (k > 0 && child_bound[order[k - 1]] > child_bound[i]) {
        order[k] = order[k - 1];
        --k;
      }
      order[k] = static_cast<std::uint8_t>(i);
    }
    for (std::size_t k = 0; k < open; ++k) {
      const std::size_t i = order[k];
      seq_[depth] = static_cast<std::uint8_t>(i);
      if (pruned(depth + 1, child_bound[i])) continue;
      reach(depth + 1, child[i], energy + motions_[i].energy, child_error[i]);
    }
  }

  // False when no extension of the node can reach (a)-(d); else `at_least` = a lower bound on
  // the energy of any reaching extension, shrunk for rounding.
  bool reach_bound(std::size_t depth, float energy, const GoalError& error, float& at_least) {
    const std::size_t rem = request_.horizon - depth;
    if (rem == 0) return false;
    const float d_need = error.distance_m - request_.pos_tol_m - bounds_.slack_m;
    const float a_need = error.angle_rad - request_.angle_tol_rad - kSlackRad;
    const float frem = static_cast<float>(rem);
    float k_min = 1.0f;
    if (d_need > 0.0f) {
      if (d_need > frem * bounds_.r_max) return false;  // (a), (c): too far for rem motions
      k_min = std::fmax(k_min, std::ceil(d_need / bounds_.r_max - 1e-3f));
    }
    if (a_need > 0.0f) {
      if (a_need > frem * bounds_.t_max) return false;  // (b), (c): too much turn
      k_min = std::fmax(k_min, std::ceil(a_need / bounds_.t_max - 1e-3f));
    }
    const float dn = std::fmax(d_need, 0.0f);
    const float an = std::fmax(a_need, 0.0f);
    // (d): (d_need, a_need) must lie under rem times the frontier. The threshold only absorbs
    // the rounding of shortfall() itself.
    if ((dn > 0.0f || an > 0.0f) &&
        shortfall(bounds_, dn, an, frem, 1.0f) > 1e-5f * (1.0f + dn + an)) {
      return false;
    }
    float lb = k_min * bounds_.e_min;
    for (std::size_t k = 0; k < bounds_.dual_points; ++k) {
      lb = std::fmax(lb, bounds_.u[k] * dn + bounds_.v[k] * an);
    }
    at_least = (energy + lb) * kEnergyShrink;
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
    float energy = 0.0f;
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
      energy += motions_[pick].energy;
      pose = pick_pose;
      error = pick_error;
      if (better_nearest(error.miss, energy, depth + 1, seq_.data(), best_)) {
        record(best_, seq_.data(), depth + 1, energy, pose, error);
      }
    }
  }

  // Phase 2: the node at `depth` is a candidate; then its extensions, unless none can be nearer.
  // Children are visited nearest first, so good incumbents come early.
  void nearest(std::size_t depth, const Pose2& pose, float energy, const GoalError& error) {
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
      std::size_t k = i;  // insertion sort by miss
      while (k > 0 && child_error[order[k - 1]].miss > child_error[i].miss) {
        order[k] = order[k - 1];
        --k;
      }
      order[k] = static_cast<std::uint8_t>(i);
    }
    for (std::size_t k = 0; k < n_; ++k) {
      const std::size_t i = order[k];
      seq_[depth] = static_cast<std::uint8_t>(i);
      nearest(depth + 1, child[i], energy + motions_[i].energy, child_error[i]);
    }
  }

  // Lower bound on the miss of any sequence of at most `rem` more motions.
  float nearest_bound(const GoalError& error, std::size_t rem) const {
    return shortfall(bounds_, error.distance_m - bounds_.slack_m, error.angle_rad - kSlackRad,
                     static_cast<float>(rem), request_.angle_weight_m_per_rad);
  }

  const BasicMotion* motions_;
  std::size_t n_;
  const PlanRequest& request_;
  Bounds bounds_;
  std::array<std::uint8_t, config::kMaxHorizon> seq_{};
  Plan best_;
  bool have_best_ = false;
  std::uint32_t evaluated_ = 0;
};

}  // namespace

Status validate(const MotionTable& table, const PlanRequest& request) {
  if (table.motions == nullptr || table.count == 0) {
    return report_error(Status::kInvalidArgument, "planner: empty motion table");
  }
  if (table.count > config::kMaxMotions) {
    return report_error(Status::kCapacityExceeded, "planner: more than kMaxMotions motions");
  }
  for (std::size_t i = 0; i < table.count; ++i) {
    const BasicMotion& m = table.motions[i];
    if (!finite(m.dx_m) || !finite(m.dy_m) || !finite(m.dtheta_rad) || !finite(m.duration_s) ||
        !finite(m.energy) || std::fabs(m.dtheta_rad) > math::kPi || m.energy < 0.0f ||
        m.duration_s < 0.0f) {
      return report_error(Status::kInvalidArgument, "planner: malformed motion");
    }
  }
  if (request.horizon == 0 || request.horizon > config::kMaxHorizon) {
    return report_error(Status::kOutOfRange, "planner: horizon outside 1..kMaxHorizon");
  }
  const bool request_ok = finite(request.goal.x_m) && finite(request.goal.y_m) &&
                          finite(request.goal.theta_rad) && finite(request.pos_tol_m) &&
                          finite(request.angle_tol_rad) && finite(request.angle_weight_m_per_rad) &&
                          request.pos_tol_m >= 0.0f && request.angle_tol_rad >= 0.0f &&
                          request.angle_weight_m_per_rad >= 0.0f;
  if (!request_ok) return report_error(Status::kInvalidArgument, "planner: malformed request");
  return Status::kOk;
}

Status plan_exact(const MotionTable& table, const PlanRequest& request, Plan& out) {
  const Status status = validate(table, request);
  if (!ok(status)) return status;
  ExactSearch search(table, request);
  search.run(out);
  return Status::kOk;
}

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
  const Pose2 origin{};
  const GoalError root = goal_error(origin, request);
  std::array<std::uint8_t, config::kMaxHorizon> seq{};
  Plan reaching;  // cheapest feasible sequence so far
  bool have_reaching = root.reached;
  Plan nearest;  // nearest sequence so far (used when none is feasible)
  record(nearest, seq.data(), 0, 0.0f, origin, root);
  if (root.reached) reaching = nearest;

  std::uint32_t draws = 0;
  while (!root.reached && draws < params.samples) {
    // One trial: a sequence grown from the start pose.
    Pose2 pose = origin;
    float energy = 0.0f;
    float miss = root.miss;
    std::size_t count = 0;
    std::uint32_t rejections = 0;
    float c = 1.0f;
    float s = 0.0f;
    while (count < request.horizon && draws < params.samples) {
      // Step 2: draw a motion at random and execute it (on the model).
      const std::uint32_t k = rng.below(static_cast<std::uint32_t>(n));
      ++draws;
      const Pose2 next = math::compose(pose, c, s, motion_pose(table.motions[k]));
      // Step 3: its distance to the goal.
      const GoalError e = goal_error(next, request);
      if (!(e.miss < miss)) {  // Step 6: not closer, draw again
        if (++rejections >= max_rejections) break;
        continue;
      }
      // Step 5: keep it, accumulate its energy.
      seq[count++] = static_cast<std::uint8_t>(k);
      pose = next;
      c = std::cos(pose.theta_rad);
      s = std::sin(pose.theta_rad);
      energy += table.motions[k].energy;
      miss = e.miss;
      rejections = 0;
      if (better_nearest(e.miss, energy, count, seq.data(), nearest)) {
        record(nearest, seq.data(), count, energy, pose, e);
      }
      // Steps 7-8: a feasible sequence; the cheapest of them is the answer.
      if (e.reached) {
        if (!have_reaching || better_reaching(energy, count, seq.data(), reaching)) {
          record(reaching, seq.data(), count, energy, pose, e);
          have_reaching = true;
        }
        break;
      }
    }
  }
  out = have_reaching ? reaching : nearest;
  out.evaluated = draws;
  return Status::kOk;
}

}  // namespace stride::planner
