// The core's arrow marker detector (src/vision/marker_detector.cpp) on what the robot's camera
// sees: the simulator's renderer draws a gap's marker (both polarities, the three directions)
// seen from the HIT-2's head camera as the marathon calibrates it (0.37 m high, pitched 1.0 rad
// down, 320x240, 50 deg field of view) at several distances ahead, headings and sideways
// offsets, under clean and seeded light; then the real HuroCup frames of tests/data/images.
// The rates are printed as a table; the assertions: every marker fully in
// view under clean light is found with its direction, and no marker, in any light, is given a
// wrong direction.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "render/render.h"
#include "stride/host/color_config.h"
#include "stride/math/se2.h"
#include "stride/vision/color_table.h"
#include "stride/vision/marker_detector.h"
#include "track/track.h"

namespace {

using namespace stride;
using stride::vision::MarkerDirection;

using stride::math::kPiDouble;
// The head camera as `stride-sim marathon` calibrates it on the standing HIT-2 (data/robots
// hit2.urdf, neck pitched 1.0 rad): 0.02 m ahead of the pelvis, 0.366 m high, 1.0 rad down.
constexpr float kCameraAheadM = 0.02f, kCameraHeightM = 0.366f, kCameraPitchRad = 1.0f;
constexpr int kWidth = 320, kHeight = 240;

// A course of 2 m of line, a 1 m gap with the marker, 2 m of line.
sim::Track course(MarkerDirection direction, bool dark) {
  const std::string yaml = std::string("segments:\n  - straight: 2.0\n  - gap: {length: 1.0, ") +
                           "marker: " + vision::to_string(direction) +
                           ", style: " + (dark ? "dark" : "light") + "}\n  - straight: 2.0\n";
  return sim::Track::from_yaml(yaml, "marker-course");
}

struct Outcome {
  bool found = false;
  bool right_direction = false;
  float confidence = 0.0f;
};

class MarkerOnRenderedFrames : public ::testing::Test {
 protected:
  void SetUp() override {
    colors_ = std::make_unique<host::ColorConfigFile>(
        host::load_color_config(STRIDE_SOURCE_DIR "/data/colors/marathon.yaml"));
    params_.dark_color = static_cast<std::uint8_t>(colors_->index_of("marker_dark", "test"));
    params_.light_color = static_cast<std::uint8_t>(colors_->index_of("marker_light", "test"));
    table_ = std::make_unique<vision::ColorTable>();
    ASSERT_EQ(vision::build_color_table(colors_->config, *table_), Status::kOk);
    work_ = std::make_unique<vision::MarkerWork>();
  }

  // The robot stands `ahead_m` before the marker's centre, `side_m` to its left, facing
  // `yaw_rad` off the marker's "forward".
  Outcome look(const sim::FloorRenderer& renderer, double ahead_m, double side_m, double yaw_rad) {
    const sim::Marker& m = renderer.track().markers().at(0);
    const double h = m.pose.heading_rad + yaw_rad;
    const double c = std::cos(h), s = std::sin(h);
    // The pelvis such that the marker lies ahead_m ahead of it and side_m to its left.
    const double px = m.pose.x_m - ahead_m * c + side_m * s;
    const double py = m.pose.y_m - ahead_m * s - side_m * c;
    const vision::CameraPose pose = vision::make_camera_pose(
        static_cast<float>(px + kCameraAheadM * c), static_cast<float>(py + kCameraAheadM * s),
        kCameraHeightM, static_cast<float>(h), kCameraPitchRad, 0.0f);
    cv::Mat rgb;
    renderer.render(sim::head_camera_intrinsics(kWidth, kHeight), pose, rgb);
    return detect(rgb, m.direction);
  }

  Outcome detect(const cv::Mat& rgb, MarkerDirection want) {
    const vision::ImageView view{rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step),
                                 vision::PixelFormat::kRgb24};
    vision::MarkerResult r;
    EXPECT_EQ(vision::detect_marker(*table_, colors_->config, view, params_, *work_, r),
              Status::kOk);
    return {r.found, r.found && r.direction == want, r.confidence};
  }

