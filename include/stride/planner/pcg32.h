// PCG32 (O'Neill, "PCG: a family of simple fast space-efficient statistically good algorithms for
// random number generation", 2014; the pcg32 XSH-RR variant): a small seeded generator so the
// random planner repeats run for run, on every target, without the standard library's engines.
#pragma once

#include <cstdint>

namespace stride::planner {

/// 64-bit state, 32-bit output PCG generator (XSH-RR). Same seed and stream, same numbers.
class Pcg32 {
 public:
  /// Seeds the generator as the reference pcg32_srandom_r(seed, stream) does.
  explicit Pcg32(std::uint64_t seed, std::uint64_t stream = 0xda3e39cb94b95bdbULL)
      : state_(0u), increment_((stream << 1u) | 1u) {
    (void)next();
    state_ += seed;
    (void)next();
  }

  /// The next 32 uniformly distributed bits.
  std::uint32_t next() {
    const std::uint64_t old = state_;
    state_ = old * 6364136223846793005ULL + increment_;
    const auto xorshifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
    const auto rotation = static_cast<std::uint32_t>(old >> 59u);
    return (xorshifted >> rotation) | (xorshifted << ((32u - rotation) & 31u));
  }

  /// A uniform integer in [0, bound), without modulo bias (Lemire's multiply-and-reject).
  /// `bound` must be at least 1.
  std::uint32_t below(std::uint32_t bound) {
    std::uint64_t product = static_cast<std::uint64_t>(next()) * bound;
    auto low = static_cast<std::uint32_t>(product);
    if (low < bound) {
      const std::uint32_t threshold = (0u - bound) % bound;
      while (low < threshold) {
        product = static_cast<std::uint64_t>(next()) * bound;
        low = static_cast<std::uint32_t>(product);
      }
    }
    return static_cast<std::uint32_t>(product >> 32u);
  }

 private:
  std::uint64_t state_;
  std::uint64_t increment_;
};

}  // namespace stride::planner
