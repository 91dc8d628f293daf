// The planner's arithmetic (docs/method.md §8): poses in whole micro-metres and a binary angle,
// composed in integers. Integer sums do not depend on their order and integers cost a few
// instructions on an FPU-less ARM where a float operation is a library call, so "where does
// this sequence end" and "does it reach the goal" have one answer everywhere: in both planners,
// in any oracle, on the host and on the robot.
//
// A position is a pair of int32 micro-metres; a heading is a binary angle, 2^32 units a turn
// (kBamPerTurn), so that headings add and wrap with plain unsigned arithmetic. cos and sin of a
// binary angle are Q30 integers (2^30 is 1) from fixed polynomials, accurate to a few 1e-9.
// A motion's displacement is rotated into the frame of the pose it starts from and each
// coordinate rounded to the nearest micro-metre.
#pragma once

#include <cmath>
#include <cstdint>

#include "stride/math/se2.h"

namespace stride::planner {

/// Binary angle units in a full turn (the heading's uint32 wraps at exactly this).
inline constexpr double kBamPerTurn = 4294967296.0;

/// A pose or a relative displacement in the planner's arithmetic.
struct FixedPose {
  std::int32_t x_um = 0;        ///< forward, micro-metres
  std::int32_t y_um = 0;        ///< left, micro-metres
  std::uint32_t theta_bam = 0;  ///< heading, binary angle (2^32 a turn, counter-clockwise)
};

/// Metres to whole micro-metres, rounded to nearest (|metres| <= 2000 so that it fits).
inline std::int32_t to_um(float metres) {
  return static_cast<std::int32_t>(std::llround(static_cast<double>(metres) * 1e6));
}

/// Radians to a binary angle, rounded to nearest and taken modulo a turn.
inline std::uint32_t to_bam(float angle_rad) {
  const double turns = static_cast<double>(angle_rad) / (2.0 * math::kPiDouble);
  return static_cast<std::uint32_t>(
      static_cast<std::uint64_t>(std::llround((turns - std::floor(turns)) * kBamPerTurn)));
}

/// A binary angle in radians, in (-pi, pi].
inline float bam_to_rad(std::uint32_t theta_bam) {
  const double turns = static_cast<double>(static_cast<std::int32_t>(theta_bam)) / kBamPerTurn;
  return math::wrap_angle(static_cast<float>(turns * 2.0 * math::kPiDouble));
}

/// The circle distance between two headings, binary angle units in [0, 2^31].
inline std::uint32_t bam_between(std::uint32_t a, std::uint32_t b) {
  const std::uint32_t d = b - a;
  return d <= 0x80000000u ? d : 0u - d;
}

/// `pose` in the planner's arithmetic.
inline FixedPose to_fixed(const math::Pose2& pose) {
  return FixedPose{to_um(pose.x_m), to_um(pose.y_m), to_bam(pose.theta_rad)};
}

/// A fixed pose as floats (metres, radians in (-pi, pi]).
inline math::Pose2 to_float(const FixedPose& pose) {
  return math::Pose2{static_cast<float>(static_cast<double>(pose.x_um) * 1e-6),
                     static_cast<float>(static_cast<double>(pose.y_um) * 1e-6),
                     bam_to_rad(pose.theta_bam)};
}

/// cos and sin of a binary angle in Q30.
struct CosSin {
  std::int32_t cos_q30 = 1 << 30;
  std::int32_t sin_q30 = 0;
};

namespace detail {

// a * b / 2^30, rounded down (an arithmetic shift).
inline std::int32_t mul_q30(std::int32_t a, std::int32_t b) {
  return static_cast<std::int32_t>((static_cast<std::int64_t>(a) * b) >> 30);
}

}  // namespace detail

/// cos and sin of `theta_bam`: the octant reduced to [0, pi/4], then Taylor polynomials to
/// x^11 and x^12 in Q30 (truncation below 2e-10 there).
inline CosSin cos_sin(std::uint32_t theta_bam) {
  using detail::mul_q30;
  const std::uint32_t quadrant = theta_bam >> 30;
  const std::uint32_t within = theta_bam & 0x3FFFFFFFu;  // [0, pi/2) as [0, 2^30)
  const bool upper = within > 0x20000000u;               // above pi/4: use pi/2 - angle
  const std::uint32_t g = upper ? 0x40000000u - within : within;
  // x = g * (pi/2) / 2^30 in Q30: g * round(pi/2 * 2^31) / 2^31.
  const auto x = static_cast<std::int32_t>((static_cast<std::uint64_t>(g) * 3373259426u) >> 31);
  const std::int32_t z = mul_q30(x, x);
  constexpr std::int32_t kOne = 1 << 30;
  // sin x = x (1 - z/6 (1 - z/20 (1 - z/42 (1 - z/72 (1 - z/110)))))
  std::int32_t s = kOne - z / 110;
  s = kOne - mul_q30(z, s) / 72;
  s = kOne - mul_q30(z, s) / 42;
  s = kOne - mul_q30(z, s) / 20;
  s = kOne - mul_q30(z, s) / 6;
  s = mul_q30(x, s);
  // cos x = 1 - z/2 (1 - z/12 (1 - z/30 (1 - z/56 (1 - z/90 (1 - z/132)))))
  std::int32_t c = kOne - z / 132;
  c = kOne - mul_q30(z, c) / 90;
  c = kOne - mul_q30(z, c) / 56;
  c = kOne - mul_q30(z, c) / 30;
  c = kOne - mul_q30(z, c) / 12;
  c = kOne - mul_q30(z, c) / 2;
  if (upper) {
    const std::int32_t t = c;
    c = s;
    s = t;
  }
  switch (quadrant) {
    case 0: return CosSin{c, s};
    case 1: return CosSin{-s, c};
    case 2: return CosSin{-c, -s};
    default: return CosSin{s, -c};
  }
}

/// `a` followed by `b` (expressed in the frame of `a`), given cos_sin(a.theta_bam): `b`'s
/// displacement rotated and each coordinate rounded to the nearest micro-metre, the headings
/// added modulo a turn.
inline FixedPose compose(const FixedPose& a, const CosSin& cs, const FixedPose& b) {
  constexpr std::int64_t kHalf = std::int64_t{1} << 29;
  const std::int64_t dx = static_cast<std::int64_t>(cs.cos_q30) * b.x_um -
                          static_cast<std::int64_t>(cs.sin_q30) * b.y_um;
  const std::int64_t dy = static_cast<std::int64_t>(cs.sin_q30) * b.x_um +
                          static_cast<std::int64_t>(cs.cos_q30) * b.y_um;
  return FixedPose{a.x_um + static_cast<std::int32_t>((dx + kHalf) >> 30),
                   a.y_um + static_cast<std::int32_t>((dy + kHalf) >> 30),
                   a.theta_bam + b.theta_bam};
}

/// `a` followed by `b`.
inline FixedPose compose(const FixedPose& a, const FixedPose& b) {
  return compose(a, cos_sin(a.theta_bam), b);
}

/// floor(sqrt(v)), exactly.
inline std::uint32_t isqrt(std::uint64_t v) {
  std::uint64_t root = 0;
  std::uint64_t bit = std::uint64_t{1} << 62;
  while (bit > v) bit >>= 2;
  while (bit != 0) {
    if (v >= root + bit) {
      v -= root + bit;
      root = (root >> 1) + bit;
    } else {
      root >>= 1;
    }
    bit >>= 2;
  }
  return static_cast<std::uint32_t>(root);
}

}  // namespace stride::planner
