// Camera frame -> line cue, on floors drawn in the test from a known camera pose and line.
#include "stride/decision/line_perception.h"
#include "stride/math/se2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core_errors.h"

namespace stride::decision {
namespace {

using math::kPi;
constexpr int kWidth = 160, kHeight = 120;

vision::CameraIntrinsics small_camera() {
  vision::CameraIntrinsics in;
  in.width_px = kWidth;
  in.height_px = kHeight;
  in.fx_px = in.fy_px = 140.0f;
  in.cx_px = 79.5f;
  in.cy_px = 59.5f;
  return in;
}

// A grey floor with a 4 cm red line y = offset + tan(heading) x, seen from `pose`.
std::vector<std::uint8_t> draw_floor(const vision::CameraIntrinsics& in,
                                     const vision::CameraPose& pose, float offset_m,
                                     float heading_rad, bool with_line = true, float end_x_m = 1e9f,
                                     float start_x_m = -1e9f) {
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(kWidth * kHeight * 3), 0);
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWidth; ++u) {
      std::uint8_t* px = &rgb[static_cast<std::size_t>((v * kWidth + u) * 3)];
      Eigen::Vector2f g;
      if (!vision::pixel_to_ground(in, pose, static_cast<float>(u), static_cast<float>(v), g)) {
        px[0] = px[1] = px[2] = 90;  // sky
        continue;
      }
      const float dist =
          std::fabs((g.y() - offset_m) * std::cos(heading_rad) - g.x() * std::sin(heading_rad));
      const bool on_line = with_line && dist < 0.02f && g.x() < end_x_m && g.x() > start_x_m;
      px[0] = on_line ? 200 : 150;
      px[1] = on_line ? 30 : 150;
      px[2] = on_line ? 35 : 145;
    }
  }
  return rgb;
}

vision::ColorConfig red_line_colors() {
  vision::ColorConfig cfg;
  cfg.color_count = 1;
  vision::ColorSpec& red = cfg.colors[0];
  red.seed = {245, 5, 120, 255, 40, 255};
  red.grow = {235, 12, 80, 255, 30, 255};
  vision::set_paper_lambda_table(cfg);
  return cfg;
}

class LinePerceptionTest : public test::CoreTest {
 protected:
  void SetUp() override {
    test::CoreTest::SetUp();
    colors_ = red_line_colors();
    ASSERT_EQ(vision::build_color_table(colors_, table_), Status::kOk);
    config_.table = &table_;
    config_.colors = &colors_;
    config_.intrinsics = small_camera();
    config_.camera = vision::make_camera_pose(0.0f, 0.0f, 0.40f, 0.0f, 35.0f * kPi / 180.0f, 0.0f);
  }
  Status perceive(const std::vector<std::uint8_t>& rgb, Perception& out, int width = kWidth) {
    const vision::ImageView view{rgb.data(), width, kHeight, width * 3,
                                 vision::PixelFormat::kRgb24};
    return perceive_line(config_, view, work_, out);
  }
  vision::ColorConfig colors_;
  vision::ColorTable table_;
  PerceptionConfig config_;
  static PerceptionWork work_;
};
PerceptionWork LinePerceptionTest::work_;

TEST_F(LinePerceptionTest, RecoversOffsetAndHeadingOfAKnownLine) {
  for (const float offset : {-0.08f, 0.0f, 0.06f}) {
    for (const float heading_deg : {-12.0f, 0.0f, 8.0f}) {
      const float heading = heading_deg * kPi / 180.0f;
      Perception p;
      ASSERT_EQ(perceive(draw_floor(config_.intrinsics, config_.camera, offset, heading), p),
                Status::kOk);
      ASSERT_TRUE(p.line.found) << offset << " " << heading_deg;
      EXPECT_NEAR(p.line.offset_m, offset, 0.02f) << offset << " " << heading_deg;
      EXPECT_NEAR(p.line.heading_rad, heading, 3.0f * kPi / 180.0f) << offset << " " << heading_deg;
      EXPECT_NEAR(p.line.curve_rad, 0.0f, 4.0f * kPi / 180.0f) << "a straight line has no bend";
    }
  }
}

// The camera here sees the floor from about 0.25 to 1.9 m ahead.
TEST_F(LinePerceptionTest, TellsALineThatRunsOutOfViewFromOneThatEndsInIt) {
  Perception p;
  ASSERT_EQ(perceive(draw_floor(config_.intrinsics, config_.camera, 0.0f, 0.0f), p), Status::kOk);
  ASSERT_TRUE(p.line.found);
  EXPECT_TRUE(p.line.runs_out_of_view) << "through the top edge";
  EXPECT_FALSE(p.line.short_piece) << "seen across the view";
  ASSERT_EQ(perceive(draw_floor(config_.intrinsics, config_.camera, -0.1f, 0.8f), p), Status::kOk);
  ASSERT_TRUE(p.line.found);
  EXPECT_TRUE(p.line.runs_out_of_view) << "through the left edge";
  for (const float end : {0.7f, 1.0f}) {
    ASSERT_EQ(perceive(draw_floor(config_.intrinsics, config_.camera, 0.0f, 0.0f, true, end), p),
              Status::kOk);
    ASSERT_TRUE(p.line.found) << end;
    EXPECT_FALSE(p.line.runs_out_of_view) << end;
    EXPECT_NEAR(p.line.end_m, end, 0.05f) << end;
  }
}

