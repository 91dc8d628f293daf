// Footsteps for straight walking and turning (paper §3.1, eq. 4 and 5; docs/method.md §5), with the
// foot-distance constraint Sy_min <= |P_l - P_r| <= Sy_max: a step that would break it is
// clipped (the swing foot is moved along the line between the feet), never emitted as is.
#pragma once

#include <array>
#include <cstddef>

#include "stride/config.h"
#include "stride/gait/leg_kinematics.h"
#include "stride/status.h"

namespace stride::gait {

/// Most footsteps in one planned sequence.
inline constexpr std::size_t kMaxFootsteps = config::kMaxFootsteps;

/// Where a foot lands: centre of its sole on the floor, and its heading (ground frame, rad).
struct Footstep {
  Side side = Side::kRight;
  float x_m = 0.0f;
  float y_m = 0.0f;
  float yaw_rad = 0.0f;
};

/// A step relative to the previous footprint (the other foot), in that footprint's frame:
/// forward s_x, lateral s_y (magnitude; towards the swing foot's side), and the turn added to
/// the heading.
struct StepCommand {
  float s_x_m = 0.0f;
  float s_y_m = 0.0f;
  float turn_rad = 0.0f;
};

/// A fixed-capacity footstep sequence.
struct FootstepList {
  std::array<Footstep, kMaxFootsteps> steps = {};
  std::size_t count = 0;
};

/// The constraint between the feet (docs/method.md §5), centre to centre, m.
struct FootDistanceLimits {
  float min_m = 0.060f;  // feet (6.4 cm wide) must not overlap
  float max_m = 0.140f;  // reach of a 0.2 m leg
};

/// Eq. 4 literally: p_x(n) = p_x(n-1) + s_x(n), p_y(n) = p_y(n-1) - (-1)^n s_y(n), n = 1..count,
/// from p(0) = (x0_m, y0_m). Writes p(1..count) to out_x_m/out_y_m (count entries each).
/// kInvalidArgument on null pointers.
Status straight_footsteps(float x0_m, float y0_m, const float* s_x_m, const float* s_y_m,
                          std::size_t count, float* out_x_m, float* out_y_m);

/// Eq. 5 (turning): each footprint is placed from the previous one (the other foot) along the
/// heading accumulated from the previous steps' turns,
///   P(n) = P(n-1) + R(phi(n-1)) [s_x(n), +-s_y(n)],  phi(n) = phi(n-1) + turn(n),
/// the lateral sign towards the swing foot (left +), feet alternating from the foot opposite
/// `start`. With every turn 0 this is eq. 4. Each footprint is checked against `limits`
/// against the previous one and clipped if needed (`clipped` counts them). kCapacityExceeded
/// if count > kMaxFootsteps, kInvalidArgument on bad limits; `out` untouched on failure.
Status turning_footsteps(const Footstep& start, const StepCommand* commands, std::size_t count,
                         const FootDistanceLimits& limits, FootstepList& out, std::size_t& clipped);

/// Distance between two footprints' centres, m.
float foot_distance_m(const Footstep& a, const Footstep& b);

/// Moves `swing` along the line from `stance` so that their distance lies in `limits`.
/// Returns true when it had to move it.
bool clip_to_foot_distance(const Footstep& stance, const FootDistanceLimits& limits,
                           Footstep& swing);

}  // namespace stride::gait
