// The integer HSI of docs/method.md §1 against its floating-point reference.
#include "stride/vision/color_space.h"

#include <gtest/gtest.h>

#include "hsi_reference.h"

namespace stride::vision {
namespace {

using test::agrees;
using test::reference_hue;
using test::reference_intensity;
using test::reference_saturation;

::testing::AssertionResult matches_reference(int r, int g, int b) {
  const Hsi hsi = rgb_to_hsi(static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(g),
                             static_cast<std::uint8_t>(b));
  const auto h = reference_hue(r, g, b);
  const auto s = reference_saturation(r, g, b);
  const auto i = reference_intensity(r, g, b);
  if (agrees(h, hsi.h, 256) && agrees(s, hsi.s) && agrees(i, hsi.i)) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "rgb(" << r << "," << g << "," << b << "): got H" << int{hsi.h} << " S" << int{hsi.s}
         << " I" << int{hsi.i} << ", reference H" << h.real << " S" << s.real << " I" << i.real;
}

TEST(ColorSpace, GreysBlackAndWhiteHaveNoHueOrSaturation) {
  for (int v = 0; v < 256; ++v) {
    const auto u = static_cast<std::uint8_t>(v);
    const Hsi hsi = rgb_to_hsi(u, u, u);
    EXPECT_EQ(hsi.h, 0);
    EXPECT_EQ(hsi.s, 0);
    EXPECT_EQ(hsi.i, v);
  }
}

TEST(ColorSpace, PrimariesLandOnTheirHues) {
  // Red at 0, green at 2pi/3 (85.33 -> 85), blue at 4pi/3 (170.67 -> 170).
  EXPECT_EQ(hue(255, 0, 0), 0);
  EXPECT_EQ(hue(0, 255, 0), 85);
  EXPECT_EQ(hue(0, 0, 255), 170);
  EXPECT_EQ(saturation(255, 0, 0), 255);
  EXPECT_EQ(saturation(255, 255, 0), 255);
}

TEST(ColorSpace, RedsJustBelowZeroWrapToTheTopOfTheHueRange) {
  // A red with a little blue lies just clockwise of 0: H near 255, not near 0.
  EXPECT_GE(hue(200, 10, 20), 250);
  EXPECT_LE(hue(200, 20, 10), 5);
}

TEST(ColorSpace, EverySextantAgreesWithTheFloatReference) {
  // Sweep the hue circle at full and partial saturation and at several intensities.
  for (int level : {255, 180, 90, 30}) {
    for (int low : {0, level / 4, level / 2}) {
      for (int t = low; t <= level; ++t) {
        const int sextants[6][3] = {{level, t, low}, {t, level, low}, {low, level, t},
                                    {low, t, level}, {t, low, level}, {level, low, t}};
        for (const auto& rgb : sextants) {
          ASSERT_TRUE(matches_reference(rgb[0], rgb[1], rgb[2]));
        }
      }
    }
  }
}

TEST(ColorSpace, RgbLatticeAgreesWithTheFloatReference) {
  // Every 5th value per channel (52^3 colours) keeps this fast under qemu on ARM; the host
  // image tests cover real photographs pixel by pixel.
  for (int r = 0; r < 256; r += 5) {
    for (int g = 0; g < 256; g += 5) {
      for (int b = 0; b < 256; b += 5) {
        ASSERT_TRUE(matches_reference(r, g, b));
      }
    }
  }
}

}  // namespace
}  // namespace stride::vision
