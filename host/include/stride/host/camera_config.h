// Camera model YAML (data/cameras/*.yaml): pinhole intrinsics and the nominal mounting on the
// robot, loaded into the core's vision::CameraIntrinsics and vision::CameraPose.
//
//   name: pro5000
//   width_px: 640
//   height_px: 480
//   fx_px: 686.2        # focal lengths, px
//   fy_px: 686.2
//   cx_px: 319.5        # principal point, px ((0, 0) = centre of the top-left pixel)
//   cy_px: 239.5
//   mount: {x_m: 0.0, y_m: 0.0, height_m: 0.40, yaw_deg: 0.0, pitch_down_deg: 35.0, roll_deg: 0.0}
#pragma once

#include <string>

#include "stride/vision/camera_model.h"

namespace stride::host {

/// Where the camera sits on the robot: in the robot's ground frame (x forward, y left).
struct CameraMount {
  float x_m = 0.0f;
  float y_m = 0.0f;
  float height_m = 0.40f;
  float yaw_deg = 0.0f;
  float pitch_down_deg = 35.0f;
  float roll_deg = 0.0f;
};

/// A loaded camera model.
struct CameraConfig {
  std::string name;
  vision::CameraIntrinsics intrinsics;
  CameraMount mount;
  /// The camera's pose for the nominal mount (make_camera_pose).
  vision::CameraPose pose() const;
  /// The same intrinsics scaled to an image of another size (e.g. 320x240).
  vision::CameraIntrinsics scaled_to(int width_px, int height_px) const;
};

/// Parses camera YAML text; `where` prefixes every error. Throws Error.
CameraConfig parse_camera_config(const std::string& yaml_text, const std::string& where);

/// Reads and parses a camera file. Throws Error.
CameraConfig load_camera_config(const std::string& path);

}  // namespace stride::host
