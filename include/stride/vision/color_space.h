// Integer HSI colour space of docs/method.md §1 (paper §2.2, eq. 1), exact to the formulas:
//   I = floor((R+G+B)/3)
//   S = floor(255 * (1 - min(R,G,B) / ((R+G+B)/3))), 0 for black
//   H = floor(256 * atan2(sqrt(3)(G-B), 2R-G-B) / 2pi) mod 256, 0 for greys
// H is found without floating point: an approximate hue from a small ratio table, then an exact
// fix-up by the sign of fixed-point cross products with the hue-boundary directions. Only a
// direction within ~1e-6 rad of a boundary can come out one unit off. S uses an exact
// reciprocal table instead of a division.
#pragma once

#include <cstdint>

namespace stride::vision {

/// One pixel in the HSI space of docs/method.md §1; each component 0..255.
struct Hsi {
  std::uint8_t h;
  std::uint8_t s;
  std::uint8_t i;
};

/// Intensity: floor((r+g+b)/3).
constexpr std::uint8_t intensity(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  return static_cast<std::uint8_t>((r + g + b) / 3);
}

/// Saturation: floor(255 * (sum - 3 min) / sum), 0 when r = g = b = 0.
std::uint8_t saturation(std::uint8_t r, std::uint8_t g, std::uint8_t b);

/// Hue: floor(128 * atan2(sqrt(3)(g-b), 2r-g-b) / pi) mod 256, 0 when r = g = b.
std::uint8_t hue(std::uint8_t r, std::uint8_t g, std::uint8_t b);

/// All three components of one pixel.
inline Hsi rgb_to_hsi(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  return Hsi{hue(r, g, b), saturation(r, g, b), intensity(r, g, b)};
}

}  // namespace stride::vision
