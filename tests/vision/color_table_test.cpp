// Colour tables (docs/method.md §2) against a direct reading of the definitions on the float
// reference HSI, incl. hue wrap and both kinds of eq. 2 gate; input formats; config checks.
#include "stride/vision/color_table.h"
#include "stride/vision/color_space.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "core_errors.h"
#include "hsi_reference.h"

namespace stride::vision {
namespace {

using test::reference_hue;
using test::reference_intensity;
using test::reference_saturation;

HsiBox box(int h0, int h1, int s0, int s1, int i0, int i1) {
  return HsiBox{static_cast<std::uint8_t>(h0), static_cast<std::uint8_t>(h1),
                static_cast<std::uint8_t>(s0), static_cast<std::uint8_t>(s1),
                static_cast<std::uint8_t>(i0), static_cast<std::uint8_t>(i1)};
}

// Red through 0 (gated), green, grey floor (achromatic gate), white, an overlapping orange.
ColorConfig test_config() {
  ColorConfig cfg;
  set_paper_lambda_table(cfg);
  cfg.colors[0] = {box(245, 5, 120, 255, 40, 200), box(235, 15, 60, 255, 20, 230),
                   ColorKind::kChromatic, true, 2500};
  cfg.colors[1] = {box(75, 95, 100, 255, 30, 255), box(70, 100, 50, 255, 20, 255),
                   ColorKind::kChromatic, false, 0};
  cfg.colors[2] = {box(0, 255, 0, 20, 100, 200), box(0, 255, 0, 45, 80, 230),
                   ColorKind::kAchromatic, true, 700};
  cfg.colors[3] = {box(0, 255, 0, 15, 210, 255), box(0, 255, 0, 30, 190, 255),
                   ColorKind::kAchromatic, false, 0};
  cfg.colors[4] = {box(8, 20, 150, 255, 60, 255), box(0, 30, 100, 255, 40, 255),
                   ColorKind::kChromatic, true, 600};
  cfg.color_count = 5;
  return cfg;
}

bool in_box_ref(const HsiBox& b, int h, int s, int i) {
  const bool hue =
      b.h_min <= b.h_max ? (h >= b.h_min && h <= b.h_max) : (h >= b.h_min || h <= b.h_max);
  return hue && s >= b.s_min && s <= b.s_max && i >= b.i_min && i <= b.i_max;
}

// Eq. 2 read literally, in doubles: S/255 > 1 - a I/255 (chromatic), <= (achromatic).
bool gate_ref(const ColorSpec& c, int s, int i) {
  if (!c.gated) return true;
  const double a = c.gate_a_milli / 1000.0;
  const double lhs = s / 255.0, th = 1.0 - a * i / 255.0;
  return c.kind == ColorKind::kChromatic ? lhs > th : lhs <= th;
}

// The reference mask, or false when any component lies at a boundary (where one unit is allowed).
bool reference_mask(const ColorConfig& cfg, int r, int g, int b, std::uint32_t& mask) {
  const auto h = reference_hue(r, g, b), s = reference_saturation(r, g, b),
             i = reference_intensity(r, g, b);
  if (h.near_boundary() || s.near_boundary()) return false;
  mask = 0;
  for (std::size_t j = 0; j < cfg.color_count; ++j) {
    const ColorSpec& c = cfg.colors[j];
    // The gate at its own boundary (S/255 exactly at the threshold) is decided exactly by both.
    if (!gate_ref(c, s.floored, i.floored)) continue;
    if (in_box_ref(c.grow, h.floored, s.floored, i.floored)) mask |= grow_bit(j);
    if (in_box_ref(c.seed, h.floored, s.floored, i.floored)) mask |= seed_bit(j);
  }
  return true;
}

class ColorTableTest : public test::CoreTest {};

TEST_F(ColorTableTest, ClassMasksMatchTheDefinitionsOnAnRgbLattice) {
  const ColorConfig cfg = test_config();
  ColorTable table;
  ASSERT_EQ(build_color_table(cfg, table), Status::kOk);
  int compared = 0, with_colour = 0;
  for (int r = 0; r < 256; r += 7) {
    for (int g = 0; g < 256; g += 7) {
      for (int b = 0; b < 256; b += 7) {
        std::uint32_t want = 0;
        if (!reference_mask(cfg, r, g, b, want)) continue;
        const auto ur = static_cast<std::uint8_t>(r), ug = static_cast<std::uint8_t>(g),
                   ub = static_cast<std::uint8_t>(b);
        ASSERT_EQ(classify_rgb(table, ur, ug, ub), want) << r << "," << g << "," << b;
        const Hsi hsi = rgb_to_hsi(ur, ug, ub);
        ASSERT_EQ(classify_hsi(table, hsi.h, hsi.s, hsi.i), want);
        ++compared;
        with_colour += want != 0;
      }
    }
  }
  EXPECT_GT(compared, 30000);
  EXPECT_GT(with_colour, 3000);  // the lattice exercises the colours, not only empty masks
}

TEST_F(ColorTableTest, HueIntervalWrapsThroughZero) {
  ColorConfig cfg;
  set_paper_lambda_table(cfg);
  cfg.colors[0] = {box(250, 3, 0, 255, 0, 255), box(250, 3, 0, 255, 0, 255), ColorKind::kChromatic,
                   false, 0};
  cfg.color_count = 1;
  ColorTable t;
  ASSERT_EQ(build_color_table(cfg, t), Status::kOk);
  for (int h = 0; h < 256; ++h) {
    const bool in = h >= 250 || h <= 3;
    EXPECT_EQ((t.h_class[static_cast<std::size_t>(h)] & grow_bit(0)) != 0, in) << h;
  }
  EXPECT_NE(classify_rgb(t, 200, 10, 20) & grow_bit(0), 0u);  // just below 0
  EXPECT_NE(classify_rgb(t, 200, 12, 10) & grow_bit(0), 0u);  // just above 0
  EXPECT_EQ(classify_rgb(t, 10, 200, 10) & grow_bit(0), 0u);  // green
}

TEST_F(ColorTableTest, GateThresholdsFollowEquationTwoExactly) {
  // Sweep every (S, I) pair through classify_hsi with an open box: only the gate decides.
  for (ColorKind kind : {ColorKind::kChromatic, ColorKind::kAchromatic}) {
    for (std::uint16_t a : {std::uint16_t{600}, std::uint16_t{1000}, std::uint16_t{3000}}) {
      ColorConfig cfg;
      set_paper_lambda_table(cfg);
      cfg.colors[0] = {HsiBox{}, HsiBox{}, kind, true, a};
      cfg.color_count = 1;
      ColorTable t;
      ASSERT_EQ(build_color_table(cfg, t), Status::kOk);
      for (int i = 0; i < 256; ++i) {
        for (int s = 0; s < 256; ++s) {
          const double margin = s / 255.0 - (1.0 - a / 1000.0 * i / 255.0);
          if (std::fabs(margin) < 1e-9) continue;  // exactly on the threshold: checked below
          const bool want = gate_ref(cfg.colors[0], s, i);
          const bool got =
              classify_hsi(t, 0, static_cast<std::uint8_t>(s), static_cast<std::uint8_t>(i)) != 0;
          ASSERT_EQ(got, want) << "a " << a << " S " << s << " I " << i;
        }
      }
    }
  }
}

TEST_F(ColorTableTest, GateIsStrictForChromaticAndInclusiveForAchromatic) {
  // a = 0.6, I = 125: threshold 1 - 75/255 = 180/255 exactly.
  for (ColorKind kind : {ColorKind::kChromatic, ColorKind::kAchromatic}) {
    ColorConfig cfg;
    set_paper_lambda_table(cfg);
    cfg.colors[0] = {HsiBox{}, HsiBox{}, kind, true, 600};
    cfg.color_count = 1;
    ColorTable t;
    ASSERT_EQ(build_color_table(cfg, t), Status::kOk);
    const bool chromatic = kind == ColorKind::kChromatic;
    EXPECT_EQ(classify_hsi(t, 0, 180, 125) != 0, !chromatic);
    EXPECT_EQ(classify_hsi(t, 0, 181, 125) != 0, chromatic);
    EXPECT_EQ(classify_hsi(t, 0, 179, 125) != 0, !chromatic);
  }
}

TEST_F(ColorTableTest, RowsOfEveryFormatAgreeWithThePixelClassifier) {
  const ColorConfig cfg = test_config();
  ColorTable t;
  ASSERT_EQ(build_color_table(cfg, t), Status::kOk);
  constexpr int kW = 64;
  std::vector<std::uint8_t> rgb(kW * 3), bgr(kW * 3), yuyv(kW * 2);
  std::uint32_t seed = 12345;
  const auto next = [&] {
    return static_cast<std::uint8_t>((seed = seed * 1103515245u + 12345u) >> 24);
  };
  for (int x = 0; x < kW; ++x) {
    for (int c = 0; c < 3; ++c) rgb[static_cast<std::size_t>(3 * x + c)] = next();
    for (int c = 0; c < 3; ++c) {
      bgr[static_cast<std::size_t>(3 * x + c)] = rgb[static_cast<std::size_t>(3 * x + 2 - c)];
    }
  }
  for (auto& v : yuyv) v = next();
  std::uint32_t m_rgb[kW], m_bgr[kW], m_yuyv[kW];
  classify_row(t, {rgb.data(), kW, 1, kW * 3, PixelFormat::kRgb24}, 0, m_rgb);
  classify_row(t, {bgr.data(), kW, 1, kW * 3, PixelFormat::kBgr24}, 0, m_bgr);
  classify_row(t, {yuyv.data(), kW, 1, kW * 2, PixelFormat::kYuyv}, 0, m_yuyv);
  for (int x = 0; x < kW; ++x) {
    const std::uint8_t* p = &rgb[static_cast<std::size_t>(3 * x)];
    EXPECT_EQ(m_rgb[x], classify_rgb(t, p[0], p[1], p[2]));
    EXPECT_EQ(m_bgr[x], m_rgb[x]);
    const std::uint8_t* q = &yuyv[static_cast<std::size_t>(4 * (x / 2))];
    std::uint8_t c[3];
    yuv_to_rgb(q[x % 2 == 0 ? 0 : 2], q[1], q[3], c);
    EXPECT_EQ(m_yuyv[x], classify_rgb(t, c[0], c[1], c[2]));
  }
}

TEST_F(ColorTableTest, SpansClassifyAsTheirRowDoes) {
  const ColorConfig cfg = test_config();
  ColorTable t;
  ASSERT_EQ(build_color_table(cfg, t), Status::kOk);
  constexpr int kW = 40;
  std::vector<std::uint8_t> rgb(kW * 3), yuyv(kW * 2);
  std::uint32_t seed = 777;
  for (auto* v : {&rgb, &yuyv}) {
    for (auto& b : *v) b = static_cast<std::uint8_t>((seed = seed * 1103515245u + 12345u) >> 24);
  }
  const ImageView views[] = {{rgb.data(), kW, 1, kW * 3, PixelFormat::kRgb24},
                             {rgb.data(), kW, 1, kW * 3, PixelFormat::kBgr24},
                             {yuyv.data(), kW, 1, kW * 2, PixelFormat::kYuyv}};
  for (const ImageView& view : views) {
    std::uint32_t row[kW];
    classify_row(t, view, 0, row);
    for (const auto& [x0, x1] : {std::pair{0, kW - 1}, {3, 3}, {5, 12}, {7, kW - 1}, {0, 0}}) {
      std::uint32_t span[kW] = {};
      classify_span(t, view, 0, x0, x1, span);
      for (int x = x0; x <= x1; ++x) EXPECT_EQ(span[x], row[x]) << x0 << ".." << x1 << " at " << x;
    }
  }
}

TEST_F(ColorTableTest, AGateThatPassesItsWholeBoxNeedsNoSecondLook) {
  // Colour 2's gate (achromatic, a = 0.7) keeps every S <= 45 of its box up to I = 230; the
  // chromatic gates of colours 0 and 4 cut into their boxes. (The lattice test above checks
  // the masks against eq. 2 itself.)
  const ColorConfig cfg = test_config();
  ColorTable t;
  ASSERT_EQ(build_color_table(cfg, t), Status::kOk);
  EXPECT_EQ(t.gated_bits & (grow_bit(2) | seed_bit(2)), 0u);
  EXPECT_EQ(t.gated_bits, grow_bit(0) | seed_bit(0) | grow_bit(4) | seed_bit(4));
  EXPECT_EQ(t.gate_count, 3u);
}

TEST_F(ColorTableTest, YuvConversionHitsTheBt601Anchors) {
  std::uint8_t c[3];
  yuv_to_rgb(16, 128, 128, c);
  EXPECT_EQ(c[0], 0);
  EXPECT_EQ(c[1], 0);
  EXPECT_EQ(c[2], 0);
  yuv_to_rgb(235, 128, 128, c);
  EXPECT_EQ(c[0], 255);
  EXPECT_EQ(c[2], 255);
  yuv_to_rgb(81, 90, 240, c);  // BT.601 red
  EXPECT_GE(c[0], 250);
  EXPECT_LE(c[1], 5);
  EXPECT_LE(c[2], 5);
}

TEST_F(ColorTableTest, BadConfigsAreRejectedAndLeaveTheTableUntouched) {
  ColorTable t;
  t.color_count = 77;
  ColorConfig cfg = test_config();
  cfg.colors[1].seed = box(60, 95, 100, 255, 30, 255);  // seed hue outside grow
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(build_color_table(cfg, t), Status::kInvalidArgument);
  EXPECT_EQ(t.color_count, 77u);

  cfg = test_config();
  cfg.color_count = config::kMaxColors + 1;
  expect_core_error(Status::kCapacityExceeded);
  EXPECT_EQ(build_color_table(cfg, t), Status::kCapacityExceeded);

  cfg = test_config();
  for (std::size_t j = 0; j < cfg.color_count; ++j) cfg.colors[j].gated = true;
  expect_core_error(Status::kCapacityExceeded);
  EXPECT_EQ(build_color_table(cfg, t), Status::kCapacityExceeded);

  cfg = test_config();
  cfg.color_count = 0;
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(build_color_table(cfg, t), Status::kInvalidArgument);
  EXPECT_EQ(t.color_count, 77u);
}

TEST_F(ColorTableTest, WrappedSeedInsideWrappedGrowIsAccepted) {
  EXPECT_TRUE(box_inside(box(250, 2, 10, 20, 10, 20), box(240, 10, 0, 30, 0, 30)));
  EXPECT_FALSE(box_inside(box(250, 12, 10, 20, 10, 20), box(240, 10, 0, 30, 0, 30)));
  EXPECT_FALSE(box_inside(box(0, 255, 10, 20, 10, 20), box(240, 10, 0, 30, 0, 30)));
  EXPECT_TRUE(box_inside(box(3, 8, 10, 20, 10, 20), box(240, 10, 0, 30, 0, 30)));
}

TEST_F(ColorTableTest, TablesStayNearThreeKilobytes) {
  // 3 x 256 words of box tables plus 256 bytes per gated colour slot.
  EXPECT_LE(sizeof(ColorTable), 3 * 1024 + config::kMaxGatedColors * 264 + 64);
}

}  // namespace
}  // namespace stride::vision
