// The arrow marker detector on synthetic markers (both polarities, straight and bent arrows, a
// few rotations and a perspective squash; arrows drawn with proportions of their own, not the
// detector's templates) and on a plain square and an empty floor.
#include "stride/vision/marker_detector.h"
#include "stride/math/se2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "core_errors.h"

namespace stride::vision {
namespace {

enum class Arrow { kUp, kRight, kLeft, kBentRight, kBentLeft, kNone };

bool up(float u, float v) {
  if (v >= 0.15f && v <= 0.45f && std::fabs(u - 0.5f) <= 0.28f * (v - 0.15f) / 0.3f) return true;
  return v > 0.45f && v <= 0.85f && std::fabs(u - 0.5f) <= 0.09f;
}
bool bent(float u, float v) {
  if (u >= 0.18f && u <= 0.38f && v >= 0.4f && v <= 0.85f) return true;
  if (u >= 0.18f && u <= 0.62f && v >= 0.4f && v <= 0.6f) return true;
  return u >= 0.6f && u <= 0.86f && std::fabs(v - 0.5f) <= 0.28f * (0.86f - u) / 0.26f;
}
bool arrow_at(Arrow a, float u, float v) {
  switch (a) {
    case Arrow::kUp: return up(u, v);
    case Arrow::kRight: return up(v, 1.0f - u);
    case Arrow::kLeft: return up(v, u);
    case Arrow::kBentRight: return bent(u, v);
    case Arrow::kBentLeft: return bent(1.0f - u, v);
    case Arrow::kNone: return false;
  }
  return false;
}

MarkerDirection direction_of(Arrow a) {
  if (a == Arrow::kUp) return MarkerDirection::kForward;
  return a == Arrow::kLeft || a == Arrow::kBentLeft ? MarkerDirection::kLeft
                                                    : MarkerDirection::kRight;
}

constexpr Arrow kArrows[] = {Arrow::kUp, Arrow::kRight, Arrow::kLeft, Arrow::kBentRight,
                             Arrow::kBentLeft};

constexpr int kW = 200, kH = 150;

std::vector<std::uint8_t> render(Arrow arrow, bool dark_square, float angle_deg, float squash,
                                 std::uint32_t seed, int floor_level = 142, int light_level = 214) {
  std::vector<std::uint8_t> rgb(kW * kH * 3);
  const float th = angle_deg * math::kPi / 180.0f, c = std::cos(th), s = std::sin(th);
  const float side = 64.0f, cx = 97.3f, cy = 76.1f;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      seed = seed * 1664525u + 1013904223u;
      const int noise = static_cast<int>(seed >> 29) - 4;  // -4..3
      const float dx = static_cast<float>(x) - cx, dy = (static_cast<float>(y) - cy) / squash;
      const float u = (c * dx + s * dy) / side + 0.5f, v = (-s * dx + c * dy) / side + 0.5f;
      int r = floor_level, g = floor_level - 3, b = floor_level - 8;  // concrete
      if (u >= 0.0f && u <= 1.0f && v >= 0.0f && v <= 1.0f) {
        const bool in_arrow = arrow_at(arrow, u, v);
        const bool dark = dark_square != in_arrow;
        r = g = b = dark ? 36 : light_level;
      }
      std::uint8_t* p = &rgb[static_cast<std::size_t>((y * kW + x) * 3)];
      p[0] = static_cast<std::uint8_t>(r + noise);
      p[1] = static_cast<std::uint8_t>(g + noise);
      p[2] = static_cast<std::uint8_t>(b + noise);
    }
  }
  return rgb;
}

ColorConfig marker_colors() {
  ColorConfig cfg;
  set_paper_lambda_table(cfg);
  cfg.colors[0] = {HsiBox{0, 255, 0, 30, 0, 55}, HsiBox{0, 255, 0, 45, 0, 75},
                   ColorKind::kAchromatic, false, 0};
  cfg.colors[1] = {HsiBox{0, 255, 0, 20, 178, 255}, HsiBox{0, 255, 0, 30, 160, 255},
                   ColorKind::kAchromatic, true, 600};
  cfg.colors[2] = {HsiBox{0, 255, 0, 18, 115, 200}, HsiBox{0, 255, 0, 40, 85, 235},
                   ColorKind::kAchromatic, false, 0};  // grey floor
  cfg.color_count = 3;
  return cfg;
}

