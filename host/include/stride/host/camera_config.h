// Camera model files (data/cameras/*.yaml, docs/formats.md "Camera"): pinhole intrinsics, lens
// distortion and the nominal mounting on the robot, loaded into the core's
// vision::CameraIntrinsics and vision::CameraPose. One loader reads three forms and tells them
// apart by their keys:
//
// 1. Stride's own file, a distortion-free pinhole and its mount:
//   name: pro5000
//   width_px: 640
//   height_px: 480
//   fx_px: 686.2        # focal lengths, px
//   fy_px: 686.2
//   cx_px: 319.5        # principal point, px ((0, 0) = centre of the top-left pixel)
//   cy_px: 239.5
//   mount: {x_m: 0.0, y_m: 0.0, height_m: 0.40, yaw_deg: 0.0, pitch_down_deg: 35.0, roll_deg: 0.0}
// 2. A ROS camera_info YAML as camera_calibration writes it (image_width, image_height,
//    camera_name, camera_matrix, distortion_model plumb_bob or none, distortion_coefficients,
//    rectification_matrix, projection_matrix). It holds no mount: the nominal CameraMount.
// 3. Stride's file naming a camera_info file for its intrinsics and distortion, beside it:
//      camera_info: kid-wide-info.yaml   # a path relative to this file
//      mount: {height_m: 0.40, pitch_down_deg: 35.0}
//    The calibration stays the calibrator's file, untouched; the mount stays ours.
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

/// Parses camera YAML text in any of the three forms; `where` (the file's path) prefixes every
/// error and is where a camera_info reference resolves from. Throws Error.
CameraConfig parse_camera_config(const std::string& yaml_text, const std::string& where);

/// Reads and parses a camera file. Throws Error.
CameraConfig load_camera_config(const std::string& path);

}  // namespace stride::host
