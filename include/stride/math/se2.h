// Planar rigid motions (SE(2)) in float: the pose of the robot on the floor and the relative
// displacement of a basic motion (docs/method.md §8), composed as transforms. Header-only and tiny.
// Angles are in radians and kept in (-pi, pi] by wrap_angle().
#pragma once

#include <cmath>

namespace stride::math {

/// pi as a float (rounded up: 3.14159274f).
inline constexpr float kPi = 3.14159265358979323846f;
/// 2 pi as a float.
inline constexpr float kTwoPi = 2.0f * kPi;
/// pi as a double, for the host code that computes in double.
inline constexpr double kPiDouble = 3.14159265358979323846;

/// Degrees to radians.
constexpr float deg_to_rad(float angle_deg) { return angle_deg * (kPi / 180.0f); }

/// Radians to degrees.
constexpr float rad_to_deg(float angle_rad) { return angle_rad * (180.0f / kPi); }

/// The angle equal to `angle_rad` modulo 2 pi in (-pi, pi]. Exact (returns the input) when the
/// input already lies in that range; any finite input is accepted.
inline float wrap_angle(float angle_rad) {
  if (angle_rad > kPi || angle_rad <= -kPi) {
    angle_rad -= kTwoPi * std::floor((angle_rad + kPi) / kTwoPi);
    // floor() leaves [-pi, pi) up to rounding; fold the ends into (-pi, pi].
    if (angle_rad <= -kPi) angle_rad += kTwoPi;
    if (angle_rad > kPi) angle_rad -= kTwoPi;
  }
  return angle_rad;
}

/// A pose in the plane, or a relative displacement: position (x forward, y left) and heading
/// (counter-clockwise from x).
struct Pose2 {
  float x_m = 0.0f;        ///< forward, metres
  float y_m = 0.0f;        ///< left, metres
  float theta_rad = 0.0f;  ///< heading, radians in (-pi, pi]
};

/// `a` followed by `b`, where `b` is expressed in the frame of `a`, given cos and sin of
/// a.theta_rad (so a search can compute them once per node). compose(a, b) is this with
/// std::cos and std::sin, so both give bit-identical results.
inline Pose2 compose(const Pose2& a, float cos_a, float sin_a, const Pose2& b) {
  return Pose2{a.x_m + (cos_a * b.x_m - sin_a * b.y_m), a.y_m + (sin_a * b.x_m + cos_a * b.y_m),
               wrap_angle(a.theta_rad + b.theta_rad)};
}

/// `a` followed by `b`, where `b` is expressed in the frame of `a`: the transform a * b.
inline Pose2 compose(const Pose2& a, const Pose2& b) {
  return compose(a, std::cos(a.theta_rad), std::sin(a.theta_rad), b);
}

/// The inverse transform: compose(p, inverse(p)) is the identity (up to rounding).
inline Pose2 inverse(const Pose2& p) {
  const float c = std::cos(p.theta_rad);
  const float s = std::sin(p.theta_rad);
  return Pose2{-(c * p.x_m + s * p.y_m), s * p.x_m - c * p.y_m, wrap_angle(-p.theta_rad)};
}

/// `b` expressed in the frame of `a`: compose(inverse(a), b).
inline Pose2 relative(const Pose2& a, const Pose2& b) { return compose(inverse(a), b); }

/// Distance between the positions of two poses, metres.
inline float distance_m(const Pose2& a, const Pose2& b) {
  const float dx = b.x_m - a.x_m;
  const float dy = b.y_m - a.y_m;
  return std::sqrt(dx * dx + dy * dy);
}

/// Absolute heading difference of two poses, radians in [0, pi].
inline float angle_between_rad(const Pose2& a, const Pose2& b) {
  return std::fabs(wrap_angle(b.theta_rad - a.theta_rad));
}

}  // namespace stride::math
