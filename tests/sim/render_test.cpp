// The floor renderer: the line appears where ground_to_pixel says, markers and lighting.
#include "render/render.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using namespace stride::sim;
using stride::vision::ground_to_pixel;

cv::Vec3b at(const cv::Mat& img, const Eigen::Vector2f& px) {
  return img.at<cv::Vec3b>(static_cast<int>(std::lround(px.y())),
                           static_cast<int>(std::lround(px.x())));
}

bool near_color(const cv::Vec3b& c, const std::array<std::uint8_t, 3>& want, int tol) {
  for (int i = 0; i < 3; ++i) {
    if (std::abs(int(c[i]) - int(want[static_cast<std::size_t>(i)])) > tol) return false;
  }
  return true;
}

bool inside(const Eigen::Vector2f& px, const stride::vision::CameraIntrinsics& in) {
  return px.x() >= 2.0f && px.y() >= 2.0f && px.x() < static_cast<float>(in.width_px - 3) &&
         px.y() < static_cast<float>(in.height_px - 3);
}

TEST(Render, LineAppearsWhereGroundToPixelSays) {
  for (const std::string name : {"straight", "circle", "s-curve"}) {
    const Track track = Track::builtin(name);
    for (const auto& size : {std::pair{320, 240}, std::pair{640, 480}}) {
      const auto in = head_camera_intrinsics(size.first, size.second);
      const auto pose = stride::vision::make_camera_pose(0.1f, 0.03f, 0.40f, 0.1f, 0.61f, 0.02f);
      const cv::Mat img = render_camera_image(track, in, pose);
      ASSERT_EQ(img.cols, size.first);
      ASSERT_EQ(img.rows, size.second);
      int on = 0, off = 0;
      for (double s = 0.2; s < 2.0; s += 0.05) {
        const Pose2 c = track.pose_at(s);
        Eigen::Vector2f px;
        const Eigen::Vector2f centre(static_cast<float>(c.x_m), static_cast<float>(c.y_m));
        if (ground_to_pixel(in, pose, centre, px) && inside(px, in)) {
          EXPECT_TRUE(near_color(at(img, px), track.line_rgb(), 40)) << name << " s=" << s;
          ++on;
        }
        // 0.15 m to the side of the line: floor.
        const Eigen::Vector2f side(static_cast<float>(c.x_m - 0.15 * std::sin(c.heading_rad)),
                                   static_cast<float>(c.y_m + 0.15 * std::cos(c.heading_rad)));
        if (ground_to_pixel(in, pose, side, px) && inside(px, in)) {
          EXPECT_TRUE(near_color(at(img, px), track.floor_rgb(), 2)) << name << " s=" << s;
          ++off;
        }
      }
      EXPECT_GT(on, 5) << name;
      EXPECT_GT(off, 3) << name;
    }
  }
}

TEST(Render, ArrowMarkerIsDrawnPointingItsWay) {
  const Track track = Track::from_yaml(
      "segments: [{straight: 0.5}, {gap: {length: 1.0, marker: left}}, {straight: 1}]", "m");
  const Marker& m = track.markers()[0];
  const auto in = head_camera_intrinsics(640, 480);
  // Camera right above the marker, looking straight down (optical axis -z, image up = +x).
  const auto pose = stride::vision::make_camera_pose(
      static_cast<float>(m.pose.x_m), static_cast<float>(m.pose.y_m), 0.3f, 0.0f, 1.5707963f, 0.0f);
  const cv::Mat img = render_camera_image(track, in, pose);
  auto value = [&](double ax, double ay) {
    Eigen::Vector2f px;
    EXPECT_TRUE(ground_to_pixel(
        in, pose,
        Eigen::Vector2f(static_cast<float>(m.pose.x_m + ax), static_cast<float>(m.pose.y_m + ay)),
        px));
    return int(at(img, px)[0]);
  };
  EXPECT_LT(value(0.045, 0.045), 60);                            // dark square corner
  EXPECT_GT(value(0.0, 0.03), 180);                              // arrow head toward +y (left)
  EXPECT_LT(value(0.0, -0.045), 60);                             // no arrow toward the right edge
  EXPECT_GT(value(0.0, -0.02), 180);                             // the shaft
  EXPECT_NEAR(value(0.08, 0.08), int(track.floor_rgb()[0]), 3);  // floor
}

