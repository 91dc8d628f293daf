// The camera model's lens: undistortion inverts the plumb_bob forward model to float precision
// in its fixed steps, without allocating; a distortion-free camera keeps the pinhole's exact
// arithmetic; pixel -> floor -> pixel round trips through a distorted lens.
#include "stride/vision/camera_model.h"

#include <gtest/gtest.h>

#include "allocation_guard.h"
#include "core_errors.h"

namespace stride::vision {
namespace {

class CameraModelTest : public test::CoreTest {};

// A kid-size wide lens at 320x240 (about 80 deg across): strong barrel distortion.
CameraIntrinsics wide_camera() {
  CameraIntrinsics in;
  in.width_px = 320;
  in.height_px = 240;
  in.fx_px = 190.0f;
  in.fy_px = 191.0f;
  in.cx_px = 161.2f;
  in.cy_px = 118.7f;
  in.distortion = {-0.25f, 0.08f, 0.001f, -0.0015f, -0.01f};
  return in;
}

float worst_round_trip(const CameraIntrinsics& in) {
  float worst = 0.0f;
  for (int v = 0; v < in.height_px; v += 3) {
    for (int u = 0; u < in.width_px; u += 3) {
      const float xd = (static_cast<float>(u) - in.cx_px) / in.fx_px;
      const float yd = (static_cast<float>(v) - in.cy_px) / in.fy_px;
      Eigen::Vector2f ideal;
      EXPECT_TRUE(undistort_normalized(in.distortion, xd, yd, ideal)) << u << ", " << v;
      const Eigen::Vector2f back = distort_normalized(in.distortion, ideal.x(), ideal.y());
      worst = std::max(worst, (back - Eigen::Vector2f(xd, yd)).norm());
    }
  }
  return worst;
}

TEST_F(CameraModelTest, UndistortionInvertsTheLensOverTheWholeImage) {
  // Float precision at the corners: well under a hundredth of a pixel.
  EXPECT_LT(worst_round_trip(wide_camera()), 2e-6f);
  CameraIntrinsics stronger = wide_camera();
  stronger.distortion = {-0.45f, 0.2f, 0.0f, 0.0f, 0.0f};
  EXPECT_LT(worst_round_trip(stronger), 2e-6f);
  CameraIntrinsics pincushion = wide_camera();
  pincushion.distortion = {0.3f, 0.05f, -0.002f, 0.002f, 0.01f};
  EXPECT_LT(worst_round_trip(pincushion), 2e-6f);
}

TEST_F(CameraModelTest, UndistortionMovesCornersOutwardForABarrelLens) {
  const CameraIntrinsics in = wide_camera();
  Eigen::Vector2f ideal;
  ASSERT_TRUE(pixel_to_normalized(in, 0.0f, 0.0f, ideal));
  const float xd = -in.cx_px / in.fx_px, yd = -in.cy_px / in.fy_px;
  // A barrel lens squeezes the corner in: its ideal ray lies farther out, by some 10 %.
  EXPECT_LT(ideal.x(), 1.05f * xd);
  EXPECT_LT(ideal.y(), 1.05f * yd);
}

TEST_F(CameraModelTest, DistortionFreeCameraKeepsThePinholeArithmetic) {
  CameraIntrinsics in = wide_camera();
  in.distortion = {};
  for (float u : {0.0f, 17.25f, 319.0f}) {
    for (float v : {0.0f, 99.5f, 239.0f}) {
      Eigen::Vector2f ideal;
      ASSERT_TRUE(pixel_to_normalized(in, u, v, ideal));
      EXPECT_EQ(ideal.x(), (u - in.cx_px) / in.fx_px);
      EXPECT_EQ(ideal.y(), (v - in.cy_px) / in.fy_px);
    }
  }
}

TEST_F(CameraModelTest, FoldedLensIsRefusedAndLeavesTheResultUntouched) {
  // radial = 1 - 0.5 r2 turns back at r2 = 2/3 (distorted radius 0.54): beyond it no ideal
  // point maps there.
  const LensDistortion folded{-0.5f, 0.0f, 0.0f, 0.0f, 0.0f};
  Eigen::Vector2f ideal(7.0f, 7.0f);
  EXPECT_FALSE(undistort_normalized(folded, 0.6f, 0.0f, ideal));
  EXPECT_EQ(ideal, Eigen::Vector2f(7.0f, 7.0f));
  EXPECT_TRUE(undistort_normalized(folded, 0.4f, 0.0f, ideal));
}

TEST_F(CameraModelTest, FloorPointsRoundTripThroughADistortedLens) {
  const CameraIntrinsics in = wide_camera();
  const CameraPose pose = make_camera_pose(0.0f, 0.0f, 0.4f, 0.1f, 0.6f, 0.02f);
  int seen = 0;
  for (float x = 0.2f; x < 2.0f; x += 0.1f) {
    for (float y = -1.0f; y <= 1.0f; y += 0.1f) {
      Eigen::Vector2f pixel, ground;
      if (!ground_to_pixel(in, pose, Eigen::Vector2f(x, y), pixel)) continue;
      if (pixel.x() < 0.0f || pixel.y() < 0.0f || pixel.x() > 319.0f || pixel.y() > 239.0f) {
        continue;
      }
      ++seen;
      ASSERT_TRUE(pixel_to_ground(in, pose, pixel.x(), pixel.y(), ground));
      EXPECT_NEAR(ground.x(), x, 1e-3f * x * x);
      EXPECT_NEAR(ground.y(), y, 1e-3f * x * x);
    }
  }
  EXPECT_GT(seen, 100);
}

TEST_F(CameraModelTest, FloorBeyondTheLensReachIsNotSeen) {
  // k3 < 0 folds this lens over some 60 deg off its axis: the forward model alone puts this
  // floor point, far to the side, back inside the image.
  const CameraIntrinsics in = wide_camera();
  const CameraPose pose = make_camera_pose(0.0f, 0.0f, 0.4f, 0.1f, 0.6f, 0.02f);
  const Eigen::Vector3f p =
      pose.optical_to_ground.transpose() * (Eigen::Vector3f(0.3f, -0.9f, 0.0f) - pose.position_m);
  const Eigen::Vector2f folded = distort_normalized(in.distortion, p.x() / p.z(), p.y() / p.z());
  const float u = in.fx_px * folded.x() + in.cx_px, v = in.fy_px * folded.y() + in.cy_px;
  ASSERT_TRUE(u >= 0.0f && u <= 319.0f && v >= 0.0f && v <= 239.0f) << u << ", " << v;
  Eigen::Vector2f pixel(-1.0f, -1.0f);
  EXPECT_FALSE(ground_to_pixel(in, pose, Eigen::Vector2f(0.3f, -0.9f), pixel));
  EXPECT_EQ(pixel, Eigen::Vector2f(-1.0f, -1.0f));
}

TEST_F(CameraModelTest, UndistortionAllocatesNothing) {
  const CameraIntrinsics in = wide_camera();
  const CameraPose pose = make_camera_pose(0.0f, 0.0f, 0.4f, 0.0f, 0.6f, 0.0f);
  Eigen::Vector2f ground;
  bool hit = false;
  STRIDE_EXPECT_NO_ALLOCATION(hit = pixel_to_ground(in, pose, 12.0f, 230.0f, ground));
  EXPECT_TRUE(hit);
}

}  // namespace
}  // namespace stride::vision
