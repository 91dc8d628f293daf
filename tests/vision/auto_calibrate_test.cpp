// Colours calibrated on the spot (host/auto_calibrate.h) on the real FIRA marathon frames: the
// line they find is the one the hand-tuned data/colors/marathon.yaml finds, the marker still
// reads, and frames without a line or too large for the core are refused.
#include <gtest/gtest.h>

#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "stride/host/auto_calibrate.h"
#include "stride/host/color_config.h"
#include "stride/host/error.h"
#include "stride/host/image_io.h"
#include "stride/host/marker_finder.h"
#include "stride/vision/line_extractor.h"
#include "stride/vision/marker_detector.h"
#include "stride/vision/seed_fill.h"

namespace {

namespace sv = stride::vision;
using stride::host::CalibrationFrame;
using stride::host::ColorConfigFile;

const std::string kImages = STRIDE_TEST_DATA_DIR "/images/";
const std::string kShipped = STRIDE_SOURCE_DIR "/data/colors/marathon.yaml";

CalibrationFrame frame(const std::string& name) {
  return {stride::host::load_image_rgb(kImages + name), name};
}

std::vector<CalibrationFrame> real_frames() {
  return {frame("fira-marathon_image0.png"), frame("fira-marathon_image560.png"),
          frame("fira-marathon_image740.png"), frame("fira-marathon_image900.png")};
}

sv::ImageView view_of(const cv::Mat& rgb) {
  return {rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step[0]), sv::PixelFormat::kRgb24};
}

// What a configuration makes of a frame's line: its class mask and the line extracted from the
// largest accepted blob of it.
struct LineSeen {
  std::vector<std::uint8_t> mask;
  std::uint32_t blob_px = 0;
  sv::LineResult line;
};

LineSeen see_line(const ColorConfigFile& colors, const cv::Mat& rgb) {
  const std::size_t index = colors.index_of("line", "test");
  sv::ColorTable table;
  EXPECT_EQ(sv::build_color_table(colors.config, table), stride::Status::kOk);
  LineSeen seen;
  seen.mask.resize(rgb.total());
  std::vector<std::uint32_t> row(static_cast<std::size_t>(rgb.cols));
  for (int y = 0; y < rgb.rows; ++y) {
    sv::classify_row(table, view_of(rgb), y, row.data());
    for (int x = 0; x < rgb.cols; ++x) {
      seen.mask[static_cast<std::size_t>(y * rgb.cols + x)] =
          (row[static_cast<std::size_t>(x)] & sv::grow_bit(index)) != 0 ? 1 : 0;
    }
  }
  auto work = std::make_unique<sv::SeedFillWork>();
  auto blobs = std::make_unique<sv::BlobList>();
  EXPECT_EQ(sv::seed_fill(table, colors.config, view_of(rgb), *work, *blobs), stride::Status::kOk);
  const sv::Blob* best = nullptr;
  for (std::size_t k = 0; k < blobs->count; ++k) {
    const sv::Blob& b = blobs->blobs[k];
    if (b.color == index && b.accepted && (best == nullptr || b.n_high > best->n_high)) best = &b;
  }
  if (best == nullptr) return seen;
  seen.blob_px = best->n_high;
  const sv::MaskView mask{seen.mask.data(), rgb.cols, rgb.rows, rgb.cols};
  EXPECT_EQ(sv::extract_line(mask, *best, sv::LineParams{}, sv::LineCamera{}, seen.line),
            stride::Status::kOk);
  return seen;
}

double iou(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  long both = 0, either = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    both += a[k] != 0 && b[k] != 0 ? 1 : 0;
    either += a[k] != 0 || b[k] != 0 ? 1 : 0;
  }
  return either > 0 ? static_cast<double>(both) / static_cast<double>(either) : 1.0;
}

TEST(AutoCalibrate, FindsTheLineTheShippedColoursFindOnTheRealFrames) {
  const ColorConfigFile shipped = stride::host::load_color_config(kShipped);
  const auto frames = real_frames();
  const stride::host::AutoCalibration result = stride::host::auto_calibrate(frames, shipped);
  EXPECT_EQ(result.colors.names,
            (std::vector<std::string>{"line", "floor", "marker_dark", "marker_light"}));
  // The red line's hue wraps through 0, as the shipped one does.
  const sv::ColorSpec& line = result.colors.config.colors[0];
  EXPECT_EQ(line.kind, sv::ColorKind::kChromatic);
  EXPECT_GT(line.grow.h_min, line.grow.h_max);
  ASSERT_EQ(result.report["frames"].size(), 4u);
  for (const CalibrationFrame& f : frames) {
    SCOPED_TRACE(f.name);
    const LineSeen mine = see_line(result.colors, f.rgb);
    const LineSeen theirs = see_line(shipped, f.rgb);
    EXPECT_EQ(mine.line.found, theirs.line.found);
    if (!theirs.line.found) {
      // image740 is a gap: neither sees a line.
      EXPECT_EQ(f.name, "fira-marathon_image740.png");
      continue;
    }
    EXPECT_GE(iou(mine.mask, theirs.mask), 0.8);
    ASSERT_TRUE(mine.line.found);
    for (const auto& [a, b] : {std::pair{mine.line.near_fit, theirs.line.near_fit},
                               std::pair{mine.line.far_fit, theirs.line.far_fit}}) {
      // The same centre line within a few pixels at the fits' middle row, the same slope.
      const float v = 0.5f * (b.v_min_px + b.v_max_px);
      EXPECT_NEAR(a.u0_px + a.du_dv * v, b.u0_px + b.du_dv * v, 4.0f);
      EXPECT_NEAR(a.du_dv, b.du_dv, 0.05f);
    }
  }
  // image560's marker is seen at the line's end and reads as the shipped colours read it.
  EXPECT_TRUE(result.report["frames"][1]["marker"]);
  EXPECT_EQ(result.report["colors"]["marker_dark"]["source"], "frames");
  const sv::MarkerResult marker =
      stride::host::find_marker(result.colors, view_of(frames[1].rgb), "auto", "image");
  EXPECT_TRUE(marker.found);
  EXPECT_EQ(marker.direction, sv::MarkerDirection::kRight);
}

