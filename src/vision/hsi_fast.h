// Private to src/vision: the exact integer HSI of docs/method.md §1, fast enough for a whole frame.
//   S: floor(255 (sum - 3 min) / sum) by a reciprocal table, exact (see kRecipShift).
//   H: the pixel's quadrant from exact signs, a guess of the hue within it from the ratio
//      b / (a + b) of its two axis components (a 1024-entry table per quadrant shape), then an
//      exact fix-up against the boundary directions (fixed-point cross products), at most a step
//      or two. Every answer is decided by the exact cross products; the guess only saves steps.
#pragma once

#include <array>
#include <cstdint>

#include "stride/math/se2.h"

namespace stride::vision::detail {

// Fixed-point scale of the boundary directions: 2^20 keeps every cross product inside int32
// (|sqrt3 cos| * 2^20 * 255 + |sin| * 2^20 * 510 < 2^31) with ~1e-6 relative precision.
inline constexpr double kScale = 1048576.0;
inline constexpr double kSqrt3 = 1.73205080756887729353;

constexpr double taylor_sin(double x) {
  double term = x, sum = x;
  for (int n = 1; n < 12; ++n) {
    term *= -x * x / ((2 * n) * (2 * n + 1));
    sum += term;
  }
  return sum;
}
constexpr double taylor_cos(double x) {
  double term = 1.0, sum = 1.0;
  for (int n = 1; n < 12; ++n) {
    term *= -x * x / ((2 * n - 1) * (2 * n));
    sum += term;
  }
  return sum;
}

struct Boundary {
  std::int32_t a, b;
};

// Boundary k lies at angle k * pi / 128 in the (2r-g-b, sqrt3 (g-b)) plane. For X = 2r-g-b and
// Y = g-b, the pixel lies at or counter-clockwise of boundary k exactly when A*Y - B*X >= 0 with
// A = sqrt3 cos * 2^20, B = sin * 2^20.
constexpr std::array<Boundary, 256> make_boundaries() {
  std::array<Boundary, 256> table{};
  for (int k = 0; k < 256; ++k) {
    const int octant = k / 32;
    const double r = (k % 32) * math::kPiDouble / 128.0;
    double x = taylor_cos(r), y = taylor_sin(r);
    constexpr double h = 0.70710678118654752440;
    for (int o = 0; o < octant; ++o) {
      const double nx = h * (x - y), ny = h * (x + y);
      x = nx;
      y = ny;
    }
    const double av = kSqrt3 * x * kScale, bv = y * kScale;
    table[static_cast<std::size_t>(k)] = {static_cast<std::int32_t>(av < 0 ? av - 0.5 : av + 0.5),
                                          static_cast<std::int32_t>(bv < 0 ? bv - 0.5 : bv + 0.5)};
  }
  return table;
}
inline constexpr std::array<Boundary, 256> kBoundaries = make_boundaries();

constexpr bool at_or_past(int k, std::int32_t x, std::int32_t y) {
  return kBoundaries[static_cast<std::size_t>(k & 255)].a * y -
             kBoundaries[static_cast<std::size_t>(k & 255)].b * x >=
         0;
}

// Reciprocals ceil(2^29 / d), d = 1..765. For n < 2^19, floor(n * R[d] / 2^29) = floor(n / d)
// exactly: the error term n * (R[d] d - 2^29) < 2^19 * 2^10 = 2^29.
inline constexpr int kRecipShift = 29;
constexpr std::array<std::uint32_t, 766> make_reciprocals() {
  std::array<std::uint32_t, 766> table{};
  table[0] = 0;
  for (std::uint32_t d = 1; d < 766; ++d) {
    table[d] = static_cast<std::uint32_t>(((std::uint64_t{1} << kRecipShift) + d - 1) / d);
  }
  return table;
}
inline constexpr std::array<std::uint32_t, 766> kReciprocals = make_reciprocals();

/// floor(n / d) for n < 2^19 and 1 <= d <= 765, without a division.
constexpr std::uint32_t divide(std::uint32_t n, std::uint32_t d) {
  return static_cast<std::uint32_t>((std::uint64_t{n} * kReciprocals[d]) >> kRecipShift);
}

// Ratio buckets: q = floor(1024 b / (a + b)) in 0..1023 for the quadrant's axis components a > 0,
// b >= 0. Two quadrant shapes: "even" (quadrants 0 and 2, a along X, b along Y) and "odd"
// (quadrants 1 and 3, a along Y, b along X). The table holds the hue offset within the quadrant
// at the bucket's lower end; the exact fix-up corrects it.
inline constexpr int kRatioBits = 10;
constexpr int search_in_quadrant(int lo, std::int32_t x, std::int32_t y) {
  for (int step = 32; step > 0; step /= 2) {
    if (at_or_past(lo + step, x, y)) lo += step;
  }
  return lo;
}
struct GuessTables {
  std::array<std::uint8_t, 1024> even{};
  std::array<std::uint8_t, 1024> odd{};
};
constexpr GuessTables make_guess_tables() {
  GuessTables t{};
  for (int q = 0; q < 1024; ++q) {
    const std::int32_t a = 1024 - q, b = q;
    // Scaled down so the cross products stay inside int32 (|x|, |y| <= 510 as for pixels).
    const std::int32_t as = (a * 255 + 1023) / 1024, bs = (b * 255) / 1024;
    t.even[static_cast<std::size_t>(q)] = static_cast<std::uint8_t>(search_in_quadrant(0, as, bs));
    t.odd[static_cast<std::size_t>(q)] =
        static_cast<std::uint8_t>(search_in_quadrant(64, -bs, as) - 64);
  }
  return t;
}
inline constexpr GuessTables kGuess = make_guess_tables();

/// Exact hue of docs/method.md §1 from X = 2r-g-b and Y = g-b.
inline std::uint8_t hue_xy(std::int32_t x, std::int32_t y) {
  if (x == 0 && y == 0) return 0;
  int lo;
  std::int32_t a, b;
  const std::uint8_t* guess;
  if (y >= 0 && x > 0) {
    lo = 0, a = x, b = y, guess = kGuess.even.data();
  } else if (x <= 0 && y > 0) {
    lo = 64, a = y, b = -x, guess = kGuess.odd.data();
  } else if (x < 0 && y <= 0) {
    lo = 128, a = -x, b = -y, guess = kGuess.even.data();
  } else {
    lo = 192, a = -y, b = x, guess = kGuess.odd.data();
  }
  const auto ua = static_cast<std::uint32_t>(a), ub = static_cast<std::uint32_t>(b);
  const std::uint32_t q = divide(ub << kRatioBits, ua + ub);
  int k = lo + guess[q];
  const int top = lo + 63;
  while (k > lo && !at_or_past(k, x, y)) --k;
  while (k < top && at_or_past(k + 1, x, y)) ++k;
  return static_cast<std::uint8_t>(k);
}

/// Exact saturation of docs/method.md §1 from the channel sum and minimum.
inline std::uint8_t saturation_sum_min(std::uint32_t sum, std::uint32_t lowest) {
  // kReciprocals[0] = 0, so black (sum 0) gives S = 0 without a branch.
  return static_cast<std::uint8_t>(divide(255u * (sum - 3u * lowest), sum));
}

/// floor(sum / 3) for sum <= 765.
constexpr std::uint32_t third(std::uint32_t sum) { return (sum * 43691u) >> 17; }

/// The same as a table, one load (for the per-pixel loops; outside ColorTable, which stays small).
struct Thirds {
  std::uint8_t of[766];
};
constexpr Thirds make_thirds() {
  Thirds t{};
  for (std::uint32_t sum = 0; sum < 766; ++sum) t.of[sum] = static_cast<std::uint8_t>(third(sum));
  return t;
}
inline constexpr Thirds kThirds = make_thirds();

// OpenCV's BT.601 integer coefficients (imgproc color_yuv), 20-bit fixed point.
inline constexpr int kCy = 1220542, kCub = 2116026, kCug = -409993, kCvg = -852492, kCvr = 1673527;
inline constexpr int kShift = 20, kHalf = 1 << (kShift - 1);

// A channel before clamping, (yv + chroma) >> kShift, lies in [-259, 537] for any Y, U, V
// (the extremes of the coefficients above): a table clamps it in one load.
inline constexpr int kClampLow = -259, kClampHigh = 537;
struct ClampTable {
  std::uint8_t value[kClampHigh - kClampLow + 1];
};
constexpr ClampTable make_clamp_table() {
  ClampTable t{};
  for (int v = kClampLow; v <= kClampHigh; ++v) {
    t.value[v - kClampLow] = static_cast<std::uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : v));
  }
  return t;
}
inline constexpr ClampTable kClamp = make_clamp_table();

