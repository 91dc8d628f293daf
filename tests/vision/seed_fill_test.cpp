// The seed fill (docs/method.md §3) against an independent breadth-first fill on random masks,
// in both connectivities; Table 1; explicit overflow of runs and blobs.
#include "stride/vision/seed_fill.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <tuple>
#include <vector>

#include "core_errors.h"

namespace stride::vision {
namespace {

struct RefBlob {
  int color;
  std::uint32_t n_high, n_low;
  int x0, y0, x1, y1;
  std::uint64_t sx, sy, sxx, syy, sxy;
  bool operator<(const RefBlob& o) const {
    return std::tie(color, y0, x0, n_high) < std::tie(o.color, o.y0, o.x0, o.n_high);
  }
};

// Plain BFS over each colour's grow mask; keeps components holding a seed pixel.
std::vector<RefBlob> reference_blobs(const std::vector<std::uint32_t>& m, int w, int h, int colors,
                                     bool eight, std::uint32_t min_blob) {
  std::vector<RefBlob> out;
  std::vector<int> queue;
  for (int c = 0; c < colors; ++c) {
    std::vector<char> seen(m.size(), 0);
    for (int start = 0; start < w * h; ++start) {
      if (seen[static_cast<std::size_t>(start)] ||
          !(m[static_cast<std::size_t>(start)] & grow_bit(static_cast<std::size_t>(c))))
        continue;
      RefBlob b{c, 0, 0, w, h, -1, -1, 0, 0, 0, 0, 0};
      queue.assign(1, start);
      seen[static_cast<std::size_t>(start)] = 1;
      for (std::size_t q = 0; q < queue.size(); ++q) {
        const int p = queue[q], x = p % w, y = p / w;
        const auto ux = static_cast<std::uint64_t>(x), uy = static_cast<std::uint64_t>(y);
        ++b.n_high;
        if (m[static_cast<std::size_t>(p)] & seed_bit(static_cast<std::size_t>(c))) ++b.n_low;
        b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x);
        b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y);
        b.sx += ux, b.sy += uy, b.sxx += ux * ux, b.syy += uy * uy, b.sxy += ux * uy;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            if ((dx == 0 && dy == 0) || (!eight && dx != 0 && dy != 0)) continue;
            const int nx = x + dx, ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
            const int np = ny * w + nx;
            if (seen[static_cast<std::size_t>(np)] ||
                !(m[static_cast<std::size_t>(np)] & grow_bit(static_cast<std::size_t>(c))))
              continue;
            seen[static_cast<std::size_t>(np)] = 1;
            queue.push_back(np);
          }
        }
      }
      if (b.n_low > 0 && b.n_high >= min_blob) out.push_back(b);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<RefBlob> as_ref(const BlobList& list) {
  std::vector<RefBlob> out;
  for (std::size_t k = 0; k < list.count; ++k) {
    const Blob& b = list.blobs[k];
    out.push_back({b.color, b.n_high, b.n_low, b.x0, b.y0, b.x1, b.y1, b.sum_x, b.sum_y, b.sum_xx,
                   b.sum_yy, b.sum_xy});
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Random blobby masks for `colors` overlapping colours: smoothed noise, seeds inside grow.
std::vector<std::uint32_t> random_masks(int w, int h, int colors, std::uint32_t seed) {
  std::vector<std::uint32_t> m(static_cast<std::size_t>(w * h), 0);
  const auto next = [&] { return (seed = seed * 1664525u + 1013904223u) >> 8; };
  for (int c = 0; c < colors; ++c) {
    std::vector<int> field(static_cast<std::size_t>(w * h));
    for (auto& v : field) v = static_cast<int>(next() % 100);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        int sum = 0;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = std::clamp(x + dx, 0, w - 1), ny = std::clamp(y + dy, 0, h - 1);
            sum += field[static_cast<std::size_t>(ny * w + nx)];
          }
        }
        auto& px = m[static_cast<std::size_t>(y * w + x)];
        if (sum > 450) px |= grow_bit(static_cast<std::size_t>(c));
        if (sum > 560) px |= seed_bit(static_cast<std::size_t>(c));
      }
    }
  }
  return m;
}

