// Pinhole camera with lens distortion over a flat floor: the geometry shared by line extraction
// (pixel -> floor) and the simulator's renderer (floor -> pixel, and each pixel's ray onto the
// floor).
//
// Distortion is OpenCV's and ROS's plumb_bob (Brown-Conrady) model on normalised image
// coordinates (x, y) = ((u - cx) / fx, (v - cy) / fy) of the ideal pinhole:
//   r2 = x^2 + y^2,  radial = 1 + k1 r2 + k2 r2^2 + k3 r2^3
//   xd = x radial + 2 p1 x y + p2 (r2 + 2 x^2),  yd = y radial + p1 (r2 + 2 y^2) + 2 p2 x y
// and the measured pixel is (fx xd + cx, fy yd + cy).
//
// Frames. Ground: x forward, y left, z up, metres. Camera optical frame: z along the optical
// axis, x to the image's right, y to the image's bottom. Pixel (u, v): u to the right, v down,
// (0, 0) the centre of the top-left pixel.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace stride::vision {

/// Lens distortion, plumb_bob: radial k1, k2, k3 and tangential p1, p2 (unitless, on
/// normalised coordinates). All zero: a distortion-free pinhole.
struct LensDistortion {
  float k1 = 0.0f;
  float k2 = 0.0f;
  float p1 = 0.0f;
  float p2 = 0.0f;
  float k3 = 0.0f;
  /// True when every coefficient is zero.
  bool none() const { return k1 == 0.0f && k2 == 0.0f && p1 == 0.0f && p2 == 0.0f && k3 == 0.0f; }
};

/// Intrinsics of a pinhole camera, in pixels, and its lens distortion.
struct CameraIntrinsics {
  int width_px = 640;
  int height_px = 480;
  float fx_px = 0.0f;
  float fy_px = 0.0f;
  float cx_px = 0.0f;
  float cy_px = 0.0f;
  LensDistortion distortion{};
};

/// Newton steps undistort_normalized takes: from the distorted point, 6 steps reach float
/// precision for lenses up to |k1| ~ 0.5 over a kid-size camera's field of view.
constexpr int kUndistortSteps = 6;

/// The distorted normalised coordinates of the ideal ones (x, y) (the forward model above).
inline Eigen::Vector2f distort_normalized(const LensDistortion& d, float x, float y) {
  const float r2 = x * x + y * y;
  const float radial = 1.0f + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3));
  return Eigen::Vector2f(x * radial + 2.0f * d.p1 * x * y + d.p2 * (r2 + 2.0f * x * x),
                         y * radial + d.p1 * (r2 + 2.0f * y * y) + 2.0f * d.p2 * x * y);
}

/// The ideal normalised coordinates whose distortion is (xd, yd): kUndistortSteps Newton steps
/// from (xd, yd), no allocation, no loop of unknown length. False (and `ideal` untouched) where
/// the lens model folds over (its Jacobian is not positive) or the steps leave a residual above
/// 1e-4 (a tenth of a pixel at focal lengths up to 1000 px): there the model has no single
/// inverse, as beyond the rim of a strong barrel lens.
bool undistort_normalized(const LensDistortion& d, float xd, float yd, Eigen::Vector2f& ideal);

/// The ideal normalised coordinates of pixel (u, v), undistorted when the lens distorts. False
/// where undistort_normalized fails.
inline bool pixel_to_normalized(const CameraIntrinsics& in, float u_px, float v_px,
                                Eigen::Vector2f& ideal) {
  const float xd = (u_px - in.cx_px) / in.fx_px, yd = (v_px - in.cy_px) / in.fy_px;
  if (in.distortion.none()) {
    ideal = Eigen::Vector2f(xd, yd);
    return true;
  }
  return undistort_normalized(in.distortion, xd, yd, ideal);
}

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

/// Where the ray through pixel (u, v) meets the floor z = 0, the pixel undistorted first. False
/// when the ray points at or above the horizon or the pixel cannot be undistorted; `ground_m` is
/// then untouched.
inline bool pixel_to_ground(const CameraIntrinsics& in, const CameraPose& pose, float u_px,
                            float v_px, Eigen::Vector2f& ground_m) {
  Eigen::Vector2f ideal;
  if (!pixel_to_normalized(in, u_px, v_px, ideal)) return false;
  const Eigen::Vector3f ray_optical(ideal.x(), ideal.y(), 1.0f);
  const Eigen::Vector3f ray = pose.optical_to_ground * ray_optical;
  if (ray.z() >= -1e-6f) return false;
  const float t = -pose.position_m.z() / ray.z();
  ground_m = (pose.position_m + t * ray).head<2>();
  return true;
}

/// Pixel coordinates of a floor point, distorted by the lens. False when the point lies behind
/// the camera, or outside the lens's reach: beyond where the model folds over it maps points
/// back into the image, so only a point that undistorts back to itself counts as seen.
inline bool ground_to_pixel(const CameraIntrinsics& in, const CameraPose& pose,
                            const Eigen::Vector2f& ground_m, Eigen::Vector2f& pixel) {
  const Eigen::Vector3f point(ground_m.x(), ground_m.y(), 0.0f);
  const Eigen::Vector3f p = pose.optical_to_ground.transpose() * (point - pose.position_m);
  if (p.z() <= 1e-6f) return false;
  if (in.distortion.none()) {
    pixel =
        Eigen::Vector2f(in.fx_px * p.x() / p.z() + in.cx_px, in.fy_px * p.y() / p.z() + in.cy_px);
    return true;
  }
  const Eigen::Vector2f ideal(p.x() / p.z(), p.y() / p.z());
  const Eigen::Vector2f d = distort_normalized(in.distortion, ideal.x(), ideal.y());
  Eigen::Vector2f back;
  if (!undistort_normalized(in.distortion, d.x(), d.y(), back) ||
      (back - ideal).norm() > 1e-3f * (1.0f + ideal.norm())) {
    return false;
  }
  pixel = Eigen::Vector2f(in.fx_px * d.x() + in.cx_px, in.fy_px * d.y() + in.cy_px);
  return true;
}

}  // namespace stride::vision
