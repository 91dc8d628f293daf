// Colours calibrated on the spot on courses of other colours (data/tracks/circle-*.yaml): on the
// head camera's rendered frames at the start, under several lights, the calibrated line and
// floor classes hold the true line and floor pixels; and `--auto-colors` walks such a course.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "marathon/marathon.h"
#include "render/render.h"
#include "shipped_marathon_options.h"
#include "stride/host/auto_calibrate.h"
#include "stride/host/color_config.h"
#include "stride/host/marker_finder.h"
#include "stride/vision/camera_model.h"
#include "stride/vision/color_table.h"
#include "stride/vision/marker_detector.h"
#include "stride/vision/seed_fill.h"
#include "track/track.h"

namespace stride::sim {
namespace {

const std::string kTracks = STRIDE_SOURCE_DIR "/data/tracks/";
const std::string kShipped = STRIDE_SOURCE_DIR "/data/colors/marathon.yaml";
const char* const kSchemes[] = {"circle-white-green.yaml", "circle-yellow-grey.yaml",
                                "circle-blue-beige.yaml"};

// Shares of the true line pixels the line class holds, of the true floor pixels it holds, and
// of the true floor pixels the floor class holds.
struct Shares {
  double line_on_line = 0.0, line_on_floor = 0.0, floor_on_floor = 0.0;
};

Shares classify_against_truth(const Track& track, const host::ColorConfigFile& colors,
                              const cv::Mat& rgb, const vision::CameraIntrinsics& in,
                              const vision::CameraPose& pose) {
  vision::ColorTable table;
  EXPECT_EQ(vision::build_color_table(colors.config, table), Status::kOk);
  const double half_m = track.line_width_m() / 2.0;
  long line_px = 0, floor_px = 0, line_hit = 0, floor_as_line = 0, floor_hit = 0;
  for (int v = 0; v < rgb.rows; ++v) {
    for (int u = 0; u < rgb.cols; ++u) {
      Eigen::Vector2f g;
      if (!vision::pixel_to_ground(in, pose, static_cast<float>(u) + 0.5f,
                                   static_cast<float>(v) + 0.5f, g)) {
        continue;
      }
      const double d = track.distance_to_paint_m(g.x(), g.y());
      const std::uint8_t* p = rgb.ptr<std::uint8_t>(v) + 3 * u;
      const std::uint32_t m = vision::classify_rgb(table, p[0], p[1], p[2]);
      if (d < half_m - 0.005) {  // inside the tape, clear of its blended edge
        ++line_px;
        line_hit += (m & vision::grow_bit(0)) != 0 ? 1 : 0;
      } else if (d > half_m + 0.02) {
        ++floor_px;
        floor_as_line += (m & vision::grow_bit(0)) != 0 ? 1 : 0;
        floor_hit += (m & vision::grow_bit(1)) != 0 ? 1 : 0;
      }
    }
  }
  EXPECT_GT(line_px, 1000);
  return {static_cast<double>(line_hit) / static_cast<double>(line_px),
          static_cast<double>(floor_as_line) / static_cast<double>(floor_px),
          static_cast<double>(floor_hit) / static_cast<double>(floor_px)};
}

// The standing robot's head camera at (x, y) heading `heading_rad`, about as the marathon has
// it (pitched 35 deg down unless told).
vision::CameraPose head_at(double x_m, double y_m, double heading_rad,
                           float pitch_down_rad = 0.61f) {
  return vision::make_camera_pose(static_cast<float>(x_m), static_cast<float>(y_m), 0.405f,
                                  static_cast<float>(heading_rad), pitch_down_rad, 0.0f);
}

// Three frames at `pose`, as the marathon calibrates from the standing robot's first frames.
std::vector<host::CalibrationFrame> frames_at(const FloorRenderer& renderer,
                                              const vision::CameraIntrinsics& in,
                                              const vision::CameraPose& pose) {
  std::vector<host::CalibrationFrame> frames;
  for (std::uint64_t k = 0; k < 3; ++k) {
    cv::Mat rgb;
    renderer.render(in, pose, rgb, k);
    frames.push_back({rgb, "frame " + std::to_string(k)});
  }
  return frames;
}

RenderOptions lit(std::uint64_t light_seed) {
  RenderOptions options;
  options.light_seed = light_seed;
  return options;
}

// A course of data/tracks under one light, its colours calibrated from the standing robot's
// frames at the start (the shipped configuration as the base).
struct CalibratedCourse {
  CalibratedCourse(const std::string& track_file, std::uint64_t light_seed)
      : track(Track::from_file(kTracks + track_file)),
        renderer(track, lit(light_seed)),
        result(host::auto_calibrate(frames_at(renderer, in, head_at(0.0, 0.0, 0.0)),
                                    host::load_color_config(kShipped))) {}
  const vision::CameraIntrinsics in = head_camera_intrinsics(320, 240);
  const Track track;
  const FloorRenderer renderer;
  const host::AutoCalibration result;
};

// The marker of `colors` seen from 0.5 m before `marker`.
vision::MarkerResult marker_ahead(const FloorRenderer& renderer, const vision::CameraIntrinsics& in,
                                  const host::ColorConfigFile& colors, const Marker& marker) {
  const double h = marker.pose.heading_rad;
  cv::Mat rgb;
  renderer.render(
      in, head_at(marker.pose.x_m - 0.5 * std::cos(h), marker.pose.y_m - 0.5 * std::sin(h), h), rgb,
      30);
  const vision::ImageView view{rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step[0]),
                               vision::PixelFormat::kRgb24};
  return host::find_marker(colors, view, "auto", "the view of the marker");
}

TEST(AutoColors, RenderedCoursesOfOtherColoursAreCalibrated) {
  const host::ColorConfigFile shipped = host::load_color_config(kShipped);
  const vision::CameraIntrinsics in = head_camera_intrinsics(320, 240);
  const vision::CameraPose pose = head_at(0.0, 0.0, 0.0);
  for (const char* scheme : kSchemes) {
    const Track track = Track::from_file(kTracks + scheme);
    for (const std::uint64_t light : {0u, 1u, 2u}) {
      SCOPED_TRACE(std::string(scheme) + " light " + std::to_string(light));
      const FloorRenderer renderer(track, lit(light));
      const host::AutoCalibration result =
          host::auto_calibrate(frames_at(renderer, in, pose), shipped);
      // A later frame of the same light: the classes hold beyond the frames they came from.
      cv::Mat later;
      renderer.render(in, pose, later, 10);
      const Shares s = classify_against_truth(track, result.colors, later, in, pose);
      EXPECT_GE(s.line_on_line, 0.9);
      EXPECT_LE(s.line_on_floor, 0.005);
      // Floor under a shadow band darker than the grow box's reach (two bands make 0.3 of the
      // light), or as dark as the marker's black seeds (green carpet in shadow), is left out of
      // the floor class, which the line's perception does not use.
      EXPECT_GE(s.floor_on_floor, 0.75);
      // The shipped red-line colours do not see these lines: the calibration is what does.
      const Shares red = classify_against_truth(track, shipped, later, in, pose);
      EXPECT_LT(red.line_on_line, 0.5);
    }
  }
}

// The line's largest accepted blob through the core's seed fill, in pixels (0: none).
std::uint32_t line_blob_px(const host::ColorConfigFile& colors, const cv::Mat& rgb) {
  vision::ColorTable table;
  EXPECT_EQ(vision::build_color_table(colors.config, table), Status::kOk);
  const vision::ImageView view{rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step[0]),
                               vision::PixelFormat::kRgb24};
  auto work = std::make_unique<vision::SeedFillWork>();
  auto blobs = std::make_unique<vision::BlobList>();
  EXPECT_EQ(vision::seed_fill(table, colors.config, view, *work, *blobs), Status::kOk);
  std::uint32_t best = 0;
  for (std::size_t k = 0; k < blobs->count; ++k) {
    const vision::Blob& b = blobs->blobs[k];
    if (b.color == 0 && b.accepted) best = std::max(best, b.n_high);
  }
  return best;
}

