// Colour classes and the bitmask tables (paper §2.3, docs/method.md §2), with the seed and grow
// boxes of the variable-threshold seed fill (docs/method.md §3) and the saturation gate of eq. 2.
//
// Mask layout (32 bits): bit j is colour j's grow box, bit 16 + j its seed box, j < 16.
//
// The gate couples S and I, so it cannot live in the per-axis tables alone. It is kept exact and
// to look-ups: for each gated colour, a 256-entry table indexed by I holds the S threshold
// (chromatic: least S that passes; achromatic: largest S that passes); an intensity at which no
// S passes clears the colour's bits in IClass instead. Classifying a pixel is then
// HClass[H] & SClass[S] & IClass[I], plus, only for the gated colours still set, one look-up,
// a compare and an AND. a is taken in thousandths (gate_a_milli), so eq. 2 is decided in
// integers: chromatic passes when 1000 S + a_milli I > 255000.
#pragma once

#include <array>
#include <cstdint>

#include "stride/config.h"
#include "stride/status.h"
#include "stride/vision/image.h"

namespace stride::vision {

/// An inclusive box in HSI (all 0..255); h_min > h_max means the hue interval wraps through 0.
struct HsiBox {
  std::uint8_t h_min = 0, h_max = 255;
  std::uint8_t s_min = 0, s_max = 255;
  std::uint8_t i_min = 0, i_max = 255;
};

/// Whether the eq. 2 gate keeps saturated (chromatic) or unsaturated (achromatic) pixels.
enum class ColorKind : std::uint8_t { kChromatic, kAchromatic };

/// One colour class: a narrow seed box inside a wide grow box, and an optional gate.
struct ColorSpec {
  HsiBox seed;
  HsiBox grow;
  ColorKind kind = ColorKind::kChromatic;
  bool gated = false;              ///< apply eq. 2 with a = gate_a_milli / 1000
  std::uint16_t gate_a_milli = 0;  ///< eq. 2's a, in thousandths (0.6 -> 600)
};

/// Pixel connectivity of the seed fill.
enum class Connectivity : std::uint8_t { kFour = 4, kEight = 8 };

/// One row of Table 1: a blob of at least `n_high` pixels needs lambda >= `least_lambda`.
struct LambdaRow {
  std::uint32_t n_high = 0;
  float least_lambda = 0.0f;
};

/// A whole colour configuration (docs/formats.md, colour configuration), as the core sees it.
struct ColorConfig {
  std::array<ColorSpec, config::kMaxColors> colors{};
  std::size_t color_count = 0;
  Connectivity connectivity = Connectivity::kEight;
  std::uint32_t min_blob = 20;  ///< blobs below this many pixels are noise, not listed
  std::array<LambdaRow, config::kMaxLambdaRows> lambda_table{};
  std::size_t lambda_rows = 0;
};

/// Fills `cfg.lambda_table` with docs/method.md §3's Table 1 (20: 0.15 ... 10240: 0.3).
void set_paper_lambda_table(ColorConfig& cfg);

/// True when box `inner` lies inside `outer` (hue intervals as sets on the circle).
bool box_inside(const HsiBox& inner, const HsiBox& outer);

/// True when h lies in the box's hue interval (wrapping when h_min > h_max).
constexpr bool hue_in(const HsiBox& box, std::uint8_t h) {
  return box.h_min <= box.h_max ? (h >= box.h_min && h <= box.h_max)
                                : (h >= box.h_min || h <= box.h_max);
}

/// Mask bit of colour `j`'s grow box.
constexpr std::uint32_t grow_bit(std::size_t j) { return std::uint32_t{1} << j; }
/// Mask bit of colour `j`'s seed box.
constexpr std::uint32_t seed_bit(std::size_t j) { return std::uint32_t{1} << (16 + j); }

/// The lookup tables built from a ColorConfig: constant once built, shared by every frame.
struct ColorTable {
  std::array<std::uint32_t, 256> h_class{};  ///< paper's HClass
  std::array<std::uint32_t, 256> s_class{};  ///< paper's SClass
  std::array<std::uint32_t, 256> i_class{};  ///< paper's IClass (gate-impossible I cleared)
  std::uint32_t hue_bits = 0;                ///< bits whose hue interval is not the whole circle
  std::uint32_t gated_bits = 0;  ///< bits of the gated colours whose gate can clear a bit
  std::uint32_t slow_bits = 0;   ///< hue_bits | gated_bits: pixels needing more than two look-ups
  std::size_t gate_count = 0;
  /// Per gated colour: its bits, its kind, and the S threshold per I.
  struct Gate {
    std::uint32_t bits = 0;
    ColorKind kind = ColorKind::kChromatic;
    std::array<std::uint8_t, 256> s_threshold{};
  };
  std::array<Gate, config::kMaxGatedColors> gates{};
  std::size_t color_count = 0;
};

/// Checks a configuration: 1..16 colours, each seed box inside its grow box, at most
/// kMaxGatedColors gated colours, connectivity 4 or 8, lambda table ascending in n_high with
/// lambdas in [0, 1]. kInvalidArgument or kCapacityExceeded otherwise.
Status validate(const ColorConfig& cfg);

/// Builds the tables of `cfg` (a pure function). `table` is untouched on failure.
Status build_color_table(const ColorConfig& cfg, ColorTable& table);

/// Class mask of one pixel given its H, S, I (docs/method.md §2, with the gate).
inline std::uint32_t classify_hsi(const ColorTable& t, std::uint8_t h, std::uint8_t s,
                                  std::uint8_t i) {
  std::uint32_t m = t.h_class[h] & t.s_class[s] & t.i_class[i];
  std::uint32_t gated = m & t.gated_bits;
  for (std::size_t k = 0; gated != 0 && k < t.gate_count; ++k) {
    const ColorTable::Gate& g = t.gates[k];
    if ((gated & g.bits) == 0) continue;
    const std::uint8_t th = g.s_threshold[i];
    const bool pass = g.kind == ColorKind::kChromatic ? s >= th : s <= th;
    if (!pass) m &= ~g.bits;
    gated &= ~g.bits;
  }
  return m;
}

/// Class mask of one RGB pixel (computes H only when a hue-restricted colour is still possible).
std::uint32_t classify_rgb(const ColorTable& t, std::uint8_t r, std::uint8_t g, std::uint8_t b);

/// Class masks of row `y` of `image` into `masks[0 .. width_px)`, straight from its format
/// (YUYV is converted per pixel, as OpenCV's COLOR_YUV2RGB_YUYV, never as a whole frame).
void classify_row(const ColorTable& t, const ImageView& image, int y, std::uint32_t* masks);

/// The same for columns x0..x1 of row `y` only (0 <= x0 <= x1 < width_px), into masks[x0 .. x1]
/// (a YUYV span widens to whole pixel pairs): for callers that need a box, not the row.
void classify_span(const ColorTable& t, const ImageView& image, int y, int x0, int x1,
                   std::uint32_t* masks);

/// The RGB of a YUYV sample (BT.601 limited range, OpenCV's integer coefficients).
void yuv_to_rgb(std::uint8_t y, std::uint8_t u, std::uint8_t v, std::uint8_t rgb[3]);

}  // namespace stride::vision
