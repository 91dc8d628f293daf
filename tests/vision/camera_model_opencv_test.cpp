// The camera model's lens against OpenCV (host only): the core's fixed-step undistortion agrees
// with cv::undistortPoints iterated to convergence in double, and the forward model with
// cv::projectPoints, over every pixel of a wide kid-size lens.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <vector>

#include "core_errors.h"
#include "stride/vision/camera_model.h"

namespace stride::vision {
namespace {

class CameraModelOpenCvTest : public test::CoreTest {};

struct Lens {
  const char* name;
  LensDistortion distortion;
};

const Lens kLenses[] = {
    {"wide barrel", {-0.25f, 0.08f, 0.0f, 0.0f, 0.0f}},
    {"tangential and k3", {-0.28f, 0.09f, 0.0012f, -0.0009f, 0.005f}},
    {"pincushion", {0.15f, 0.02f, 0.0f, 0.0f, 0.0f}},
};

CameraIntrinsics camera(const LensDistortion& d) {
  CameraIntrinsics in;
  in.width_px = 320;
  in.height_px = 240;
  in.fx_px = 190.0f;
  in.fy_px = 189.0f;
  in.cx_px = 158.6f;
  in.cy_px = 121.3f;
  in.distortion = d;
  return in;
}

cv::Matx33d camera_matrix(const CameraIntrinsics& in) {
  return {in.fx_px, 0.0, in.cx_px, 0.0, in.fy_px, in.cy_px, 0.0, 0.0, 1.0};
}

cv::Vec<double, 5> coefficients(const LensDistortion& d) { return {d.k1, d.k2, d.p1, d.p2, d.k3}; }

TEST_F(CameraModelOpenCvTest, UndistortionMatchesUndistortPointsAtEveryPixel) {
  for (const Lens& lens : kLenses) {
    const CameraIntrinsics in = camera(lens.distortion);
    std::vector<cv::Point2d> pixels;
    for (int v = 0; v < in.height_px; ++v) {
      for (int u = 0; u < in.width_px; ++u) pixels.emplace_back(u, v);
    }
    std::vector<cv::Point2d> oracle;
    cv::undistortPoints(
        pixels, oracle, camera_matrix(in), coefficients(lens.distortion), cv::noArray(),
        cv::noArray(),
        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 200, 1e-12));
    double worst_px = 0.0;
    for (std::size_t i = 0; i < pixels.size(); ++i) {
      Eigen::Vector2f ideal;
      ASSERT_TRUE(pixel_to_normalized(in, static_cast<float>(pixels[i].x),
                                      static_cast<float>(pixels[i].y), ideal))
          << lens.name << " at " << pixels[i];
      // In pixels of the ideal image.
      const double ex = (ideal.x() - oracle[i].x) * in.fx_px;
      const double ey = (ideal.y() - oracle[i].y) * in.fy_px;
      worst_px = std::max(worst_px, std::hypot(ex, ey));
    }
    EXPECT_LT(worst_px, 2e-3) << lens.name;
  }
}

TEST_F(CameraModelOpenCvTest, DistortionMatchesProjectPoints) {
  for (const Lens& lens : kLenses) {
    const CameraIntrinsics in = camera(lens.distortion);
    std::vector<cv::Point3d> points;
    for (double y = -0.7; y <= 0.7; y += 0.05) {
      for (double x = -0.9; x <= 0.9; x += 0.05) points.emplace_back(x, y, 1.0);
    }
    std::vector<cv::Point2d> oracle;
    cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), camera_matrix(in),
                      coefficients(lens.distortion), oracle);
    // The camera 1 m above the floor looking straight down: floor point (x, -y) lies at
    // optical (x, y, 1).
    CameraPose pose;
    pose.position_m = Eigen::Vector3f(0.0f, 0.0f, 1.0f);
    pose.optical_to_ground << 1.0f, 0.0f, 0.0f, 0.0f, -1.0f, 0.0f, 0.0f, 0.0f, -1.0f;
    double worst_px = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      Eigen::Vector2f pixel;
      ASSERT_TRUE(ground_to_pixel(
          in, pose,
          Eigen::Vector2f(static_cast<float>(points[i].x), static_cast<float>(-points[i].y)),
          pixel));
      worst_px = std::max(worst_px, std::hypot(pixel.x() - oracle[i].x, pixel.y() - oracle[i].y));
    }
    EXPECT_LT(worst_px, 1e-3) << lens.name;
  }
}

}  // namespace
}  // namespace stride::vision
