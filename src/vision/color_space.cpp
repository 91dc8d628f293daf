#include "stride/vision/color_space.h"

#include <cstdint>

#include "hsi_fast.h"

namespace stride::vision {

std::uint8_t saturation(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  unsigned lowest = r < g ? r : g;
  lowest = b < lowest ? b : lowest;
  return detail::saturation_sum_min(0u + r + g + b, lowest);
}

std::uint8_t hue(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  return detail::hue_xy(2 * r - g - b, g - b);
}

}  // namespace stride::vision
