// PCG32 against the reference implementation's published output, and the unbiased bounded draw.
#include "stride/planner/pcg32.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>

namespace stride::planner {
namespace {

TEST(Pcg32, MatchesTheReferenceDemoOutput) {
  // pcg32-demo.c: pcg32_srandom_r(&rng, 42u, 54u), first six outputs.
  Pcg32 rng(42u, 54u);
  const std::array<std::uint32_t, 6> expected = {0xa15c02b7u, 0x7b47f409u, 0xba1d3330u,
                                                 0x83d2f293u, 0xbfa4784bu, 0xcbed606eu};
  for (std::uint32_t value : expected) EXPECT_EQ(rng.next(), value);
}

TEST(Pcg32, SameSeedSameNumbersOtherSeedOtherNumbers) {
  Pcg32 a(7);
  Pcg32 b(7);
  Pcg32 c(8);
  int differ = 0;
  for (int i = 0; i < 100; ++i) {
    const std::uint32_t x = a.next();
    EXPECT_EQ(x, b.next());
    differ += x != c.next() ? 1 : 0;
  }
  EXPECT_GT(differ, 90);
}

TEST(Pcg32, BoundedDrawsStayInRangeAndCoverItEvenly) {
  Pcg32 rng(2026);
  std::array<int, 6> histogram{};
  constexpr int kDraws = 60000;
  for (int i = 0; i < kDraws; ++i) {
    const std::uint32_t k = rng.below(6);
    ASSERT_LT(k, 6u);
    ++histogram[k];
  }
  // Each bin expects 10000 with sd ~91: 5 sd either way.
  for (int count : histogram) {
    EXPECT_GT(count, 10000 - 460);
    EXPECT_LT(count, 10000 + 460);
  }
  EXPECT_EQ(rng.below(1), 0u);
}

}  // namespace
}  // namespace stride::planner