// Calibrated at the start, the line is seen all along the course: in its shadows and
// gradients, and where the start's frames lose it out of a side.
TEST(AutoColors, TheLineCalibratedAtTheStartIsSeenAllAroundTheCourse) {
  const host::ColorConfigFile shipped = host::load_color_config(kShipped);
  const vision::CameraIntrinsics in = head_camera_intrinsics(320, 240);
  constexpr int kPoses = 8;
  for (const char* scheme : kSchemes) {
    const Track track = Track::from_file(kTracks + scheme);
    // Light 9 lays a shadow's edge along the line at the bottom of this camera's start view,
    // where the trace cannot tell the two apart (the marathon's standing camera sees past it).
    for (std::uint64_t light = 0; light < 9; ++light) {
      SCOPED_TRACE(std::string(scheme) + " light " + std::to_string(light));
      const FloorRenderer renderer(track, lit(light));
      const auto camera_at = [&](double s_m) {
        const Pose2 p = track.pose_at(s_m);
        return head_at(p.x_m, p.y_m, p.heading_rad);
      };
      const host::AutoCalibration result =
          host::auto_calibrate(frames_at(renderer, in, camera_at(0.0)), shipped);
      for (const auto& frame : result.report["frames"]) {
        EXPECT_GT(frame["line_blob_px"].get<int>(), 0) << frame["image"];
      }
      int seen = 0;
      for (int k = 0; k < kPoses; ++k) {
        cv::Mat rgb;
        renderer.render(in, camera_at(track.length_m() * k / kPoses), rgb,
                        static_cast<std::uint64_t>(20 + k));
        seen += line_blob_px(result.colors, rgb) > 500 ? 1 : 0;
      }
      EXPECT_EQ(seen, kPoses);
    }
  }
}

