// Test helper: binary masks of a line on the floor seen through the pinhole camera of
// camera_model.h (pixel_to_ground per pixel). A minimal stand-in for sim/'s renderer so the core
// line test runs without OpenCV (and on ARM under qemu).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "stride/vision/camera_model.h"

namespace stride::test {

/// A straight line on the floor: points p with n . p = offset_m, n = (-sin h, cos h); width_m wide.
struct FloorLine {
  float heading_rad = 0.0f;
  float offset_m = 0.0f;
  float width_m = 0.05f;
  /// When > 0: beyond x = bend_at_m the line turns left on an arc of this radius.
  float arc_radius_m = 0.0f;
  float bend_at_m = 0.0f;
  /// When > 0 (a straight line): the tape ends this far along.
  float end_at_m = 0.0f;
};

/// Distance from ground point (x, y) to the line's centre.
inline float distance_to_line(const FloorLine& l, float x, float y) {
  const float c = std::cos(l.heading_rad), s = std::sin(l.heading_rad);
  const float along = c * x + s * y, across = -s * x + c * y - l.offset_m;
  if (l.end_at_m > 0.0f && along > l.end_at_m) return INFINITY;
  if (l.arc_radius_m <= 0.0f || along <= l.bend_at_m) return std::fabs(across);
  // Arc centre: radius to the left of the bend point.
  const float bx = c * l.bend_at_m - s * l.offset_m, by = s * l.bend_at_m + c * l.offset_m;
  const float cx = bx - s * l.arc_radius_m, cy = by + c * l.arc_radius_m;
  return std::fabs(std::hypot(x - cx, y - cy) - l.arc_radius_m);
}

/// 1 where the pixel centre's ray meets the floor on the line, 0 elsewhere.
inline std::vector<std::uint8_t> render_line(const vision::CameraIntrinsics& in,
                                             const vision::CameraPose& pose, const FloorLine& l) {
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(in.width_px * in.height_px), 0);
  for (int v = 0; v < in.height_px; ++v) {
    for (int u = 0; u < in.width_px; ++u) {
      Eigen::Vector2f g;
      if (!vision::pixel_to_ground(in, pose, static_cast<float>(u), static_cast<float>(v), g)) {
        continue;
      }
      if (distance_to_line(l, g.x(), g.y()) <= 0.5f * l.width_m) {
        mask[static_cast<std::size_t>(v * in.width_px + u)] = 1;
      }
    }
  }
  return mask;
}

}  // namespace stride::test
