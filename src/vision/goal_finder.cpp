#include "stride/vision/goal_finder.h"

#include <cmath>
#include <cstddef>

namespace stride::vision {
namespace {

constexpr std::size_t kMax = config::kMaxGoalRays;

// Walks from (x, y) by (dx, dy) while an inside pixel lies within gap + 1 steps; returns the
// last inside pixel's coordinate along the walk.
int walk(const MaskView& m, int x, int y, int dx, int dy, int gap) {
  for (;;) {
    int step = 1;
    // Across a hole, land only where two inside pixels follow: a stray pixel outside the blob
    // does not extend it.
    while (step <= gap + 1 && !(m.at(x + step * dx, y + step * dy) &&
                                (step == 1 || m.at(x + (step + 1) * dx, y + (step + 1) * dy)))) {
      ++step;
    }
    if (step > gap + 1) break;
    x += step * dx;
    y += step * dy;
  }
  return dx != 0 ? x : y;
}

float median(float* v, std::size_t n) {
  for (std::size_t i = 1; i < n; ++i) {  // insertion sort: n is small
    const float key = v[i];
    std::size_t j = i;
    while (j > 0 && v[j - 1] > key) {
      v[j] = v[j - 1];
      --j;
    }
    v[j] = key;
  }
  return n % 2 == 1 ? v[n / 2] : 0.5f * (v[n / 2 - 1] + v[n / 2]);
}

// A side as value = a + b * t (t along the side, value across it).
struct SideFit {
  float a = 0.0f, b = 0.0f, mean = 0.0f;
  std::size_t inliers = 0;
};

bool fit_side(const float* t, const float* v, std::size_t n, float outlier_px, SideFit& fit) {
  if (n < 2) return false;
  float scratch[kMax * (kMax - 1) / 2];
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (t[j] != t[i]) scratch[k++] = (v[j] - v[i]) / (t[j] - t[i]);
    }
  }
  if (k == 0) return false;
  const float slope = median(scratch, k);
  for (std::size_t i = 0; i < n; ++i) scratch[i] = v[i] - slope * t[i];
  const float offset = median(scratch, n);
  // Least squares over the points near the median line.
  float st = 0, sv = 0, stt = 0, stv = 0, count = 0, sum_v = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::fabs(v[i] - (offset + slope * t[i])) > outlier_px) continue;
    st += t[i], sv += v[i], stt += t[i] * t[i], stv += t[i] * v[i], count += 1.0f;
    sum_v += v[i];
  }
  if (count < 2.0f) return false;
  const float den = count * stt - st * st;
  if (std::fabs(den) < 1e-6f) {
    fit.b = 0.0f;
    fit.a = sv / count;
  } else {
    fit.b = (count * stv - st * sv) / den;
    fit.a = (sv - fit.b * st) / count;
  }
  fit.mean = sum_v / count;
  fit.inliers = static_cast<std::size_t>(count);
  return true;
}

// Intersection of x = l.a + l.b * y (vertical side) and y = h.a + h.b * x (horizontal side).
PointPx corner(const SideFit& vert, const SideFit& horiz) {
  const float den = 1.0f - vert.b * horiz.b;
  const float x = (vert.a + vert.b * horiz.a) / den;
  return {x, horiz.a + horiz.b * x};
}

}  // namespace

Status find_goal(const MaskView& mask, int seed_x, int seed_y, const GoalParams& params,
                 GoalResult& out) {
  if (mask.data == nullptr || params.rays_per_side < 1 ||
      static_cast<std::size_t>(params.rays_per_side) > kMax || !(params.span >= 0.0f) ||
      params.span > 1.0f || !(params.outlier_px > 0.0f) || params.max_gap_px < 0 ||
      params.max_gap_px > 16) {
    return report_error(Status::kInvalidArgument, "vision::find_goal params");
  }
  if (!mask.at(seed_x, seed_y)) return report_error(Status::kInvalidArgument, "vision::find_goal");
  const int gap = params.max_gap_px;
  // Rough extent from the single rays through the seed.
  const int ax = walk(mask, seed_x, seed_y, -1, 0, gap), bx = walk(mask, seed_x, seed_y, 1, 0, gap);
  const int cy = walk(mask, seed_x, seed_y, 0, -1, gap), dy = walk(mask, seed_x, seed_y, 0, 1, gap);
  const int n = params.rays_per_side;
  float tl[kMax], vl[kMax], tr[kMax], vr[kMax], tu[kMax], vu[kMax], td[kMax], vd[kMax];
  std::size_t nl = 0, nr = 0, nu = 0, nd = 0;
  for (int k = 0; k < n; ++k) {
    const float f = n == 1 ? 0.5f : static_cast<float>(k) / static_cast<float>(n - 1);
    const float frac = 0.5f - 0.5f * params.span + params.span * f;
    // Horizontal rays (left and right sides) on rows across [cy, dy], from the seed's column.
    const int y =
        static_cast<int>(std::lround(static_cast<float>(cy) + frac * static_cast<float>(dy - cy)));
    {
      tl[nl] = static_cast<float>(y),
      vl[nl++] = static_cast<float>(walk(mask, seed_x, y, -1, 0, gap));
      tr[nr] = static_cast<float>(y),
      vr[nr++] = static_cast<float>(walk(mask, seed_x, y, 1, 0, gap));
    }
    const int x =
        static_cast<int>(std::lround(static_cast<float>(ax) + frac * static_cast<float>(bx - ax)));
    {
      tu[nu] = static_cast<float>(x),
      vu[nu++] = static_cast<float>(walk(mask, x, seed_y, 0, -1, gap));
      td[nd] = static_cast<float>(x),
      vd[nd++] = static_cast<float>(walk(mask, x, seed_y, 0, 1, gap));
    }
  }
  GoalResult r;
  r.seed = {static_cast<float>(seed_x), static_cast<float>(seed_y)};
  SideFit left, right, up, down;
  if (!fit_side(tl, vl, nl, params.outlier_px, left) ||
      !fit_side(tr, vr, nr, params.outlier_px, right) ||
      !fit_side(tu, vu, nu, params.outlier_px, up) ||
      !fit_side(td, vd, nd, params.outlier_px, down)) {
    out = r;
    return Status::kOk;
  }
  r.found = true;
  r.ul = corner(left, up);
  r.ur = corner(right, up);
  r.ll = corner(left, down);
  r.lr = corner(right, down);
  r.a = {left.mean, static_cast<float>(seed_y)};
  r.b = {right.mean, static_cast<float>(seed_y)};
  r.c = {static_cast<float>(seed_x), up.mean};
  r.d = {static_cast<float>(seed_x), down.mean};
  r.inliers[0] = static_cast<std::uint8_t>(left.inliers);
  r.inliers[1] = static_cast<std::uint8_t>(right.inliers);
  r.inliers[2] = static_cast<std::uint8_t>(up.inliers);
  r.inliers[3] = static_cast<std::uint8_t>(down.inliers);
  out = r;
  return Status::kOk;
}

}  // namespace stride::vision