TEST(Render, LightSeedsVaryAndRepeat) {
  const Track track = Track::builtin("circle");
  const auto in = head_camera_intrinsics(320, 240);
  const auto pose = stride::vision::make_camera_pose(0.0f, 0.0f, 0.40f, 0.0f, 0.61f, 0.0f);
  RenderOptions a;
  a.light_seed = 5;
  a.distractors = 8;
  RenderOptions b = a;
  b.light_seed = 6;
  const cv::Mat a1 = render_camera_image(track, in, pose, a);
  const cv::Mat a2 = render_camera_image(track, in, pose, a);
  const cv::Mat b1 = render_camera_image(track, in, pose, b);
  const cv::Mat clean = render_camera_image(track, in, pose);
  EXPECT_EQ(cv::norm(a1, a2, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a1, b1, cv::NORM_L1), 0.0);
  EXPECT_GT(cv::norm(a1, clean, cv::NORM_L1), 0.0);
  EXPECT_EQ(make_distractors(track, 3, 8).size(), 8u);
  for (const auto& d : make_distractors(track, 3, 8)) {
    EXPECT_GT(track.distance_to_paint_m(d.x_m, d.y_m), d.radius_m);
  }
  const Lighting l = lighting_from_seed(5, track);
  EXPECT_GE(l.brightness, 0.65);
  EXPECT_LE(l.brightness, 1.3);
  EXPECT_GT(l.noise_sigma, 0.0);
}

// Tile culling only leaves out tests that cannot change a pixel: the image equals the one that
// tests every piece, marker, patch and shadow at every pixel, exactly, for poses along tracks
// with arcs, gaps, markers of both polarities, shadows and distractors, and looking up to the
// horizon.
TEST(Render, TileCullingGivesTheSameImageAsTestingEverything) {
  for (const char* name : {"circle", "s-curve", "hurocup"}) {
    const Track track = Track::builtin(name);
    for (const int width : {320, 640}) {
      const auto in = head_camera_intrinsics(width, width * 3 / 4);
      for (const std::uint64_t seed : {0u, 3u, 7u}) {
        RenderOptions culled;
        culled.light_seed = seed;
        culled.distractors = seed != 0 ? 12 : 0;
        RenderOptions every = culled;
        every.tile_culling = false;
        const FloorRenderer fast(track, culled), reference(track, every);
        // Along the track, then 0.3 m before each marker, looking at it.
        std::vector<Pose2> views;
        for (int k = 0; k < 12; ++k) views.push_back(track.pose_at(track.length_m() * k / 12.0));
        for (const Marker& m : track.markers()) {
          views.push_back({m.pose.x_m - 0.3 * std::cos(m.pose.heading_rad),
                           m.pose.y_m - 0.3 * std::sin(m.pose.heading_rad), m.pose.heading_rad});
        }
        for (int k = 0; k < static_cast<int>(views.size()); ++k) {
          const Pose2& at = views[static_cast<std::size_t>(k)];
          const float pitch = k % 3 == 0 ? 0.25f : 1.0f;  // some frames see the horizon
          const auto pose = stride::vision::make_camera_pose(
              static_cast<float>(at.x_m), static_cast<float>(at.y_m), 0.40f,
              static_cast<float>(at.heading_rad) + 0.1f * static_cast<float>(k % 5 - 2), pitch,
              0.0f);
          cv::Mat a, b;
          fast.render(in, pose, a, static_cast<std::uint64_t>(k));
          reference.render(in, pose, b, static_cast<std::uint64_t>(k));
          ASSERT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0)
              << name << " " << width << " seed " << seed << " frame " << k;
        }
      }
    }
  }
}

}  // namespace