TEST(AutoCalibrate, WithoutAMarkerInViewFitsTheBaseMarkerColoursToTheLight) {
  const ColorConfigFile shipped = stride::host::load_color_config(kShipped);
  const auto result = stride::host::auto_calibrate({frame("fira-marathon_image0.png")}, shipped);
  ASSERT_EQ(result.colors.names.size(), 4u);
  EXPECT_EQ(result.report["colors"]["marker_light"]["source"], "base");
  // Fitted to the frame's light, the light part's boxes hold the base's; the marker of image560
  // is found with them.
  const sv::ColorSpec &light = result.colors.config.colors[3],
                      &base_light = shipped.config.colors[3];
  EXPECT_LE(light.seed.i_min, base_light.seed.i_min);
  EXPECT_GE(light.seed.s_max, base_light.seed.s_max);
  EXPECT_LE(light.grow.i_min, base_light.grow.i_min);
  EXPECT_GE(light.grow.s_max, base_light.grow.s_max);
  EXPECT_LE(result.colors.config.colors[2].grow.i_max, shipped.config.colors[2].grow.i_max);
  const sv::MarkerResult marker = stride::host::find_marker(
      result.colors, view_of(frame("fira-marathon_image560.png").rgb), "auto", "image560");
  EXPECT_TRUE(marker.found);
  EXPECT_EQ(marker.direction, sv::MarkerDirection::kRight);
  // The written configuration loads back as the same colours.
  const ColorConfigFile back = stride::host::parse_color_config(
      stride::host::color_config_yaml(result.colors, "test\nframes"), "written");
  EXPECT_EQ(back.names, result.colors.names);
  EXPECT_EQ(back.config.colors[0].grow.h_min, result.colors.config.colors[0].grow.h_min);
  EXPECT_EQ(back.config.lambda_rows, shipped.config.lambda_rows);
}

// A line that runs up from the bottom and bends out through a side: the trace stops at the bend,
// and the line beyond it is still the line's colour, not one the line's boxes keep out.
TEST(AutoCalibrate, ALineBentOutThroughASideIsOneColour) {
  cv::Mat rgb(240, 320, CV_8UC3, cv::Scalar(128, 128, 128));
  const cv::Scalar yellow(220, 185, 30);
  cv::rectangle(rgb, cv::Point(145, 110), cv::Point(175, 239), yellow, cv::FILLED);
  cv::rectangle(rgb, cv::Point(0, 80), cv::Point(175, 110), yellow, cv::FILLED);
  cv::Mat noise(rgb.size(), CV_8UC3);
  cv::randn(noise, cv::Scalar::all(0), cv::Scalar::all(6));
  cv::Mat noisy;
  cv::add(rgb, noise, noisy, cv::noArray(), CV_8UC3);
  cv::subtract(noisy, cv::Scalar::all(3), noisy);
  const ColorConfigFile shipped = stride::host::load_color_config(kShipped);
  const auto result = stride::host::auto_calibrate({{noisy, "bend.png"}}, shipped);
  const auto& report = result.report["frames"][0];
  EXPECT_LT(report["line_rows"][0].get<int>(), 120) << "the trace runs up to the bend";
  EXPECT_GT(report["line_blob_px"].get<int>(), 5000) << report;
}

TEST(AutoCalibrate, RefusesFramesWithoutALineOrTooLarge) {
  const ColorConfigFile shipped = stride::host::load_color_config(kShipped);
  try {
    (void)stride::host::auto_calibrate({frame("fira-marathon_image740.png")}, shipped);
    FAIL() << "a gap frame calibrated";
  } catch (const stride::host::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no line"), std::string::npos) << e.what();
  }
  // Colours the core's seed fill finds no line with (every blob under the base's min_blob).
  ColorConfigFile no_blobs = shipped;
  no_blobs.config.min_blob = 200000;
  try {
    (void)stride::host::auto_calibrate({frame("fira-marathon_image0.png")}, no_blobs);
    FAIL() << "a calibration without a line blob was accepted";
  } catch (const stride::host::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no line blob in the frame"), std::string::npos)
        << e.what();
  }
  const CalibrationFrame big{cv::Mat(600, 800, CV_8UC3, cv::Scalar(120, 120, 120)), "big.png"};
  EXPECT_THROW((void)stride::host::auto_calibrate({big}, shipped), stride::host::Error);
  EXPECT_THROW((void)stride::host::auto_calibrate({}, shipped), stride::host::Error);
}

}  // namespace
