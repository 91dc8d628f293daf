#include "stride/vision/color_space.h"

#include <array>
#include <cstdint>

namespace stride::vision {
namespace {

// Fixed-point scale of the boundary directions: 2^20 keeps every cross product inside int32
// (|sqrt3 cos| * 2^20 * 255 + |sin| * 2^20 * 510 < 2^31) with ~1e-6 relative precision.
constexpr double kScale = 1048576.0;
constexpr double kPi = 3.14159265358979323846;
constexpr double kSqrt3 = 1.73205080756887729353;

// Compile-time sine and cosine (Taylor series on an angle reduced to [-pi/4, pi/4]);
// used only to build the table below.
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

// Boundary k lies at angle k * pi / 128. We need k in 0..255; reduce by octant.
struct Direction {
  double c, s;
};
constexpr Direction boundary_direction(int k) {
  const int octant = k / 32;  // 32 boundaries per pi/4
  const double r = (k % 32) * kPi / 128.0;
  const double c = taylor_cos(r), s = taylor_sin(r);
  // Rotate (c, s) by octant * pi/4.
  constexpr double h = 0.70710678118654752440;
  double x = c, y = s;
  for (int o = 0; o < octant; ++o) {
    const double nx = h * (x - y), ny = h * (x + y);
    x = nx;
    y = ny;
  }
  return {x, y};
}

constexpr std::int32_t round_to_int(double v) {
  return static_cast<std::int32_t>(v < 0 ? v - 0.5 : v + 0.5);
}

// For boundary k: A = sqrt3 cos * 2^20, B = sin * 2^20. With X = 2r-g-b and Y = g-b, the
// pixel lies at or counter-clockwise of boundary k exactly when A*Y - B*X >= 0.
struct Boundary {
  std::int32_t a, b;
};
constexpr std::array<Boundary, 256> make_boundaries() {
  std::array<Boundary, 256> table{};
  for (int k = 0; k < 256; ++k) {
    const Direction d = boundary_direction(k);
    table[static_cast<std::size_t>(k)] = {round_to_int(kSqrt3 * d.c * kScale),
                                          round_to_int(d.s * kScale)};
  }
  return table;
}
constexpr std::array<Boundary, 256> kBoundaries = make_boundaries();

inline bool at_or_past(int k, std::int32_t x, std::int32_t y) {
  const Boundary& bd = kBoundaries[static_cast<std::size_t>(k)];
  return bd.a * y - bd.b * x >= 0;
}

}  // namespace

std::uint8_t saturation(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  const unsigned sum = 0u + r + g + b;
  if (sum == 0) return 0;
  unsigned lowest = r < g ? r : g;
  lowest = b < lowest ? b : lowest;
  return static_cast<std::uint8_t>(255u * (sum - 3u * lowest) / sum);
}

std::uint8_t hue(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  const std::int32_t x = 2 * r - g - b;  // real axis of the chroma plane
  const std::int32_t y = g - b;          // imaginary axis, before the factor sqrt(3)
  if (x == 0 && y == 0) return 0;        // r = g = b: grey
  // Quadrant from exact signs; quadrant q holds hues 64q .. 64q+63.
  int lo;
  if (y >= 0 && x > 0) {
    lo = 0;
  } else if (x <= 0 && y > 0) {
    lo = 64;
  } else if (x < 0 && y <= 0) {
    lo = 128;
  } else {
    lo = 192;
  }
  // Largest k in the quadrant whose boundary the pixel has reached (monotonic within it).
  for (int step = 32; step > 0; step /= 2) {
    if (at_or_past(lo + step, x, y)) lo += step;
  }
  return static_cast<std::uint8_t>(lo);
}

}  // namespace stride::vision