ColorConfig config(Connectivity conn, std::uint32_t min_blob) {
  ColorConfig cfg;
  set_paper_lambda_table(cfg);
  cfg.connectivity = conn;
  cfg.min_blob = min_blob;
  cfg.color_count = 3;
  return cfg;
}

class SeedFillTest : public test::CoreTest {
 protected:
  std::unique_ptr<SeedFillWork> work = std::make_unique<SeedFillWork>();
  std::unique_ptr<BlobList> blobs = std::make_unique<BlobList>();
};

TEST_F(SeedFillTest, BlobsAreTheSeededComponentsOfTheGrowMask) {
  constexpr int kW = 61, kH = 47;  // odd sizes: runs touching both borders
  for (Connectivity conn : {Connectivity::kEight, Connectivity::kFour}) {
    for (std::uint32_t trial = 0; trial < 6; ++trial) {
      const auto masks = random_masks(kW, kH, 3, 99u + trial);
      const ColorConfig cfg = config(conn, trial % 2 == 0 ? 1u : 20u);
      ASSERT_EQ(seed_fill_masks(cfg, masks.data(), kW, kH, kW, *work, *blobs), Status::kOk);
      const auto want =
          reference_blobs(masks, kW, kH, 3, conn == Connectivity::kEight, cfg.min_blob);
      const auto got = as_ref(*blobs);
      ASSERT_EQ(got.size(), want.size());
      ASSERT_GT(want.size(), 3u);
      for (std::size_t k = 0; k < want.size(); ++k) {
        EXPECT_EQ(got[k].color, want[k].color);
        EXPECT_EQ(got[k].n_high, want[k].n_high);
        EXPECT_EQ(got[k].n_low, want[k].n_low);
        EXPECT_EQ(std::tie(got[k].x0, got[k].y0, got[k].x1, got[k].y1),
                  std::tie(want[k].x0, want[k].y0, want[k].x1, want[k].y1));
        EXPECT_EQ(std::tie(got[k].sx, got[k].sy, got[k].sxx, got[k].syy, got[k].sxy),
                  std::tie(want[k].sx, want[k].sy, want[k].sxx, want[k].syy, want[k].sxy));
      }
    }
  }
}

TEST_F(SeedFillTest, PaintedMasksAreTheGrowMasksInTheirBox) {
  constexpr int kW = 61, kH = 47;
  const auto masks = random_masks(kW, kH, 3, 5u);
  const ColorConfig cfg = config(Connectivity::kEight, 1);
  ASSERT_EQ(seed_fill_masks(cfg, masks.data(), kW, kH, kW, *work, *blobs), Status::kOk);
  for (const auto& [x0, y0, x1, y1] :
       {std::tuple{0, 0, kW - 1, kH - 1}, {10, 5, 30, 40}, {60, 46, 60, 46}, {0, 20, 0, 20}}) {
    for (std::uint8_t c = 0; c < 3; ++c) {
      std::vector<std::uint8_t> painted(static_cast<std::size_t>(kW * kH), 7);
      paint_color_mask(*work, *blobs, c, x0, y0, x1, y1, painted.data(), kW);
      for (int y = 0; y < kH; ++y) {
        for (int x = 0; x < kW; ++x) {
          const auto at = static_cast<std::size_t>(y * kW + x);
          const bool inside = x >= x0 && x <= x1 && y >= y0 && y <= y1;
          const int want = !inside ? 7 : ((masks[at] & grow_bit(c)) != 0 ? 1 : 0);
          ASSERT_EQ(painted[at], want) << int{c} << " at " << x << "," << y;
        }
      }
    }
  }
  // The runs lie in row order: the first of a row, and none past the last row.
  const std::uint32_t first = first_run_from_row(*work, *blobs, 20);
  ASSERT_LT(first, blobs->runs);
  EXPECT_EQ(work->runs[first].y, 20);
  EXPECT_TRUE(first == 0 || work->runs[first - 1].y < 20);
  EXPECT_EQ(first_run_from_row(*work, *blobs, kH), blobs->runs);
}

