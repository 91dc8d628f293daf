// Floating-point reference of docs/method.md §1, the oracle for the core's integer colour space.
#pragma once

#include <cmath>
#include <cstdint>

namespace stride::test {

/// A reference component: its exact real value before flooring, and the floored integer.
struct ReferenceValue {
  double real;
  int floored;
  /// True when the real value lies so close to an integer that rounding in either
  /// implementation may decide the floor: the only place a one-unit difference is allowed.
  bool near_boundary() const { return std::fabs(real - std::round(real)) < 1e-6; }
};

inline ReferenceValue reference_hue(int r, int g, int b) {
  if (r == g && g == b) return {0.0, 0};
  double angle = std::atan2(std::sqrt(3.0) * (g - b), 2.0 * r - g - b);
  if (angle < 0) angle += 2.0 * M_PI;
  const double real = 256.0 * angle / (2.0 * M_PI);
  return {real, static_cast<int>(std::floor(real)) % 256};
}

inline ReferenceValue reference_saturation(int r, int g, int b) {
  const int sum = r + g + b;
  if (sum == 0) return {0.0, 0};
  const double lowest = std::fmin(r, std::fmin(g, b));
  const double real = 255.0 * (1.0 - lowest / (sum / 3.0));
  return {real, static_cast<int>(std::floor(real))};
}

inline ReferenceValue reference_intensity(int r, int g, int b) {
  const double real = (r + g + b) / 3.0;
  return {real, static_cast<int>(std::floor(real))};
}

/// True when `actual` equals the reference, or is one unit off at a boundary (H wraps at 256).
inline bool agrees(const ReferenceValue& ref, int actual, int modulus = 0) {
  int diff = actual - ref.floored;
  if (modulus != 0) {
    diff = ((diff % modulus) + modulus) % modulus;
    if (diff > modulus / 2) diff -= modulus;
  }
  return diff == 0 || (ref.near_boundary() && (diff == 1 || diff == -1));
}

}  // namespace stride::test