  std::unique_ptr<host::ColorConfigFile> colors_;
  std::unique_ptr<vision::ColorTable> table_;
  std::unique_ptr<vision::MarkerWork> work_;
  vision::MarkerParams params_;
};

TEST_F(MarkerOnRenderedFrames, EveryMarkerInViewIsFoundWithItsDirection) {
  const double distances[] = {0.15, 0.20, 0.25, 0.30, 0.35, 0.40, 0.45, 0.50, 0.60};
  const double yaws_deg[] = {-20.0, -10.0, 0.0, 10.0, 20.0};
  const double sides[] = {-0.06, 0.0, 0.06};
  const std::uint64_t seeds[] = {0, 3, 7};
  // Rows: distance; per row: cases, found with the right direction, found with a wrong one.
  struct Row {
    int cases = 0, right = 0, wrong = 0;
  };
  std::map<double, Row> by_distance;
  std::map<std::string, Row> by_kind;
  std::map<std::uint64_t, Row> by_seed;
  std::map<double, Row> by_yaw;
  int in_view_cases = 0, in_view_right = 0, wrong = 0;
  int seeded_cases = 0, seeded_right = 0;  // in view, facing it within 10 deg, seeded light
  for (const bool dark : {true, false}) {
    for (const MarkerDirection dir :
         {MarkerDirection::kForward, MarkerDirection::kLeft, MarkerDirection::kRight}) {
      const sim::Track track = course(dir, dark);
      const std::string kind = std::string(dark ? "dark " : "light ") + vision::to_string(dir);
      for (const std::uint64_t seed : seeds) {
        sim::RenderOptions options;
        options.light_seed = seed;
        const sim::FloorRenderer renderer(track, options);
        for (const double d : distances) {
          for (const double yaw : yaws_deg) {
            for (const double side : sides) {
              const Outcome o = look(renderer, d, side, yaw * kPiDouble / 180.0);
              by_seed[seed].cases++;
              by_seed[seed].right += o.right_direction ? 1 : 0;
              by_yaw[yaw].cases++;
              by_yaw[yaw].right += o.right_direction ? 1 : 0;
              Row& row = by_distance[d];
              Row& k = by_kind[kind];
              ++row.cases, ++k.cases;
              if (o.right_direction) ++row.right, ++k.right;
              if (o.found && !o.right_direction) {
                ++row.wrong, ++k.wrong, ++wrong;
                ADD_FAILURE() << kind << " at " << d << " m, yaw " << yaw << " deg, side " << side
                              << " m, light seed " << seed << ": wrong direction (confidence "
                              << o.confidence << ")";
              }
              // Fully in view: the square's near and far edges between 0.13 and 0.46 m ahead
              // of the pelvis (the view spans about 0.11-0.49 m at the image's centre column).
              // Asserted under clean light; under the seeded lights (brightness 0.65-1.3,
              // gradients, shadows) the rates are recorded: the colour config's absolute
              // intensity boxes then merge a dark square with a dim floor, or a white one
              // with a bright floor, before the detector sees them.
              if (d >= 0.20 && d <= 0.40 && std::abs(yaw) <= 10.0 && seed != 0) {
                ++seeded_cases;
                seeded_right += o.right_direction ? 1 : 0;
              }
              if (d >= 0.20 && d <= 0.40 && std::abs(side) < 0.07 && seed == 0) {
                ++in_view_cases;
                if (o.right_direction) {
                  ++in_view_right;
                } else {
                  ADD_FAILURE() << kind << " in view at " << d << " m, yaw " << yaw << " deg, side "
                                << side << " m, light seed " << seed << ": not found";
                }
              }
            }
          }
        }
      }
    }
  }
  std::printf(
      "marker detection on rendered frames (320x240, yaw -20..20 deg, side -6..6 cm, "
      "light seeds 0/3/7)\n  distance_m  cases  right  wrong  rate\n");
  for (const auto& [d, row] : by_distance) {
    std::printf("  %10.2f  %5d  %5d  %5d  %3.0f%%\n", d, row.cases, row.right, row.wrong,
                100.0 * row.right / row.cases);
  }
  std::printf("  kind           cases  right  wrong  rate\n");
  for (const auto& [kind, row] : by_kind) {
    std::printf("  %-13s  %5d  %5d  %5d  %3.0f%%\n", kind.c_str(), row.cases, row.right, row.wrong,
                100.0 * row.right / row.cases);
  }
  for (const auto& [seed, row] : by_seed) {
    std::printf("  light seed %2d  %5d  %5d  %3.0f%%\n", static_cast<int>(seed), row.cases,
                row.right, 100.0 * row.right / row.cases);
  }
  for (const auto& [yaw, row] : by_yaw) {
    std::printf("  yaw %5.0f deg  %5d  %5d  %3.0f%%\n", yaw, row.cases, row.right,
                100.0 * row.right / row.cases);
  }
  std::printf("  fully in view (0.20-0.40 m), clean light: %d / %d\n", in_view_right,
              in_view_cases);
  std::printf("  in view, yaw -10..10 deg, light seeds 3/7: %d / %d\n", seeded_right, seeded_cases);
  EXPECT_EQ(in_view_right, in_view_cases);
  // Under the seeded lights a white square drops out of its colour (dim, or tinted) and is
  // inferred around its arrow, turned with it: three in four of those in view and faced within
  // 10 deg are read (about half with squares aligned to the image and floor on the light side).
  EXPECT_GE(4 * seeded_right, 3 * seeded_cases);
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(in_view_cases, 400);
}

