// The per-library constants of the exact planner's bounds (exact_planner.cpp): motion extents,
// the dual points of the energy LP and the frontier of what k motions can reach. Internal to
// src/planner.
#pragma once

#include <array>
#include <cstddef>

#include "stride/config.h"
#include "stride/planner/local_planner.h"

namespace stride::planner::detail {

inline constexpr std::size_t kMaxDualPoints =
    2 + config::kMaxMotions * (config::kMaxMotions - 1) / 2;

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
float shortfall(const Bounds& b, float d, float a, float k, float weight);

/// The bounds of `table` for `request` (validated).
void make_bounds(const MotionTable& table, const PlanRequest& request, Bounds& b);

}  // namespace stride::planner::detail
