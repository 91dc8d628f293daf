// Goal finder on synthetic rectangles with salt-and-pepper noise and a small tilt: corners within
// 1.5 px of the truth.
#include "stride/vision/goal_finder.h"
#include "stride/math/se2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "core_errors.h"

namespace stride::vision {
namespace {

struct Rect {
  float cx, cy, half_w, half_h, tilt_rad;
  // Corner in pixel-centre convention (the boundary pixels' centres): ul, ur, ll, lr.
  PointPx corner(int sx, int sy) const {
    const float c = std::cos(tilt_rad), s = std::sin(tilt_rad);
    const float x = static_cast<float>(sx) * half_w, y = static_cast<float>(sy) * half_h;
    return {cx + c * x - s * y, cy + s * x + c * y};
  }
};

// Pixels whose centre lies within the rectangle grown by half a pixel, then noise flipped.
std::vector<std::uint8_t> render(const Rect& r, int w, int h, float noise, std::uint32_t seed) {
  std::vector<std::uint8_t> m(static_cast<std::size_t>(w * h), 0);
  const float c = std::cos(r.tilt_rad), s = std::sin(r.tilt_rad);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float dx = static_cast<float>(x) - r.cx, dy = static_cast<float>(y) - r.cy;
      const float u = c * dx + s * dy, v = -s * dx + c * dy;
      const bool in = std::fabs(u) <= r.half_w + 0.5f && std::fabs(v) <= r.half_h + 0.5f;
      seed = seed * 1664525u + 1013904223u;
      const bool flip = static_cast<float>(seed >> 8) / 16777216.0f < noise;
      m[static_cast<std::size_t>(y * w + x)] = (in != flip) ? 1 : 0;
    }
  }
  return m;
}

class GoalFinderTest : public test::CoreTest {};

TEST_F(GoalFinderTest, CornersOfNoisyTiltedRectangles) {
  constexpr int kW = 160, kH = 120;
  const float tilts_deg[] = {0.0f, 1.5f, -2.5f, 3.0f};
  std::uint32_t seed = 5;
  for (float tilt : tilts_deg) {
    for (float noise : {0.0f, 0.01f, 0.02f, 0.02f, 0.03f}) {
      const Rect r{80.3f, 58.7f, 45.0f + noise * 100.0f, 30.0f, tilt * math::kPi / 180.0f};
      const auto mask = render(r, kW, kH, noise, seed++);
      const MaskView view{mask.data(), kW, kH, kW};
      int sx = 80, sy = 59;
      // The seed must be inside: step to an inside pixel if noise punched a hole there.
      while (!view.at(sx, sy)) ++sx;
      GoalResult g;
      ASSERT_EQ(find_goal(view, sx, sy, GoalParams{}, g), Status::kOk);
      ASSERT_TRUE(g.found) << tilt << " " << noise;
      const PointPx want[4] = {r.corner(-1, -1), r.corner(1, -1), r.corner(-1, 1), r.corner(1, 1)};
      const PointPx got[4] = {g.ul, g.ur, g.ll, g.lr};
      for (int k = 0; k < 4; ++k) {
        EXPECT_LT(std::hypot(got[k].x - want[k].x, got[k].y - want[k].y), 1.5f)
            << "corner " << k << " tilt " << tilt << " noise " << noise << ": got " << got[k].x
            << "," << got[k].y << " want " << want[k].x << "," << want[k].y;
      }
    }
  }
}

TEST_F(GoalFinderTest, AxisAlignedGivesThePapersCorners) {
  constexpr int kW = 50, kH = 40;
  std::vector<std::uint8_t> m(kW * kH, 0);
  for (int y = 8; y <= 30; ++y) {
    for (int x = 5; x <= 40; ++x) m[static_cast<std::size_t>(y * kW + x)] = 1;
  }
  GoalResult g;
  ASSERT_EQ(find_goal({m.data(), kW, kH, kW}, 20, 20, GoalParams{}, g), Status::kOk);
  ASSERT_TRUE(g.found);
  EXPECT_NEAR(g.ul.x, 5.0f, 1e-3f);
  EXPECT_NEAR(g.ul.y, 8.0f, 1e-3f);
  EXPECT_NEAR(g.lr.x, 40.0f, 1e-3f);
  EXPECT_NEAR(g.lr.y, 30.0f, 1e-3f);
  EXPECT_NEAR(g.a.x, 5.0f, 1e-3f);
  EXPECT_NEAR(g.d.y, 30.0f, 1e-3f);
}

TEST_F(GoalFinderTest, SeedOutsideTheBlobIsAnError) {
  std::vector<std::uint8_t> m(100, 0);
  GoalResult g;
  g.found = true;
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(find_goal({m.data(), 10, 10, 10}, 3, 3, GoalParams{}, g), Status::kInvalidArgument);
  EXPECT_TRUE(g.found);  // untouched
  GoalParams bad;
  bad.rays_per_side = 0;
  m[33] = 1;
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(find_goal({m.data(), 10, 10, 10}, 3, 3, bad, g), Status::kInvalidArgument);
}

}  // namespace
}  // namespace stride::vision
