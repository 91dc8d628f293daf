#include "exact_bounds.h"

#include <cmath>

#include "plan_rule.h"

namespace stride::planner::detail {
namespace {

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

}  // namespace

float shortfall(const Bounds& b, float d, float a, float k, float weight) {
  auto f = [&](float x, float y) { return larger(0.0f, d - x) + weight * larger(0.0f, a - y); };
  float best = f(0.0f, 0.0f);
  for (std::size_t j = 0; j < b.frontier; ++j) {
    const float x = k * b.fx[j];
    const float y = k * b.fy[j];
    best = smaller(best, f(x, y));
    if (j + 1 == b.frontier) break;
    const float x2 = k * b.fx[j + 1];
    const float y2 = k * b.fy[j + 1];
    if (x < d && d < x2) {  // where the edge crosses D = d
      best = smaller(best, f(d, y + (d - x) / (x2 - x) * (y2 - y)));
    }
    if (y2 < a && a < y) {  // where the edge crosses A = a
      best = smaller(best, f(x + (y - a) / (y - y2) * (x2 - x), a));
    }
  }
  return best;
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

}  // namespace stride::planner::detail
