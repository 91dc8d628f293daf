// Goal (rectangle) finder (paper §2.4, docs/method.md §4): rays from a seed point in a blob to the
// blob's boundary, several parallel rays per side, median-based outlier rejection, and the
// corners from the four sides. Each side is fitted as a line (a robust median slope and
// intercept, then least squares over the inliers), so a slightly tilted goal still gets its true
// corners; an axis-aligned one gives the paper's (Ax, Cy), (Bx, Cy), (Ax, Dy), (Bx, Dy).
#pragma once

#include <cstdint>

#include "stride/config.h"
#include "stride/status.h"
#include "stride/vision/image.h"

namespace stride::vision {

/// A point in image coordinates, px ((0, 0) = centre of the top-left pixel).
struct PointPx {
  float x = 0.0f;
  float y = 0.0f;
};

/// Goal-finder tuning.
struct GoalParams {
  int rays_per_side = 15;   ///< parallel rays per side, 1..kMaxGoalRays
  float span = 0.6f;        ///< fraction of the side the rays cover, centred, 0..1
  int max_gap_px = 2;       ///< a ray steps over holes of up to this many pixels (noise)
  float outlier_px = 1.5f;  ///< a boundary point further than this from the side's median line
                            ///< is dropped
};

/// The four corners (pixel centres of the boundary), and the paper's A, B, C, D.
struct GoalResult {
  bool found = false;
  PointPx seed;
  PointPx ul, ur, ll, lr;
  PointPx a, b, c, d;                      ///< mean boundary points: left, right, up, down
  std::uint8_t inliers[4] = {0, 0, 0, 0};  ///< rays kept per side: left, right, up, down
};

/// Finds the rectangle around (seed_x, seed_y) in `mask`. kInvalidArgument for bad params or a
/// seed outside the mask; `found` is false (status kOk) when a side has too few rays left.
Status find_goal(const MaskView& mask, int seed_x, int seed_y, const GoalParams& params,
                 GoalResult& out);

}  // namespace stride::vision