// Under light 7's colour cast, the white tape on the first arc is more saturated than at the
// start: the seed box reaches for it, so the blob holds its share of seeds (the lambda table).
TEST(AutoColors, TheLineOnTheArcKeepsItsSeedsUnderAnotherCast) {
  const CalibratedCourse course("hurocup-white-green.yaml", 7);
  cv::Mat rgb;  // on the arc at s 5.9, heading 60 deg, the head pitched 50 deg down
  course.renderer.render(course.in, head_at(5.60, 0.75, 1.047, 0.873f), rgb, 30);
  EXPECT_GT(line_blob_px(course.result.colors, rgb), 3000u);
}

// With no marker in the start's frames, the marker's colours are the base's, and the floor
// calibrated under a dim light stops above its black: the square is still found.
TEST(AutoColors, TheFloorLeavesTheMarkersBlackToTheMarker) {
  // Light 3 is dim: the grey floor's shadows reach the black square's intensity.
  const CalibratedCourse course("hurocup-yellow-grey.yaml", 3);
  const host::AutoCalibration& result = course.result;
  ASSERT_EQ(result.colors.names[2], "marker_dark");
  EXPECT_EQ(result.report["colors"]["marker_dark"]["source"], "base");
  EXPECT_GT(result.colors.config.colors[1].grow.i_min, result.colors.config.colors[2].seed.i_max);
  const vision::MarkerResult found =
      marker_ahead(course.renderer, course.in, result.colors, course.track.markers()[0]);
  EXPECT_TRUE(found.found);
  EXPECT_EQ(found.direction, vision::MarkerDirection::kForward);
}

// Unseen at the start, the markers' colours are the base's, fitted to the start's light: under
// a dim, tinted light the green carpet keeps out of the black's boxes, and the white square's
// tint, in the light part's, so that both kinds of marker are found.
TEST(AutoColors, UnseenMarkersAreFoundUnderTheStartsLight) {
  const CalibratedCourse course("hurocup-white-green.yaml", 9);
  EXPECT_EQ(course.result.report["colors"]["marker_light"]["source"], "base");
  for (const Marker& marker : course.track.markers()) {
    const vision::MarkerResult found =
        marker_ahead(course.renderer, course.in, course.result.colors, marker);
    EXPECT_TRUE(found.found) << marker.pose.x_m << " " << marker.pose.y_m;
    EXPECT_EQ(found.direction, marker.direction) << marker.pose.x_m << " " << marker.pose.y_m;
  }
}

TEST(AutoColors, MarathonWalksABlueOnBeigeCourseOnItsOwnColours) {
  MarathonOptions o = shipped_marathon_options(kTracks + "circle-blue-beige.yaml");
  o.out_dir = ::testing::TempDir() + "auto_colors_test";
  o.light_seed = 1;
  o.max_seconds = 12.0;
  o.auto_colors = true;
  const MarathonResult r = run_marathon(o);
  EXPECT_EQ(r.falls, 0);
  EXPECT_EQ(r.lost_cycles, 0);
  EXPECT_GT(r.distance_m, 0.8);
  EXPECT_LT(r.max_deviation_m, 0.25);
  ASSERT_TRUE(r.auto_colors.is_object());
  EXPECT_EQ(r.auto_colors["colors"]["line"]["kind"], "chromatic");
  EXPECT_EQ(host::load_color_config(o.out_dir + "/auto_colors.yaml").names[0], "line");
}

}  // namespace
}  // namespace stride::sim