TEST_F(SeedFillTest, DiagonalTouchJoinsOnlyWithEightConnectivity) {
  // Two single-pixel-wide bars meeting at a corner; the seed only in the first.
  constexpr int kW = 8, kH = 8;
  std::vector<std::uint32_t> m(kW * kH, 0);
  for (int k = 0; k < 4; ++k) m[static_cast<std::size_t>(k)] = grow_bit(0);  // row 0, x 0..3
  m[0] |= seed_bit(0);
  for (int k = 1; k < 5; ++k) m[static_cast<std::size_t>(k * kW + 4)] = grow_bit(0);  // x 4, y 1..4
  ColorConfig cfg = config(Connectivity::kEight, 1);
  cfg.color_count = 1;
  ASSERT_EQ(seed_fill_masks(cfg, m.data(), kW, kH, kW, *work, *blobs), Status::kOk);
  ASSERT_EQ(blobs->count, 1u);
  EXPECT_EQ(blobs->blobs[0].n_high, 8u);
  cfg.connectivity = Connectivity::kFour;
  ASSERT_EQ(seed_fill_masks(cfg, m.data(), kW, kH, kW, *work, *blobs), Status::kOk);
  ASSERT_EQ(blobs->count, 1u);
  EXPECT_EQ(blobs->blobs[0].n_high, 4u);
  EXPECT_EQ(blobs->blobs[0].seed_x, 0);
}

TEST_F(SeedFillTest, MomentsGiveCentroidAndOrientationOfABar) {
  constexpr int kW = 40, kH = 40;
  std::vector<std::uint32_t> m(kW * kH, 0);
  for (int k = 5; k < 35; ++k) {  // a diagonal band, 3 px thick
    for (int t = -1; t <= 1; ++t)
      m[static_cast<std::size_t>(k * kW + k + t)] = grow_bit(0) | seed_bit(0);
  }
  ColorConfig cfg = config(Connectivity::kEight, 20);
  cfg.color_count = 1;
  ASSERT_EQ(seed_fill_masks(cfg, m.data(), kW, kH, kW, *work, *blobs), Status::kOk);
  ASSERT_EQ(blobs->count, 1u);
  const Blob& b = blobs->blobs[0];
  EXPECT_NEAR(b.cx_px, 19.5f, 1e-4f);
  EXPECT_NEAR(b.cy_px, 19.5f, 1e-4f);
  EXPECT_NEAR(b.orientation_rad, 0.7853982f, 0.01f);  // 45 deg: y grows with x
  EXPECT_TRUE(b.accepted);
  EXPECT_FLOAT_EQ(b.lambda, 1.0f);
}

TEST_F(SeedFillTest, TableOneIsAStepFunction) {
  ColorConfig cfg;
  set_paper_lambda_table(cfg);
  EXPECT_FALSE(lambda_accepts(cfg, 19, 1.0f));  // noise
  EXPECT_TRUE(lambda_accepts(cfg, 20, 0.15f));
  EXPECT_FALSE(lambda_accepts(cfg, 39, 0.14f));  // still the 20 row
  EXPECT_TRUE(lambda_accepts(cfg, 39, 0.15f));
  EXPECT_FALSE(lambda_accepts(cfg, 40, 0.15f));  // the 40 row asks 0.25
  EXPECT_TRUE(lambda_accepts(cfg, 100, 0.45f));
  EXPECT_FALSE(lambda_accepts(cfg, 200, 0.49f));
  EXPECT_TRUE(lambda_accepts(cfg, 100000, 0.3f));
  EXPECT_FALSE(lambda_accepts(cfg, 100000, 0.29f));
}

TEST_F(SeedFillTest, InterferenceWithFewSeedsIsListedButRejected) {
  constexpr int kW = 30, kH = 30;
  std::vector<std::uint32_t> m(kW * kH, 0);
  for (int y = 0; y < 20; ++y) {
    for (int x = 0; x < 20; ++x) m[static_cast<std::size_t>(y * kW + x)] = grow_bit(0);
  }
  m[0] |= seed_bit(0);  // 400 px, 1 seed: lambda 0.0025 < 0.5
  ColorConfig cfg = config(Connectivity::kEight, 20);
  cfg.color_count = 1;
  ASSERT_EQ(seed_fill_masks(cfg, m.data(), kW, kH, kW, *work, *blobs), Status::kOk);
  ASSERT_EQ(blobs->count, 1u);
  EXPECT_FALSE(blobs->blobs[0].accepted);
  EXPECT_EQ(blobs->blobs[0].n_low, 1u);
}

