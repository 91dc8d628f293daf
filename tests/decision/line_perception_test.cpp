// Camera frame -> line cue, on floors drawn in the test from a known camera pose and line.
#include "stride/decision/line_perception.h"
#include "stride/math/se2.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core_errors.h"

namespace stride::decision {
namespace {

using math::kPi;
constexpr int kWidth = 160, kHeight = 120;
constexpr std::array<std::uint8_t, 3> kBlack{20, 20, 20}, kRed{200, 30, 35};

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

// Paints the floor's box [x0, x1] x [y0, y1] (m, ahead and left) in `color` over `rgb`.
void paint_box(std::vector<std::uint8_t>& rgb, const vision::CameraIntrinsics& in,
               const vision::CameraPose& pose, float x0_m, float x1_m, float y0_m, float y1_m,
               const std::array<std::uint8_t, 3>& color) {
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWidth; ++u) {
      Eigen::Vector2f g;
      if (!vision::pixel_to_ground(in, pose, static_cast<float>(u), static_cast<float>(v), g) ||
          g.x() < x0_m || g.x() > x1_m || g.y() < y0_m || g.y() > y1_m) {
        continue;
      }
      std::copy(color.begin(), color.end(), &rgb[static_cast<std::size_t>((v * kWidth + u) * 3)]);
    }
  }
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

// Tape of the arrow's colour (white tape, a white arrow): a piece of the line's colour inside a
// marker's dark square is the arrow; beside dark, or over a dark floor (a blob wider than half
// the view), a line is a line.
TEST_F(LinePerceptionTest, AnArrowOfTheLinesColourInADarkSquareIsNotTheLine) {
  colors_.color_count = 3;
  colors_.colors[1].kind = vision::ColorKind::kAchromatic;  // the black square
  colors_.colors[1].seed = {0, 255, 0, 255, 0, 40};
  colors_.colors[1].grow = {0, 255, 0, 255, 0, 50};
  colors_.colors[2].kind = vision::ColorKind::kAchromatic;  // a white arrow, absent here
  colors_.colors[2].seed = {0, 255, 0, 20, 230, 255};
  colors_.colors[2].grow = {0, 255, 0, 30, 220, 255};
  ASSERT_EQ(vision::build_color_table(colors_, table_), Status::kOk);
  config_.detect_markers = true;
  config_.marker_dark_color = 1;
  config_.marker_light_color = 2;
  // The piece of the line's colour, 12 x 6 cm, over `rgb`, in a 20 cm square when told.
  const auto with_piece = [this](std::vector<std::uint8_t> rgb, bool square) {
    if (square)
      paint_box(rgb, config_.intrinsics, config_.camera, 0.40f, 0.60f, -0.1f, 0.1f, kBlack);
    paint_box(rgb, config_.intrinsics, config_.camera, 0.44f, 0.56f, -0.03f, 0.03f, kRed);
    return rgb;
  };
  const std::vector<std::uint8_t> bare =
      draw_floor(config_.intrinsics, config_.camera, 0.0f, 0.0f, false);
  Perception p;
  ASSERT_EQ(perceive(with_piece(bare, false), p), Status::kOk);
  EXPECT_TRUE(p.line.found) << "on the floor, the piece is a line's";
  ASSERT_EQ(perceive(with_piece(bare, true), p), Status::kOk);
  EXPECT_FALSE(p.line.found) << "in the square, it is the arrow";
  ASSERT_EQ(
      perceive(with_piece(draw_floor(config_.intrinsics, config_.camera, 0.25f, 0.0f), true), p),
      Status::kOk);
  ASSERT_TRUE(p.line.found) << "the line beside the marker";
  EXPECT_NEAR(p.line.offset_m, 0.25f, 0.02f);
  // Within its box, a piece with floor on one side is beside the dark, not in it (the old
  // line's end beside a square): a dark region open on the piece's left.
  std::vector<std::uint8_t> open_left = bare;
  paint_box(open_left, config_.intrinsics, config_.camera, 0.40f, 0.60f, -0.1f, -0.03f, kBlack);
  paint_box(open_left, config_.intrinsics, config_.camera, 0.40f, 0.44f, -0.1f, 0.1f, kBlack);
  paint_box(open_left, config_.intrinsics, config_.camera, 0.56f, 0.60f, -0.1f, 0.1f, kBlack);
  ASSERT_EQ(perceive(with_piece(open_left, false), p), Status::kOk);
  EXPECT_TRUE(p.line.found) << "beside the dark";
  std::vector<std::uint8_t> dark_floor = draw_floor(config_.intrinsics, config_.camera, 0.0f, 0.0f);
  for (std::size_t k = 0; k < dark_floor.size(); k += 3) {
    if (dark_floor[k] == 150) std::copy(kBlack.begin(), kBlack.end(), &dark_floor[k]);
  }
  ASSERT_EQ(perceive(dark_floor, p), Status::kOk);
  EXPECT_TRUE(p.line.found) << "over a dark floor";
  EXPECT_NEAR(p.line.offset_m, 0.0f, 0.02f);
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