TEST_F(MarkerOnRenderedFrames, NoMarkerOnALineWithoutAGap) {
  const sim::Track track = sim::Track::builtin("s-curve");
  for (const double s : {0.5, 1.5, 2.5, 3.5}) {
    const sim::Pose2 p = track.pose_at(s);
    for (const std::uint64_t seed : {0u, 3u, 7u}) {
      sim::RenderOptions options;
      options.light_seed = seed;
      options.distractors = 20;
      const sim::FloorRenderer renderer(track, options);
      cv::Mat rgb;
      const double c = std::cos(p.heading_rad), sn = std::sin(p.heading_rad);
      renderer.render(
          sim::head_camera_intrinsics(kWidth, kHeight),
          vision::make_camera_pose(static_cast<float>(p.x_m + kCameraAheadM * c),
                                   static_cast<float>(p.y_m + kCameraAheadM * sn), kCameraHeightM,
                                   static_cast<float>(p.heading_rad), kCameraPitchRad, 0.0f),
          rgb);
      EXPECT_FALSE(detect(rgb, MarkerDirection::kForward).found) << s << " m, seed " << seed;
    }
  }
}

TEST_F(MarkerOnRenderedFrames, TheRealHurocupFrames) {
  // tests/data/images/PROVENANCE.md: frame 560 shows the black marker with a white "turn right"
  // arrow above the line's end; 0 and 900 the line, 740 a gap with no marker in view.
  const struct {
    const char* file;
    bool marker;
  } frames[] = {{"fira-marathon_image0.png", false},
                {"fira-marathon_image560.png", true},
                {"fira-marathon_image740.png", false},
                {"fira-marathon_image900.png", false}};
  for (const auto& f : frames) {
    const cv::Mat bgr = cv::imread(std::string(STRIDE_TEST_DATA_DIR "/images/") + f.file);
    ASSERT_FALSE(bgr.empty()) << f.file;
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    const Outcome o = detect(rgb, MarkerDirection::kRight);
    std::printf("  %-28s marker %-3s found %-3s right direction %-3s confidence %.2f\n", f.file,
                f.marker ? "yes" : "no", o.found ? "yes" : "no", o.right_direction ? "yes" : "no",
                static_cast<double>(o.confidence));
    EXPECT_EQ(o.found, f.marker) << f.file;
    if (f.marker) {
      EXPECT_TRUE(o.right_direction) << f.file;
    }
  }
}

}  // namespace
