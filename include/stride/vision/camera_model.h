// Pinhole camera over a flat floor: the geometry shared by line extraction (pixel -> floor)
// and the simulator's renderer (floor -> pixel, and each pixel's ray onto the floor).
//
// Frames. Ground: x forward, y left, z up, metres. Camera optical frame: z along the optical
// axis, x to the image's right, y to the image's bottom. Pixel (u, v): u to the right, v down,
// (0, 0) the centre of the top-left pixel.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace stride::vision {

/// Intrinsics of a distortion-free pinhole camera, in pixels.
struct CameraIntrinsics {
  int width_px = 640;
  int height_px = 480;
  float fx_px = 0.0f;
  float fy_px = 0.0f;
  float cx_px = 0.0f;
  float cy_px = 0.0f;
};

/// Where the camera is: position in the ground frame and rotation optical -> ground.
struct CameraPose {
  Eigen::Vector3f position_m = Eigen::Vector3f::Zero();
  Eigen::Matrix3f optical_to_ground = Eigen::Matrix3f::Identity();
};

/// Pose of a camera at `height_m` above (x_m, y_m), its optical axis turned by `yaw_rad`
/// (left positive), pitched down by `pitch_down_rad` and rolled by `roll_rad` (right side down).
inline CameraPose make_camera_pose(float x_m, float y_m, float height_m, float yaw_rad,
                                   float pitch_down_rad, float roll_rad) {
  // Optical axes expressed in the body frame (x forward, y left, z up) of a level camera.
  Eigen::Matrix3f optical_to_body;
  optical_to_body << 0.0f, 0.0f, 1.0f,  //
      -1.0f, 0.0f, 0.0f,                //
      0.0f, -1.0f, 0.0f;
  const float cy = std::cos(yaw_rad), sy = std::sin(yaw_rad);
  const float cp = std::cos(pitch_down_rad), sp = std::sin(pitch_down_rad);
  const float cr = std::cos(roll_rad), sr = std::sin(roll_rad);
  Eigen::Matrix3f yaw, pitch, roll;
  yaw << cy, -sy, 0.0f, sy, cy, 0.0f, 0.0f, 0.0f, 1.0f;
  pitch << cp, 0.0f, sp, 0.0f, 1.0f, 0.0f, -sp, 0.0f, cp;  // +pitch about y tips x down
  roll << 1.0f, 0.0f, 0.0f, 0.0f, cr, -sr, 0.0f, sr, cr;
  CameraPose pose;
  pose.position_m = Eigen::Vector3f(x_m, y_m, height_m);
  pose.optical_to_ground = yaw * pitch * roll * optical_to_body;
  return pose;
}

/// Where the ray through pixel (u, v) meets the floor z = 0. False when the ray points at or
/// above the horizon; `ground_m` is then untouched.
inline bool pixel_to_ground(const CameraIntrinsics& in, const CameraPose& pose, float u_px,
                            float v_px, Eigen::Vector2f& ground_m) {
  const Eigen::Vector3f ray_optical((u_px - in.cx_px) / in.fx_px, (v_px - in.cy_px) / in.fy_px,
                                    1.0f);
  const Eigen::Vector3f ray = pose.optical_to_ground * ray_optical;
  if (ray.z() >= -1e-6f) return false;
  const float t = -pose.position_m.z() / ray.z();
  ground_m = (pose.position_m + t * ray).head<2>();
  return true;
}

/// Pixel coordinates of a floor point. False when the point lies behind the camera.
inline bool ground_to_pixel(const CameraIntrinsics& in, const CameraPose& pose,
                            const Eigen::Vector2f& ground_m, Eigen::Vector2f& pixel) {
  const Eigen::Vector3f point(ground_m.x(), ground_m.y(), 0.0f);
  const Eigen::Vector3f p = pose.optical_to_ground.transpose() * (point - pose.position_m);
  if (p.z() <= 1e-6f) return false;
  pixel = Eigen::Vector2f(in.fx_px * p.x() / p.z() + in.cx_px, in.fy_px * p.y() / p.z() + in.cy_px);
  return true;
}

}  // namespace stride::vision
