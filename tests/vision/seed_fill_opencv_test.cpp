// Oracles on real photographs (host only): integer HSI vs the float reference pixel by pixel,
// class masks vs the definitions, YUYV vs OpenCV's conversion, and the seed fill vs
// cv::connectedComponentsWithStats (the components of the grow mask holding a seed pixel).
#include <gtest/gtest.h>

#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "core_errors.h"
#include "hsi_reference.h"
#include "stride/host/color_config.h"
#include "stride/vision/color_space.h"
#include "stride/vision/color_table.h"
#include "stride/vision/seed_fill.h"

namespace stride::vision {
namespace {

const char* const kImages[] = {"fira-marathon_image0.png", "fira-marathon_image560.png",
                               "fira-marathon_image740.png", "fira-marathon_image900.png",
                               "opencv-doc_smarties.png"};

cv::Mat load_rgb(const std::string& name) {
  cv::Mat bgr = cv::imread(std::string(STRIDE_TEST_DATA_DIR "/images/") + name);
  EXPECT_FALSE(bgr.empty()) << name;
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

// The marathon colours, plus two for the smarties photo (blue and yellow sweets, green cast).
host::ColorConfigFile test_colors() {
  auto cfg = host::load_color_config(STRIDE_SOURCE_DIR "/data/colors/marathon.yaml");
  const std::size_t n = cfg.config.color_count;
  cfg.config.colors[n] = {HsiBox{150, 185, 120, 255, 40, 255}, HsiBox{140, 195, 70, 255, 20, 255},
                          ColorKind::kChromatic, false, 0};
  cfg.config.colors[n + 1] = {HsiBox{30, 45, 150, 255, 80, 255}, HsiBox{25, 50, 100, 255, 50, 255},
                              ColorKind::kChromatic, false, 0};
  cfg.config.color_count = n + 2;
  cfg.names.push_back("blue");
  cfg.names.push_back("yellow");
  return cfg;
}

class RealImageTest : public test::CoreTest {
 protected:
  std::unique_ptr<SeedFillWork> work = std::make_unique<SeedFillWork>();
  std::unique_ptr<BlobList> blobs = std::make_unique<BlobList>();
};

TEST_F(RealImageTest, IntegerHsiAgreesWithTheFloatReferenceOnEveryPixel) {
  for (const char* name : kImages) {
    const cv::Mat rgb = load_rgb(name);
    for (int y = 0; y < rgb.rows; ++y) {
      const std::uint8_t* p = rgb.ptr<std::uint8_t>(y);
      for (int x = 0; x < rgb.cols; ++x, p += 3) {
        const Hsi v = rgb_to_hsi(p[0], p[1], p[2]);
        const auto h = test::reference_hue(p[0], p[1], p[2]);
        const auto s = test::reference_saturation(p[0], p[1], p[2]);
        const auto i = test::reference_intensity(p[0], p[1], p[2]);
        ASSERT_TRUE(test::agrees(h, v.h, 256) && test::agrees(s, v.s) && test::agrees(i, v.i))
            << name << " (" << x << "," << y << ")";
      }
    }
  }
}

TEST_F(RealImageTest, ClassMasksMatchTheBoxesOnTheReferenceHsi) {
  const auto cfg = test_colors();
  ColorTable table;
  ASSERT_EQ(build_color_table(cfg.config, table), Status::kOk);
  for (const char* name : kImages) {
    const cv::Mat rgb = load_rgb(name);
    const ImageView view{rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step[0]),
                         PixelFormat::kRgb24};
    std::vector<std::uint32_t> row(static_cast<std::size_t>(rgb.cols));
    for (int y = 0; y < rgb.rows; ++y) {
      classify_row(table, view, y, row.data());
      const std::uint8_t* p = rgb.ptr<std::uint8_t>(y);
      for (int x = 0; x < rgb.cols; ++x, p += 3) {
        const auto h = test::reference_hue(p[0], p[1], p[2]);
        const auto s = test::reference_saturation(p[0], p[1], p[2]);
        const auto i = test::reference_intensity(p[0], p[1], p[2]);
        if (h.near_boundary() || s.near_boundary()) continue;
        std::uint32_t want = 0;
        for (std::size_t j = 0; j < cfg.config.color_count; ++j) {
          const ColorSpec& c = cfg.config.colors[j];
          if (c.gated) {
            const long lhs = 1000L * s.floored + static_cast<long>(c.gate_a_milli) * i.floored;
            const bool pass = c.kind == ColorKind::kChromatic ? lhs > 255000 : lhs <= 255000;
            if (!pass) continue;
          }
          const auto in = [&](const HsiBox& b) {
            return hue_in(b, static_cast<std::uint8_t>(h.floored)) && s.floored >= b.s_min &&
                   s.floored <= b.s_max && i.floored >= b.i_min && i.floored <= b.i_max;
          };
          if (in(c.grow)) want |= grow_bit(j);
          if (in(c.seed)) want |= seed_bit(j);
        }
        ASSERT_EQ(row[static_cast<std::size_t>(x)], want) << name << " (" << x << "," << y << ")";
      }
    }
  }
}

TEST_F(RealImageTest, YuyvRowsUseOpenCvsConversion) {
  const auto cfg = test_colors();
  ColorTable table;
  ASSERT_EQ(build_color_table(cfg.config, table), Status::kOk);
  cv::Mat yuyv(480, 640, CV_8UC2);
  cv::RNG rng(7);
  rng.fill(yuyv, cv::RNG::UNIFORM, 0, 256);
  cv::Mat rgb;
  cv::cvtColor(yuyv, rgb, cv::COLOR_YUV2RGB_YUYV);
  const ImageView yv{yuyv.data, 640, 480, static_cast<int>(yuyv.step[0]), PixelFormat::kYuyv};
  const ImageView rv{rgb.data, 640, 480, static_cast<int>(rgb.step[0]), PixelFormat::kRgb24};
  std::vector<std::uint32_t> a(640), b(640);
  for (int y = 0; y < 480; ++y) {
    classify_row(table, yv, y, a.data());
    classify_row(table, rv, y, b.data());
    ASSERT_EQ(a, b) << "row " << y;
    const std::uint8_t* q = yuyv.ptr<std::uint8_t>(y);
    const std::uint8_t* p = rgb.ptr<std::uint8_t>(y);
    for (int x = 0; x < 640; ++x) {
      std::uint8_t c[3];
      yuv_to_rgb(q[2 * x], q[4 * (x / 2) + 1], q[4 * (x / 2) + 3], c);
      ASSERT_TRUE(c[0] == p[3 * x] && c[1] == p[3 * x + 1] && c[2] == p[3 * x + 2])
          << x << "," << y;
    }
  }
}

// The OpenCV oracle: for each colour, the components of its grow mask holding a seed pixel and
// at least min_blob pixels; compared with the seed fill's blobs exactly.
void expect_matches_opencv(const ColorConfig& cfg, const std::vector<std::uint32_t>& masks, int w,
                           int h, const BlobList& blobs, const std::string& what) {
  std::size_t matched = 0;
  for (std::size_t j = 0; j < cfg.color_count; ++j) {
    cv::Mat grow(h, w, CV_8UC1), seed(h, w, CV_8UC1);
    for (int k = 0; k < w * h; ++k) {
      grow.data[k] = (masks[static_cast<std::size_t>(k)] & grow_bit(j)) ? 255 : 0;
      seed.data[k] = (masks[static_cast<std::size_t>(k)] & seed_bit(j)) ? 1 : 0;
    }
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(
        grow, labels, stats, centroids, cfg.connectivity == Connectivity::kEight ? 8 : 4, CV_32S);
    std::vector<long> seeds(static_cast<std::size_t>(n), 0);
    for (int k = 0; k < w * h; ++k)
      seeds[static_cast<std::size_t>(labels.ptr<int>()[k])] += seed.data[k];
    for (int l = 1; l < n; ++l) {
      const int area = stats.at<int>(l, cv::CC_STAT_AREA);
      if (seeds[static_cast<std::size_t>(l)] == 0 ||
          static_cast<std::uint32_t>(area) < cfg.min_blob)
        continue;
      const int x0 = stats.at<int>(l, cv::CC_STAT_LEFT), y0 = stats.at<int>(l, cv::CC_STAT_TOP);
      const int x1 = x0 + stats.at<int>(l, cv::CC_STAT_WIDTH) - 1;
      const int y1 = y0 + stats.at<int>(l, cv::CC_STAT_HEIGHT) - 1;
      const Blob* found = nullptr;
      for (std::size_t k = 0; k < blobs.count; ++k) {
        const Blob& b = blobs.blobs[k];
        if (b.color == j && b.x0 == x0 && b.y0 == y0 && b.x1 == x1 && b.y1 == y1 &&
            b.n_high == static_cast<std::uint32_t>(area)) {
          found = &b;
        }
      }
      ASSERT_NE(found, nullptr) << what << " colour " << j << " component " << l << " area "
                                << area;
      EXPECT_EQ(found->n_low, static_cast<std::uint32_t>(seeds[static_cast<std::size_t>(l)]));
      // Centroids: OpenCV's mean in double against our exact integer sums.
      EXPECT_NEAR(static_cast<double>(found->sum_x) / area, centroids.at<double>(l, 0), 1e-9);
      EXPECT_NEAR(static_cast<double>(found->sum_y) / area, centroids.at<double>(l, 1), 1e-9);
      EXPECT_NEAR(found->cx_px, centroids.at<double>(l, 0), 1e-3);
      ++matched;
    }
  }
  EXPECT_EQ(matched, blobs.count) << what;
}

TEST_F(RealImageTest, SeedFillEqualsOpenCvComponentsOnRealImages) {
  auto cfg = test_colors();
  ColorTable table;
  ASSERT_EQ(build_color_table(cfg.config, table), Status::kOk);
  std::size_t total = 0;
  for (Connectivity conn : {Connectivity::kEight, Connectivity::kFour}) {
    cfg.config.connectivity = conn;
    for (const char* name : kImages) {
      const cv::Mat rgb = load_rgb(name);
      const ImageView view{rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step[0]),
                           PixelFormat::kRgb24};
      ASSERT_EQ(seed_fill(table, cfg.config, view, *work, *blobs), Status::kOk) << name;
      std::vector<std::uint32_t> masks(static_cast<std::size_t>(rgb.cols) *
                                       static_cast<std::size_t>(rgb.rows));
      for (int y = 0; y < rgb.rows; ++y) {
        classify_row(
            table, view, y,
            masks.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(rgb.cols));
      }
      expect_matches_opencv(cfg.config, masks, rgb.cols, rgb.rows, *blobs, name);
      total += blobs->count;
    }
  }
  EXPECT_GT(total, 20u);
}

TEST_F(RealImageTest, SeedFillEqualsOpenCvComponentsOnSyntheticNoise) {
  ColorConfig cfg;
  set_paper_lambda_table(cfg);
  cfg.color_count = 2;
  cfg.min_blob = 30;
  cv::RNG rng(11);
  for (Connectivity conn : {Connectivity::kEight, Connectivity::kFour}) {
    cfg.connectivity = conn;
    for (int trial = 0; trial < 4; ++trial) {
      const int w = 320, h = 240;
      cv::Mat noise(h, w, CV_8UC2);
      rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
      cv::GaussianBlur(noise, noise, cv::Size(21, 21), 0);
      std::vector<std::uint32_t> masks(static_cast<std::size_t>(w * h));
      for (int k = 0; k < w * h; ++k) {
        std::uint32_t m = 0;
        for (std::size_t c = 0; c < 2; ++c) {
          const int v = noise.data[2 * k + static_cast<int>(c)];
          if (v > 129) m |= grow_bit(c);
          if (v > 132) m |= seed_bit(c);
        }
        masks[static_cast<std::size_t>(k)] = m;
      }
      ASSERT_EQ(seed_fill_masks(cfg, masks.data(), w, h, w, *work, *blobs), Status::kOk);
      EXPECT_GT(blobs->count, 10u);
      expect_matches_opencv(cfg, masks, w, h, *blobs, "noise " + std::to_string(trial));
    }
  }
}

}  // namespace
}  // namespace stride::vision