class MarkerDetectorTest : public test::CoreTest {
 protected:
  void SetUp() override {
    test::CoreTest::SetUp();
    ASSERT_EQ(build_color_table(cfg_, table_), Status::kOk);
  }
  MarkerResult detect(const std::vector<std::uint8_t>& rgb) {
    MarkerResult r;
    const ImageView view{rgb.data(), kW, kH, kW * 3, PixelFormat::kRgb24};
    EXPECT_EQ(detect_marker(table_, cfg_, view, MarkerParams{}, *work_, r), Status::kOk);
    return r;
  }
  // Every arrow, upright and squashed as seen from the robot, on a floor of `floor_level` with
  // light parts of `light_level`: found, with its direction and polarity.
  void expect_read_from_arrows(bool dark_square, int floor_level, int light_level,
                               std::uint32_t seed) {
    for (const Arrow arrow : kArrows) {
      const MarkerResult r =
          detect(render(arrow, dark_square, 0.0f, 0.75f, seed++, floor_level, light_level));
      ASSERT_TRUE(r.found) << static_cast<int>(arrow);
      EXPECT_EQ(r.direction, direction_of(arrow)) << static_cast<int>(arrow);
      EXPECT_EQ(r.light_arrow, dark_square) << static_cast<int>(arrow);
    }
  }
  ColorConfig cfg_ = marker_colors();
  ColorTable table_;
  std::unique_ptr<MarkerWork> work_ = std::make_unique<MarkerWork>();
};

TEST_F(MarkerDetectorTest, DirectionOfBothPolaritiesAtSeveralAngles) {
  std::uint32_t seed = 1;
  for (const Arrow arrow : kArrows) {
    for (bool dark_square : {true, false}) {
      for (float angle : {-12.0f, 0.0f, 12.0f}) {
        for (float squash : {1.0f, 0.75f}) {
          const MarkerResult r = detect(render(arrow, dark_square, angle, squash, seed++));
          ASSERT_TRUE(r.found) << static_cast<int>(arrow) << " dark " << dark_square << " angle "
                               << angle << " squash " << squash << " conf " << r.confidence;
          EXPECT_EQ(r.direction, direction_of(arrow))
              << static_cast<int>(arrow) << " dark " << dark_square << " angle " << angle
              << " squash " << squash;
          EXPECT_EQ(r.light_arrow, dark_square);
          EXPECT_LE(r.x0, 97);
          EXPECT_GE(r.x1, 97);
          EXPECT_LE(r.y0, 76);
          EXPECT_GE(r.y1, 76);
          EXPECT_GT(r.confidence, 0.5f);
          EXPECT_LE(r.confidence, 1.0f);
        }
      }
    }
  }
}

TEST_F(MarkerDetectorTest, OnBlobsAlreadyFoundItAnswersAsTheWholeDetector) {
  const std::vector<std::uint8_t> rgb = render(Arrow::kBentLeft, false, 12.0f, 0.75f, 7);
  const ImageView view{rgb.data(), kW, kH, kW * 3, PixelFormat::kRgb24};
  const MarkerResult whole = detect(rgb);
  ASSERT_EQ(seed_fill(table_, cfg_, view, work_->fill, work_->blobs), Status::kOk);
  MarkerResult given;
  ASSERT_EQ(find_marker(table_, cfg_, view, MarkerParams{}, *work_, given), Status::kOk);
  ASSERT_TRUE(whole.found);
  EXPECT_EQ(given.found, whole.found);
  EXPECT_EQ(given.direction, whole.direction);
  EXPECT_EQ(given.light_arrow, whole.light_arrow);
  EXPECT_EQ(given.x0, whole.x0);
  EXPECT_EQ(given.y1, whole.y1);
  EXPECT_EQ(given.confidence, whole.confidence);
}

// In bright light the floor is as light as a white square: they make one blob, and the marker
// is found from its dark arrow alone.
TEST_F(MarkerDetectorTest, AWhiteSquareOnAFloorAsLightIsReadFromItsArrow) {
  expect_read_from_arrows(false, 214, 214, 11);
}

// In a shadow the floor is as dark as a black square (one blob) and the white arrow is only
// floor-grey: the marker is found from its arrow, whatever colour that arrow's blob has.
TEST_F(MarkerDetectorTest, ABlackSquareInShadowIsReadFromItsArrow) {
  expect_read_from_arrows(true, 40, 140, 21);
}

TEST_F(MarkerDetectorTest, NoArrowNoMarker) {
  EXPECT_FALSE(detect(render(Arrow::kNone, true, 0.0f, 1.0f, 3)).found);  // a plain dark square
  EXPECT_FALSE(detect(render(Arrow::kNone, true, 0.0f, 1.0f, 4, 214)).found) << "on light floor";
  EXPECT_FALSE(detect(render(Arrow::kNone, true, 0.0f, 1.0f, 5, 40)).found) << "in shadow";
  std::vector<std::uint8_t> floor(kW * kH * 3, 140);
  EXPECT_FALSE(detect(floor).found);
}

TEST_F(MarkerDetectorTest, BadColourIndicesAreRejected) {
  std::vector<std::uint8_t> floor(kW * kH * 3, 140);
  MarkerParams p;
  p.light_color = 0;  // same as dark
  MarkerResult r;
  r.confidence = 7.0f;
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(detect_marker(table_, cfg_, {floor.data(), kW, kH, kW * 3, PixelFormat::kRgb24}, p,
                          *work_, r),
            Status::kInvalidArgument);
  EXPECT_EQ(r.confidence, 7.0f);
}

}  // namespace
}  // namespace stride::vision
