// The core through an installed Stride: HSI conversion, out-of-line in libstride_core.a. Exits 1
// when the colour maths gives the wrong answer (a grey has no saturation, a red has).
#include <cstdio>

#include "stride/vision/color_space.h"

int main() {
  using stride::vision::rgb_to_hsi;
  const stride::vision::Hsi grey = rgb_to_hsi(128, 128, 128);
  const stride::vision::Hsi red = rgb_to_hsi(255, 0, 0);
  std::printf("stride core: grey s=%d, red h=%d s=%d\n", grey.s, red.h, red.s);
  return grey.s == 0 && red.s > 0 ? 0 : 1;
}