TEST_F(SeedFillTest, TooManyRunsIsReportedAndLeavesTheListUntouched) {
  constexpr int kW = 640, kH = 480;
  std::vector<std::uint32_t> m(kW * kH, 0);
  for (int y = 0; y < kH; ++y) {
    for (int x = y % 2; x < kW; x += 2)
      m[static_cast<std::size_t>(y * kW + x)] = grow_bit(0) | seed_bit(0);
  }
  ColorConfig cfg = config(Connectivity::kFour, 20);
  cfg.color_count = 1;
  blobs->count = 7;
  expect_core_error(Status::kCapacityExceeded);
  EXPECT_EQ(seed_fill_masks(cfg, m.data(), kW, kH, kW, *work, *blobs), Status::kCapacityExceeded);
  EXPECT_EQ(blobs->count, 7u);
}

TEST_F(SeedFillTest, TooManyBlobsIsReportedNotDropped) {
  constexpr int kW = 128, kH = 120;  // 21 x 20 squares of 5 x 5 = 420 blobs of 25 px
  std::vector<std::uint32_t> m(kW * kH, 0);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      if (x % 6 < 5 && y % 6 < 5 && x < 126)
        m[static_cast<std::size_t>(y * kW + x)] = grow_bit(0) | seed_bit(0);
    }
  }
  ColorConfig cfg = config(Connectivity::kEight, 20);
  cfg.color_count = 1;
  blobs->count = 3;
  expect_core_error(Status::kCapacityExceeded);
  EXPECT_EQ(seed_fill_masks(cfg, m.data(), kW, kH, kW, *work, *blobs), Status::kCapacityExceeded);
  EXPECT_EQ(blobs->count, 3u);
  // Under min_blob they are counted as noise instead, and the call succeeds.
  cfg.min_blob = 26;
  ASSERT_EQ(seed_fill_masks(cfg, m.data(), kW, kH, kW, *work, *blobs), Status::kOk);
  EXPECT_EQ(blobs->count, 0u);
  EXPECT_EQ(blobs->noise_blobs, 420u);
}

TEST_F(SeedFillTest, RgbFramePathFindsAPaintedSquare) {
  constexpr int kW = 48, kH = 32;
  std::vector<std::uint8_t> rgb(kW * kH * 3, 128);  // grey
  for (int y = 10; y < 20; ++y) {
    for (int x = 5; x < 25; ++x) {
      std::uint8_t* p = &rgb[static_cast<std::size_t>((y * kW + x) * 3)];
      p[0] = 220, p[1] = 20, p[2] = 30;  // red, hue just below 0
    }
  }
  ColorConfig cfg = config(Connectivity::kEight, 20);
  cfg.colors[0] = {HsiBox{240, 5, 150, 255, 40, 255}, HsiBox{230, 15, 80, 255, 20, 255},
                   ColorKind::kChromatic, true, 3000};
  cfg.color_count = 1;
  ColorTable table;
  ASSERT_EQ(build_color_table(cfg, table), Status::kOk);
  const ImageView view{rgb.data(), kW, kH, kW * 3, PixelFormat::kRgb24};
  ASSERT_EQ(seed_fill(table, cfg, view, *work, *blobs), Status::kOk);
  ASSERT_EQ(blobs->count, 1u);
  const Blob& b = blobs->blobs[0];
  EXPECT_EQ(b.n_high, 200u);
  EXPECT_EQ(std::tie(b.x0, b.y0, b.x1, b.y1), std::make_tuple(5, 10, 24, 19));
  // An odd-width YUYV frame is refused.
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(seed_fill(table, cfg, {rgb.data(), 47, kH, 94, PixelFormat::kYuyv}, *work, *blobs),
            Status::kInvalidArgument);
}

}  // namespace
}  // namespace stride::vision
