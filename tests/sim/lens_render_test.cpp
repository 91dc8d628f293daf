// The renderer's lens: a pinhole camera renders the frames it always has (their hashes are
// pinned), a distorting lens draws the floor where that lens puts it (the core's undistortion
// finds the line back on the floor, the pinhole model does not), and tile culling stays exact
// through the lens.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "render/render.h"
#include "stride/host/camera_config.h"

namespace {

using namespace stride::sim;
namespace vision = stride::vision;

// FNV-1a of a frame's bytes.
std::uint64_t fnv1a(const cv::Mat& img) {
  std::uint64_t h = 1469598103934665603ull;
  for (int v = 0; v < img.rows; ++v) {
    const auto* row = img.ptr<std::uint8_t>(v);
    for (std::size_t i = 0; i < static_cast<std::size_t>(img.cols) * img.elemSize(); ++i) {
      h = (h ^ row[i]) * 1099511628211ull;
    }
  }
  return h;
}

// Pinhole frames of two tracks at two sizes, in clean and varied light with distractors, one
// looking at the horizon: the hash of them all.
std::uint64_t pinned_scenes_hash() {
  std::uint64_t all = 0;
  for (const char* name : {"circle", "hurocup"}) {
    const Track track = Track::builtin(name);
    for (const int width : {320, 640}) {
      const auto in = head_camera_intrinsics(width, width * 3 / 4);
      for (const std::uint64_t seed : {0u, 5u}) {
        RenderOptions options;
        options.light_seed = seed;
        options.distractors = seed != 0 ? 10 : 0;
        const FloorRenderer renderer(track, options);
        for (int k = 0; k < 6; ++k) {
          const Pose2 at = track.pose_at(track.length_m() * k / 6.0);
          const auto pose = vision::make_camera_pose(
              static_cast<float>(at.x_m), static_cast<float>(at.y_m), 0.40f,
              static_cast<float>(at.heading_rad) + 0.05f * static_cast<float>(k - 3),
              k == 2 ? 0.2f : 0.61f, 0.01f * static_cast<float>(k));
          cv::Mat img;
          renderer.render(in, pose, img, static_cast<std::uint64_t>(k));
          all = all * 31 + fnv1a(img);
        }
      }
    }
  }
  return all;
}

// The shipped example lens (barrel, k1 = -0.25, k2 = 0.08) at the vision's 320x240.
vision::CameraIntrinsics barrel_lens() {
  return stride::host::load_camera_config(STRIDE_SOURCE_DIR "/data/cameras/pro5000-barrel.yaml")
      .scaled_to(320, 240);
}

TEST(LensRender, PinholeFramesAreBitIdenticalToThePinnedOnes) {
  // The value main's renderer gives these scenes before lenses existed: a pinhole camera
  // (distortion none) must keep every byte. Change it only for a change meant to alter images.
  EXPECT_EQ(pinned_scenes_hash(), 3296230129616460060ull);
}

// Worst distance (m) from the line's centre of the floor points that `model` finds for the
// centre of the line's pixels in each image row of `rgb`, rendered through a lens.
double worst_floor_error_m(const Track& track, const cv::Mat& rgb,
                           const vision::CameraIntrinsics& model, const vision::CameraPose& pose,
                           int& rows) {
  double worst = 0.0;
  rows = 0;
  const auto& line = track.line_rgb();
  for (int v = 0; v < rgb.rows; ++v) {
    double sum_u = 0.0;
    int n = 0;
    for (int u = 0; u < rgb.cols; ++u) {
      const cv::Vec3b c = rgb.at<cv::Vec3b>(v, u);
      if (std::abs(c[0] - line[0]) + std::abs(c[1] - line[1]) + std::abs(c[2] - line[2]) < 30) {
        sum_u += u;
        ++n;
      }
    }
    // Rows where the line shows whole (not cut by the image's edge).
    if (n < 2 || n > 40) continue;
    const float u_centre = static_cast<float>(sum_u / n);
    if (u_centre < 4.0f || u_centre > static_cast<float>(rgb.cols - 5)) continue;
    Eigen::Vector2f g;
    if (!vision::pixel_to_ground(model, pose, u_centre, static_cast<float>(v), g)) continue;
    ++rows;
    worst = std::max(worst, track.distance_to_paint_m(g.x(), g.y()));
  }
  return worst;
}

TEST(LensRender, DistortedFrameMeasuresRightOnlyWhenUndistorted) {
  const Track track = Track::builtin("straight");
  const vision::CameraIntrinsics lens = barrel_lens();
  vision::CameraIntrinsics pinhole = lens;
  pinhole.distortion = {};
  const FloorRenderer renderer(track, RenderOptions{});
  // Beside the line, parallel to it: the line runs down the image's right side, where the
  // lens bends it most and its error lies across the line.
  const Pose2 start = track.pose_at(0.5);
  const auto pose =
      vision::make_camera_pose(static_cast<float>(start.x_m), static_cast<float>(start.y_m) + 0.3f,
                               0.40f, static_cast<float>(start.heading_rad), 0.61f, 0.0f);
  cv::Mat distorted, straight;
  renderer.render(lens, pose, distorted);
  renderer.render(pinhole, pose, straight);
  EXPECT_GT(cv::norm(distorted, straight, cv::NORM_L1), 0.0);
  int rows = 0;
  // The row-centroid measurement's own error, on the pinhole frame measured as a pinhole.
  const double reference_m = worst_floor_error_m(track, straight, pinhole, pose, rows);
  EXPECT_GT(rows, 60);
  // Through the lens, the undistorting model finds the line as well as on a pinhole frame;
  // the pinhole model misses it by centimetres at the image's side.
  const double undistorted_m = worst_floor_error_m(track, distorted, lens, pose, rows);
  EXPECT_GT(rows, 60);
  EXPECT_LT(undistorted_m, reference_m + 0.002);
  const double ignored_m = worst_floor_error_m(track, distorted, pinhole, pose, rows);
  EXPECT_GT(ignored_m, 2.0 * reference_m);
  EXPECT_GT(ignored_m, 0.02);
  // In --gtest_output's report: the worst errors, mm.
  RecordProperty("pinhole_frame_mm", static_cast<int>(std::lround(reference_m * 1e3)));
  RecordProperty("undistorted_mm", static_cast<int>(std::lround(undistorted_m * 1e3)));
  RecordProperty("pinhole_model_mm", static_cast<int>(std::lround(ignored_m * 1e3)));
}

TEST(LensRender, TileCullingStaysExactThroughALens) {
  const vision::CameraIntrinsics lens = barrel_lens();
  for (const char* name : {"circle", "hurocup"}) {
    const Track track = Track::builtin(name);
    for (const std::uint64_t seed : {0u, 3u}) {
      RenderOptions culled;
      culled.light_seed = seed;
      culled.distractors = seed != 0 ? 12 : 0;
      RenderOptions every = culled;
      every.tile_culling = false;
      const FloorRenderer fast(track, culled), reference(track, every);
      for (int k = 0; k < 8; ++k) {
        const Pose2 at = track.pose_at(track.length_m() * k / 8.0);
        const auto pose = vision::make_camera_pose(
            static_cast<float>(at.x_m), static_cast<float>(at.y_m), 0.40f,
            static_cast<float>(at.heading_rad) + 0.1f * static_cast<float>(k % 5 - 2),
            k % 3 == 0 ? 0.25f : 0.8f, 0.0f);
        cv::Mat a, b;
        fast.render(lens, pose, a, static_cast<std::uint64_t>(k));
        reference.render(lens, pose, b, static_cast<std::uint64_t>(k));
        ASSERT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0) << name << " seed " << seed << " frame " << k;
      }
    }
  }
}

TEST(LensRender, OneRendererServesCamerasInTurn) {
  // The lens map follows the camera it is given: a pinhole frame after a lens's is the
  // pinhole's own.
  const Track track = Track::builtin("circle");
  const FloorRenderer renderer(track, RenderOptions{});
  const FloorRenderer fresh(track, RenderOptions{});
  const vision::CameraIntrinsics lens = barrel_lens();
  vision::CameraIntrinsics pinhole = lens;
  pinhole.distortion = {};
  const Pose2 at = track.pose_at(1.0);
  const auto pose =
      vision::make_camera_pose(static_cast<float>(at.x_m), static_cast<float>(at.y_m), 0.40f,
                               static_cast<float>(at.heading_rad), 0.61f, 0.0f);
  cv::Mat first, after, own;
  renderer.render(lens, pose, first);
  renderer.render(pinhole, pose, after);
  fresh.render(pinhole, pose, own);
  EXPECT_EQ(cv::norm(after, own, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(first, own, cv::NORM_L1), 0.0);
}

}  // namespace
