#include "stride/vision/color_table.h"

#include <cstdint>

#include "hsi_fast.h"

namespace stride::vision {
namespace {

using detail::kClamp;
using detail::kClampLow;
using detail::kShift;
using detail::kYuv;

bool box_valid(const HsiBox& b) { return b.s_min <= b.s_max && b.i_min <= b.i_max; }

bool hue_full(const HsiBox& b) {
  return (b.h_min == 0 && b.h_max == 255) || (b.h_min == static_cast<std::uint8_t>(b.h_max + 1));
}

// Inline core of classify_rgb, shared by every pixel format.
// The rare paths, out of line so the hot loop keeps its registers: the hue (only when a
// hue-restricted colour is still possible) and the eq. 2 gates (only for gated colours still set).
__attribute__((noinline)) std::uint32_t finish_pixel(const ColorTable& t, std::uint32_t m,
                                                     std::uint32_t r, std::uint32_t g,
                                                     std::uint32_t b, std::uint32_t s,
                                                     std::uint32_t sum) {
  const std::uint32_t i = detail::third(sum);
  if ((m & t.hue_bits) != 0) {
    const auto x = static_cast<std::int32_t>(2 * r) - static_cast<std::int32_t>(g + b);
    const auto y = static_cast<std::int32_t>(g) - static_cast<std::int32_t>(b);
    m &= t.h_class[detail::hue_xy(x, y)];
  }
  std::uint32_t gated = m & t.gated_bits;
  for (std::size_t k = 0; gated != 0 && k < t.gate_count; ++k) {
    const ColorTable::Gate& gate = t.gates[k];
    if ((gated & gate.bits) == 0) continue;
    const std::uint8_t th = gate.s_threshold[i];
    const bool pass = gate.kind == ColorKind::kChromatic ? s >= th : s <= th;
    if (!pass) m &= ~gate.bits;
    gated &= ~gate.bits;
  }
  return m;
}

// `slow_bits` is t.slow_bits, passed in a register: the rows' stores could alias the table.
__attribute__((always_inline)) inline std::uint32_t classify_pixel(const ColorTable& t,
                                                                   std::uint32_t slow_bits,
                                                                   std::uint32_t r, std::uint32_t g,
                                                                   std::uint32_t b) {
  const std::uint32_t sum = r + g + b;
  std::uint32_t lowest = r < g ? r : g;
  lowest = b < lowest ? b : lowest;
  const std::uint32_t s = detail::saturation_sum_min(sum, lowest);
  const std::uint32_t m = t.s_class[s] & t.i_class[detail::kThirds.of[sum]];
  if (__builtin_expect((m & slow_bits) == 0, 1)) return m;
  return finish_pixel(t, m, r, g, b, s, sum);
}

template <int kR, int kB>
void classify_rgb_row(const ColorTable& t, const std::uint8_t* p, int width, std::uint32_t* out) {
  const std::uint32_t slow_bits = t.slow_bits;
  for (int x = 0; x < width; ++x, p += 3) {
    out[x] = classify_pixel(t, slow_bits, p[kR], p[1], p[kB]);
  }
}

void classify_yuyv_row(const ColorTable& t, const std::uint8_t* p, int width, std::uint32_t* out) {
  const std::uint8_t* clamp = kClamp.value - kClampLow;
  const std::uint32_t slow_bits = t.slow_bits;
  for (int x = 0; x + 1 < width; x += 2, p += 4) {
    const int ruv = kYuv.red_v[p[3]], guv = kYuv.green_v[p[3]] + kYuv.green_u[p[1]];
    const int buv = kYuv.blue_u[p[1]];
    for (int k = 0; k < 2; ++k) {
      const int yv = kYuv.luma[p[2 * k]];
      out[x + k] = classify_pixel(t, slow_bits, clamp[(yv + ruv) >> kShift],
                                  clamp[(yv + guv) >> kShift], clamp[(yv + buv) >> kShift]);
    }
  }
}

}  // namespace

Status validate(const ImageView& image) {
  if (image.data == nullptr || image.width_px <= 0 || image.height_px <= 0) {
    return Status::kInvalidArgument;
  }
  if (static_cast<std::size_t>(image.width_px) > config::kMaxImageWidth ||
      static_cast<std::size_t>(image.height_px) > config::kMaxImageHeight) {
    return Status::kCapacityExceeded;
  }
  if (image.format == PixelFormat::kYuyv && image.width_px % 2 != 0) {
    return Status::kInvalidArgument;
  }
  if (image.stride_bytes < image.width_px * bytes_per_pixel(image.format)) {
    return Status::kInvalidArgument;
  }
  return Status::kOk;
}

void set_paper_lambda_table(ColorConfig& cfg) {
  constexpr LambdaRow kRows[] = {{20, 0.15f},   {40, 0.25f},  {80, 0.45f},  {160, 0.5f},
                                 {320, 0.5f},   {640, 0.45f}, {1280, 0.4f}, {2560, 0.4f},
                                 {5120, 0.35f}, {10240, 0.3f}};
  cfg.lambda_rows = 0;
  for (const LambdaRow& row : kRows) cfg.lambda_table[cfg.lambda_rows++] = row;
}

bool box_inside(const HsiBox& in, const HsiBox& out) {
  if (in.s_min < out.s_min || in.s_max > out.s_max) return false;
  if (in.i_min < out.i_min || in.i_max > out.i_max) return false;
  for (int h = 0; h < 256; ++h) {
    const auto u = static_cast<std::uint8_t>(h);
    if (hue_in(in, u) && !hue_in(out, u)) return false;
  }
  return true;
}

Status validate(const ColorConfig& cfg) {
  if (cfg.color_count == 0) return Status::kInvalidArgument;
  if (cfg.color_count > config::kMaxColors) return Status::kCapacityExceeded;
  if (cfg.connectivity != Connectivity::kFour && cfg.connectivity != Connectivity::kEight) {
    return Status::kInvalidArgument;
  }
  if (cfg.lambda_rows > config::kMaxLambdaRows) return Status::kCapacityExceeded;
  for (std::size_t r = 0; r < cfg.lambda_rows; ++r) {
    const LambdaRow& row = cfg.lambda_table[r];
    if (!(row.least_lambda >= 0.0f && row.least_lambda <= 1.0f)) return Status::kInvalidArgument;
    if (r > 0 && row.n_high <= cfg.lambda_table[r - 1].n_high) return Status::kInvalidArgument;
  }
  std::size_t gated = 0;
  for (std::size_t j = 0; j < cfg.color_count; ++j) {
    const ColorSpec& c = cfg.colors[j];
    if (!box_valid(c.seed) || !box_valid(c.grow)) return Status::kInvalidArgument;
    if (!box_inside(c.seed, c.grow)) return Status::kInvalidArgument;
    if (c.gated) ++gated;
  }
  if (gated > config::kMaxGatedColors) return Status::kCapacityExceeded;
  return Status::kOk;
}

Status build_color_table(const ColorConfig& cfg, ColorTable& out) {
  const Status status = validate(cfg);
  if (!ok(status)) return report_error(status, "vision::build_color_table");
  ColorTable t{};
  t.color_count = cfg.color_count;
  for (std::size_t j = 0; j < cfg.color_count; ++j) {
    const ColorSpec& c = cfg.colors[j];
    const HsiBox* boxes[2] = {&c.grow, &c.seed};
    const std::uint32_t bits[2] = {grow_bit(j), seed_bit(j)};
    for (int k = 0; k < 2; ++k) {
      const HsiBox& b = *boxes[k];
      for (int v = 0; v < 256; ++v) {
        const auto u = static_cast<std::uint8_t>(v);
        if (hue_in(b, u)) t.h_class[u] |= bits[k];
        if (u >= b.s_min && u <= b.s_max) t.s_class[u] |= bits[k];
        if (u >= b.i_min && u <= b.i_max) t.i_class[u] |= bits[k];
      }
      if (!hue_full(b)) t.hue_bits |= bits[k];
      if (!hue_full(b)) t.slow_bits |= bits[k];
    }
    if (c.gated) {
      ColorTable::Gate& g = t.gates[t.gate_count++];
      g.bits = grow_bit(j) | seed_bit(j);
      g.kind = c.kind;
      for (std::uint32_t i = 0; i < 256; ++i) {
        // Largest S failing the chromatic test 1000 S + a I > 255000, i.e. largest S with
        // 1000 S <= 255000 - a I (-1 when none): achromatic passes S <= it, chromatic S > it.
        const std::int32_t room = 255000 - static_cast<std::int32_t>(c.gate_a_milli * i);
        const std::int32_t largest_fail = room < 0 ? -((-room + 999) / 1000) : room / 1000;
        const std::int32_t lf = largest_fail > 255 ? 255 : (largest_fail < -1 ? -1 : largest_fail);
        bool none = false;
        std::int32_t th;
        if (c.kind == ColorKind::kChromatic) {
          th = lf + 1;  // least passing S
          none = th > 255;
        } else {
          th = lf;  // largest passing S
          none = th < 0;
        }
        if (none) {
          t.i_class[i] &= ~g.bits;
          g.s_threshold[i] = 0;
        } else {
          g.s_threshold[i] = static_cast<std::uint8_t>(th);
        }
      }
      // A gate that passes every S of the grow box at every I the box keeps (the seed box lies
      // inside it) never clears a bit: its pixels need no second look.
      bool redundant = true;
      for (std::size_t i = 0; i < 256; ++i) {
        if ((t.i_class[i] & grow_bit(j)) == 0) continue;
        redundant =
            redundant && (c.kind == ColorKind::kChromatic ? g.s_threshold[i] <= c.grow.s_min
                                                          : g.s_threshold[i] >= c.grow.s_max);
      }
      if (!redundant) {
        t.gated_bits |= g.bits;
        t.slow_bits |= g.bits;
      }
    }
  }
  out = t;
  return Status::kOk;
}

std::uint32_t classify_rgb(const ColorTable& t, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  return classify_pixel(t, t.slow_bits, r, g, b);
}

void yuv_to_rgb(std::uint8_t y, std::uint8_t u, std::uint8_t v, std::uint8_t rgb[3]) {
  const std::uint8_t* clamp = kClamp.value - kClampLow;
  const int yv = kYuv.luma[y];
  rgb[0] = clamp[(yv + kYuv.red_v[v]) >> kShift];
  rgb[1] = clamp[(yv + kYuv.green_v[v] + kYuv.green_u[u]) >> kShift];
  rgb[2] = clamp[(yv + kYuv.blue_u[u]) >> kShift];
}

void classify_row(const ColorTable& t, const ImageView& image, int y, std::uint32_t* masks) {
  classify_span(t, image, y, 0, image.width_px - 1, masks);
}

void classify_span(const ColorTable& t, const ImageView& image, int y, int x0, int x1,
                   std::uint32_t* masks) {
  const std::uint8_t* row = image.data + static_cast<long>(y) * image.stride_bytes;
  switch (image.format) {
    case PixelFormat::kRgb24:
      classify_rgb_row<0, 2>(t, row + 3 * x0, x1 - x0 + 1, masks + x0);
      break;
    case PixelFormat::kBgr24:
      classify_rgb_row<2, 0>(t, row + 3 * x0, x1 - x0 + 1, masks + x0);
      break;
    case PixelFormat::kYuyv: {
      const int pair0 = x0 & ~1, end = x1 | 1;  // whole pairs: a pair shares its chroma
      classify_yuyv_row(t, row + 2 * pair0, end - pair0 + 1, masks + pair0);
      break;
    }
  }
}

}  // namespace stride::vision
