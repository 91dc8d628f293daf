// Line extraction on masks rendered from a known camera pose over a known line on the floor:
// d within 2 cm and heading within 3 deg at about 1 m range; alpha shows a curve.
#include "stride/vision/line_extractor.h"
#include "stride/math/se2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "core_errors.h"
#include "floor_render.h"

namespace stride::vision {
namespace {

constexpr float kDeg = math::kPi / 180.0f;

// The pro5000 model (data/cameras/pro5000.yaml) scaled to 320x240, nominal mount.
CameraIntrinsics intrinsics() {
  CameraIntrinsics k;
  k.width_px = 320;
  k.height_px = 240;
  k.fx_px = k.fy_px = 686.2f / 2.0f;
  k.cx_px = 159.5f;
  k.cy_px = 119.5f;
  return k;
}

class LineExtractorTest : public test::CoreTest {
 protected:
  // Renders, segments (seed = grow = the line) and extracts; `hole_percent` of the line's
  // pixels are then dropped from the mask the extraction reads (a speckled grow mask).
  LineResult run(const test::FloorLine& line, float pitch_deg = 35.0f, bool with_camera = true,
                 unsigned hole_percent = 0) {
    const CameraIntrinsics k = intrinsics();
    const CameraPose pose = make_camera_pose(0.0f, 0.0f, 0.40f, 0.0f, pitch_deg * kDeg, 0.0f);
    auto mask = test::render_line(k, pose, line);
    std::vector<std::uint32_t> masks(mask.size());
    for (std::size_t n = 0; n < mask.size(); ++n)
      masks[n] = mask[n] ? (grow_bit(0) | seed_bit(0)) : 0u;
    ColorConfig cfg;
    set_paper_lambda_table(cfg);
    cfg.color_count = 1;
    EXPECT_EQ(
        seed_fill_masks(cfg, masks.data(), k.width_px, k.height_px, k.width_px, *work_, *blobs_),
        Status::kOk);
    std::mt19937 holes(7);
    for (auto& px : mask) {
      if (px && holes() % 100 < hole_percent) px = 0;
    }
    LineResult r;
    if (blobs_->count == 0) return r;
    const Blob* best = &blobs_->blobs[0];
    for (std::size_t n = 1; n < blobs_->count; ++n) {
      if (blobs_->blobs[n].n_high > best->n_high) best = &blobs_->blobs[n];
    }
    const MaskView view{mask.data(), k.width_px, k.height_px, k.width_px};
    const LineCamera cam = with_camera ? LineCamera{&k, &pose} : LineCamera{};
    EXPECT_EQ(extract_line(view, *best, LineParams{}, cam, r), Status::kOk);
    return r;
  }
  std::unique_ptr<SeedFillWork> work_ = std::make_unique<SeedFillWork>();
  std::unique_ptr<BlobList> blobs_ = std::make_unique<BlobList>();
};

TEST_F(LineExtractorTest, OffsetAndHeadingOfStraightLines) {
  // (offset m, heading deg) pairs that keep the line in view from 0.3 to 1.4 m.
  const float cases[][2] = {{0.0f, 0.0f},   {0.1f, 0.0f},    {-0.15f, 0.0f}, {0.12f, 10.0f},
                            {-0.18f, 6.0f}, {0.25f, -20.0f}, {0.0f, -20.0f}, {-0.1f, -10.0f},
                            {0.05f, 15.0f}, {-0.2f, 18.0f}};
  for (const auto& c : cases) {
    const float d = c[0], h = c[1];
    {
      test::FloorLine line;
      line.offset_m = d;
      line.heading_rad = h * kDeg;
      const LineResult r = run(line);
      ASSERT_TRUE(r.found) << d << " " << h;
      ASSERT_TRUE(r.on_ground);
      EXPECT_NEAR(r.d_m, d, 0.02f) << "heading " << h;
      EXPECT_NEAR(r.heading_deg, h, 3.0f) << "offset " << d;
      EXPECT_NEAR(r.alpha_deg, 0.0f, 3.0f) << d << " " << h;
    }
  }
}

// A third of the pixels of a short piece of line (its end 0.4 m ahead, the view's bottom at
// 0.3 m) missing at random: each row's run goes on across the holes, so its centre stays the
// tape's, and the few rows still give the piece's offset and heading.
TEST_F(LineExtractorTest, ASpeckledMaskGivesTheSameLine) {
  const float cases[][2] = {{0.0f, 0.0f}, {0.05f, 10.0f}, {-0.05f, -10.0f}, {0.02f, -20.0f}};
  for (const auto& c : cases) {
    test::FloorLine line;
    line.offset_m = c[0];
    line.heading_rad = c[1] * kDeg;
    line.end_at_m = 0.4f;
    const LineResult r = run(line, 35.0f, true, 35);
    ASSERT_TRUE(r.found && r.on_ground) << c[0] << " " << c[1];
    EXPECT_NEAR(r.d_m, c[0], 0.01f) << c[1];
    EXPECT_NEAR(r.heading_deg, c[1], 3.0f) << c[0];
  }
}

TEST_F(LineExtractorTest, ACurveAheadShowsInAlpha) {
  test::FloorLine line;
  line.offset_m = 0.05f;
  line.arc_radius_m = 1.0f;
  line.bend_at_m = 0.7f;
  const LineResult left = run(line);
  ASSERT_TRUE(left.found && left.on_ground);
  EXPECT_GT(left.alpha_deg, 8.0f);
  EXPECT_NEAR(left.heading_deg, 0.0f, 3.0f);
}

TEST_F(LineExtractorTest, ImageFitWithoutACamera) {
  test::FloorLine line;  // straight ahead through the image's centre column
  const LineResult r = run(line, 35.0f, false);
  ASSERT_TRUE(r.found);
  EXPECT_FALSE(r.on_ground);
  EXPECT_NEAR(r.near_fit.u0_px + r.near_fit.du_dv * 200.0f, 159.5f, 1.0f);
  EXPECT_NEAR(r.near_fit.du_dv, 0.0f, 0.01f);
}

TEST_F(LineExtractorTest, RejectsABlobOutsideTheMask) {
  std::vector<std::uint8_t> mask(16, 1);
  const MaskView view{mask.data(), 4, 4, 4};
  Blob blob;
  blob.x1 = 9;
  blob.y1 = 2;
  LineResult r;
  r.d_m = 42.0f;
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(extract_line(view, blob, LineParams{}, LineCamera{}, r), Status::kInvalidArgument);
  EXPECT_EQ(r.d_m, 42.0f);
}

}  // namespace
}  // namespace stride::vision