// The conversion's terms by sample value, so a pair costs look-ups instead of multiplies:
// luma (Y - 16, floored at 0, times kCy) and each channel's chroma term with the rounding half.
struct YuvTerms {
  std::int32_t luma[256];
  std::int32_t red_v[256];
  std::int32_t green_u[256];
  std::int32_t green_v[256];
  std::int32_t blue_u[256];
};
constexpr YuvTerms make_yuv_terms() {
  YuvTerms t{};
  for (int c = 0; c < 256; ++c) {
    t.luma[c] = (c > 16 ? c - 16 : 0) * kCy;
    t.red_v[c] = kHalf + kCvr * (c - 128);
    t.green_u[c] = kCug * (c - 128);
    t.green_v[c] = kHalf + kCvg * (c - 128);
    t.blue_u[c] = kHalf + kCub * (c - 128);
  }
  return t;
}
inline constexpr YuvTerms kYuv = make_yuv_terms();
static_assert(((255 - 16) * kCy + kHalf + kCub * 127) >> kShift <= kClampHigh);
static_assert((kHalf + kCub * -128) >> kShift >= kClampLow);
static_assert((kHalf + kCvr * -128) >> kShift >= kClampLow);
static_assert(((255 - 16) * kCy + kHalf + kCvr * 127) >> kShift <= kClampHigh);
static_assert((kHalf + kCvg * 127 + kCug * 127) >> kShift >= kClampLow);
static_assert(((255 - 16) * kCy + kHalf + kCvg * -128 + kCug * -128) >> kShift <= kClampHigh);

/// The RGB channel sum of a YUYV sample (BT.601 limited range, OpenCV's integer coefficients).
inline std::uint32_t yuv_channel_sum(std::uint8_t y, std::uint8_t u, std::uint8_t v) {
  const std::uint8_t* clamp = kClamp.value - kClampLow;
  const int yv = kYuv.luma[y];
  return std::uint32_t{clamp[(yv + kYuv.red_v[v]) >> kShift]} +
         clamp[(yv + kYuv.green_v[v] + kYuv.green_u[u]) >> kShift] +
         clamp[(yv + kYuv.blue_u[u]) >> kShift];
}

}  // namespace stride::vision::detail