// A line's end some 8 cm into the view: the far fit takes in the end's cut, and the two fits lie
// closer than min_bend_span_m, so no bend is read off the piece; its heading still is.
TEST_F(LinePerceptionTest, AShortPieceOfLineShowsNoBend) {
  for (const float heading_deg : {-10.0f, 10.0f}) {
    const float heading = heading_deg * kPi / 180.0f;
    Perception p;
    ASSERT_EQ(
        perceive(draw_floor(config_.intrinsics, config_.camera, 0.0f, heading, true, 0.33f), p),
        Status::kOk);
    ASSERT_TRUE(p.line.found) << heading_deg;
    EXPECT_FALSE(p.line.runs_out_of_view) << heading_deg;
    EXPECT_EQ(p.line.curve_rad, 0.0f) << heading_deg;
    EXPECT_EQ(p.line.curvature_per_m, 0.0f) << heading_deg;
    EXPECT_TRUE(p.line.short_piece) << heading_deg;
    EXPECT_GT(p.line.near_m, 0.25f) << "inside the view, " << heading_deg;
    EXPECT_LT(p.line.near_m, 0.33f) << "before the end, " << heading_deg;
    EXPECT_NEAR(p.line.heading_rad, heading, 3.0f * kPi / 180.0f) << heading_deg;
  }
}

// The new line's start across a gap, at the view's far edge: a short piece, seen about where it
// starts. A piece as short that leaves through a side is a bend taken out of view, and holds.
TEST_F(LinePerceptionTest, ALinesStartAtTheViewsFarEdgeIsAShortPiece) {
  config_.params.min_bend_span_m = 0.3f;  // this camera sees 0.25-1.9 m ahead
  for (const float heading_deg : {-15.0f, 15.0f}) {
    const float heading = heading_deg * kPi / 180.0f;
    Perception p;
    ASSERT_EQ(
        perceive(draw_floor(config_.intrinsics, config_.camera, 0.0f, heading, true, 1e9f, 1.5f),
                 p),
        Status::kOk);
    ASSERT_TRUE(p.line.found) << heading_deg;
    EXPECT_TRUE(p.line.runs_out_of_view) << heading_deg;
    EXPECT_TRUE(p.line.short_piece) << heading_deg;
    EXPECT_GT(p.line.near_m, 1.5f) << heading_deg;
    EXPECT_LT(p.line.near_m, 1.9f) << heading_deg;
  }
  // Fits within 1 m of each other all count as short here: the line through the top edge is,
  // the one through the left edge is not.
  config_.params.min_bend_span_m = 1.0f;
  Perception p;
  ASSERT_EQ(perceive(draw_floor(config_.intrinsics, config_.camera, 0.0f, 0.0f), p), Status::kOk);
  ASSERT_TRUE(p.line.found);
  EXPECT_TRUE(p.line.short_piece) << "through the top edge";
  ASSERT_EQ(perceive(draw_floor(config_.intrinsics, config_.camera, -0.1f, 0.8f), p), Status::kOk);
  ASSERT_TRUE(p.line.found);
  ASSERT_TRUE(p.line.runs_out_of_view);
  EXPECT_FALSE(p.line.short_piece) << "through the left edge";
}

TEST_F(LinePerceptionTest, AFloorWithoutTheLineIsNotFound) {
  Perception p;
  ASSERT_EQ(perceive(draw_floor(config_.intrinsics, config_.camera, 0.0f, 0.0f, false), p),
            Status::kOk);
  EXPECT_FALSE(p.line.found);
  EXPECT_EQ(p.line_blob, -1);
}

TEST_F(LinePerceptionTest, AFrameOfTheWrongSizeIsRefusedAndLeavesTheOutputAlone) {
  Perception p;
  p.line.offset_m = 7.0f;
  const std::vector<std::uint8_t> rgb(static_cast<std::size_t>(100 * kHeight * 3), 0);
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(perceive(rgb, p, 100), Status::kInvalidArgument);
  EXPECT_EQ(p.line.offset_m, 7.0f);
}

TEST_F(LinePerceptionTest, AMissingColourTableIsAConfigError) {
  config_.table = nullptr;
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(validate(config_), Status::kInvalidArgument);
}

}  // namespace
}  // namespace stride::decision
