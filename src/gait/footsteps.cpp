#include "stride/gait/footsteps.h"

#include <cmath>

namespace stride::gait {

Status straight_footsteps(float x0_m, float y0_m, const float* s_x_m, const float* s_y_m,
                          std::size_t count, float* out_x_m, float* out_y_m) {
  if (count > 0 &&
      (s_x_m == nullptr || s_y_m == nullptr || out_x_m == nullptr || out_y_m == nullptr)) {
    return report_error(Status::kInvalidArgument, "gait::straight_footsteps: null array");
  }
  float x = x0_m, y = y0_m;
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t n = i + 1;
    const float sign = (n % 2 == 1) ? 1.0f : -1.0f;  // -(-1)^n
    x += s_x_m[i];
    y += sign * s_y_m[i];
    out_x_m[i] = x;
    out_y_m[i] = y;
  }
  return Status::kOk;
}

float foot_distance_m(const Footstep& a, const Footstep& b) {
  return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
}

bool clip_to_foot_distance(const Footstep& stance, const FootDistanceLimits& limits,
                           Footstep& swing) {
  const float dx = swing.x_m - stance.x_m, dy = swing.y_m - stance.y_m;
  const float distance = std::hypot(dx, dy);
  float wanted = distance;
  if (distance < limits.min_m) wanted = limits.min_m;
  if (distance > limits.max_m) wanted = limits.max_m;
  if (wanted == distance) return false;
  float ux = 0.0f, uy = 0.0f;
  if (distance > 1e-6f) {
    ux = dx / distance;
    uy = dy / distance;
  } else {  // on top of each other: push sideways, towards the swing foot's side
    const float side = swing.side == Side::kLeft ? 1.0f : -1.0f;
    ux = -std::sin(stance.yaw_rad) * side;
    uy = std::cos(stance.yaw_rad) * side;
  }
  // Land just inside the band so float rounding cannot leave it outside.
  const float inside = wanted == limits.min_m ? wanted * (1.0f + 1e-5f) : wanted * (1.0f - 1e-5f);
  swing.x_m = stance.x_m + ux * inside;
  swing.y_m = stance.y_m + uy * inside;
  return true;
}

Status turning_footsteps(const Footstep& start, const StepCommand* commands, std::size_t count,
                         const FootDistanceLimits& limits, FootstepList& out,
                         std::size_t& clipped) {
  if (count > kMaxFootsteps) {
    return report_error(Status::kCapacityExceeded, "gait::turning_footsteps: too many steps");
  }
  if (count > 0 && commands == nullptr) {
    return report_error(Status::kInvalidArgument, "gait::turning_footsteps: null commands");
  }
  if (!(limits.min_m > 0.0f) || !(limits.max_m > limits.min_m)) {
    return report_error(Status::kInvalidArgument, "gait::turning_footsteps: foot distance limits");
  }
  FootstepList list;
  std::size_t clips = 0;
  Footstep previous = start;
  for (std::size_t n = 0; n < count; ++n) {
    const StepCommand& c = commands[n];
    Footstep next;
    next.side = previous.side == Side::kLeft ? Side::kRight : Side::kLeft;
    const float lateral = next.side == Side::kLeft ? c.s_y_m : -c.s_y_m;
    const float cp = std::cos(previous.yaw_rad), sp = std::sin(previous.yaw_rad);
    next.x_m = previous.x_m + cp * c.s_x_m - sp * lateral;
    next.y_m = previous.y_m + sp * c.s_x_m + cp * lateral;
    next.yaw_rad = previous.yaw_rad + c.turn_rad;
    if (clip_to_foot_distance(previous, limits, next)) ++clips;
    list.steps[n] = next;
    previous = next;
  }
  list.count = count;
  out = list;
  clipped = clips;
  return Status::kOk;
}

}  // namespace stride::gait
