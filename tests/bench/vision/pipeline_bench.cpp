// The whole vision pipeline (classify + seed fill + blob stats) against OpenCV doing the same job
// (cvtColor to HSV, inRange per colour, connectedComponentsWithStats per colour), same process,
// same frames (the four marathon frames), 4 colours (data/colors/marathon.yaml), one thread.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "stride/host/color_config.h"
#include "stride/vision/color_table.h"
#include "stride/vision/seed_fill.h"

namespace {

namespace sv = stride::vision;

std::vector<cv::Mat> frames_rgb(int width) {
  std::vector<cv::Mat> out;
  for (const char* n : {"0", "560", "740", "900"}) {
    cv::Mat bgr =
        cv::imread(std::string(STRIDE_TEST_DATA_DIR "/images/fira-marathon_image") + n + ".png");
    if (bgr.empty()) bgr = cv::Mat(480, 640, CV_8UC3, cv::Scalar(40, 80, 200));
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    if (width != rgb.cols)
      cv::resize(rgb, rgb, cv::Size(width, width * 3 / 4), 0, 0, cv::INTER_AREA);
    out.push_back(rgb);
  }
  return out;
}

const stride::host::ColorConfigFile& marathon() {
  static const stride::host::ColorConfigFile cfg =
      stride::host::load_color_config(STRIDE_SOURCE_DIR "/data/colors/marathon.yaml");
  return cfg;
}

// OpenCV's HSV_FULL hue is 0..255 like ours (its formula differs; the cost does not).
void BM_OpenCv(benchmark::State& state) {
  cv::setNumThreads(1);
  const auto frames = frames_rgb(static_cast<int>(state.range(0)));
  const auto& cfg = marathon();
  cv::Mat hsv, mask, lo, hi, labels, stats, centroids;
  std::size_t k = 0;
  for (auto _ : state) {
    const cv::Mat& rgb = frames[k++ % frames.size()];
    cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV_FULL);
    for (std::size_t j = 0; j < cfg.config.color_count; ++j) {
      const sv::HsiBox& b = cfg.config.colors[j].grow;
      if (b.h_min <= b.h_max) {
        cv::inRange(hsv, cv::Scalar(b.h_min, b.s_min, b.i_min),
                    cv::Scalar(b.h_max, b.s_max, b.i_max), mask);
      } else {  // a hue interval through 0: two ranges and an OR
        cv::inRange(hsv, cv::Scalar(b.h_min, b.s_min, b.i_min), cv::Scalar(255, b.s_max, b.i_max),
                    lo);
        cv::inRange(hsv, cv::Scalar(0, b.s_min, b.i_min), cv::Scalar(b.h_max, b.s_max, b.i_max),
                    hi);
        cv::bitwise_or(lo, hi, mask);
      }
      const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
      benchmark::DoNotOptimize(n);
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(frames[0].total()));
  state.counters["ns_per_px"] = benchmark::Counter(
      static_cast<double>(state.iterations() * static_cast<std::int64_t>(frames[0].total())),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
}

void run_stride(benchmark::State& state, sv::PixelFormat format) {
  const auto frames_rgb_ = frames_rgb(static_cast<int>(state.range(0)));
  std::vector<cv::Mat> frames;
  for (const cv::Mat& rgb : frames_rgb_) {
    if (format == sv::PixelFormat::kRgb24) {
      frames.push_back(rgb);
    } else if (format == sv::PixelFormat::kBgr24) {
      cv::Mat bgr;
      cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
      frames.push_back(bgr);
    } else {  // YUYV from the RGB frame: BT.601 limited range, chroma from the pixel pair's mean
      cv::Mat yuyv(rgb.rows, rgb.cols * 2, CV_8UC1);
      for (int y = 0; y < rgb.rows; ++y) {
        for (int x = 0; x < rgb.cols; x += 2) {
          const std::uint8_t* p = rgb.ptr<std::uint8_t>(y) + 3 * x;
          std::uint8_t* o = yuyv.ptr<std::uint8_t>(y) + 2 * x;
          const auto luma = [](const std::uint8_t* q) {
            return cv::saturate_cast<std::uint8_t>(16 + 0.257 * q[0] + 0.504 * q[1] + 0.098 * q[2]);
          };
          const double r = (p[0] + p[3]) / 2.0, g = (p[1] + p[4]) / 2.0, b = (p[2] + p[5]) / 2.0;
          o[0] = luma(p);
          o[1] = cv::saturate_cast<std::uint8_t>(128 - 0.148 * r - 0.291 * g + 0.439 * b);
          o[2] = luma(p + 3);
          o[3] = cv::saturate_cast<std::uint8_t>(128 + 0.439 * r - 0.368 * g - 0.071 * b);
        }
      }
      frames.push_back(yuyv);
    }
  }
  const auto& cfg = marathon();
  sv::ColorTable table;
  if (!ok(sv::build_color_table(cfg.config, table))) state.SkipWithError("table");
  auto work = std::make_unique<sv::SeedFillWork>();
  auto blobs = std::make_unique<sv::BlobList>();
  std::size_t k = 0;
  const int width = frames_rgb_[0].cols, height = frames_rgb_[0].rows;
  for (auto _ : state) {
    const cv::Mat& f = frames[k++ % frames.size()];
    const sv::ImageView view{f.data, width, height, static_cast<int>(f.step[0]), format};
    if (!ok(sv::seed_fill(table, cfg.config, view, *work, *blobs))) state.SkipWithError("fill");
    benchmark::DoNotOptimize(blobs->count);
  }
  const auto pixels = static_cast<std::int64_t>(width) * height;
  state.SetItemsProcessed(state.iterations() * pixels);
  state.counters["ns_per_px"] = benchmark::Counter(
      static_cast<double>(state.iterations() * pixels),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
  state.counters["table_bytes"] = static_cast<double>(sizeof(sv::ColorTable));
  state.counters["work_bytes"] = static_cast<double>(sizeof(sv::SeedFillWork));
}

void BM_StrideRgb(benchmark::State& state) { run_stride(state, sv::PixelFormat::kRgb24); }
void BM_StrideBgr(benchmark::State& state) { run_stride(state, sv::PixelFormat::kBgr24); }
void BM_StrideYuyv(benchmark::State& state) { run_stride(state, sv::PixelFormat::kYuyv); }

BENCHMARK(BM_OpenCv)->Arg(640)->Arg(320)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StrideRgb)->Arg(640)->Arg(320)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StrideBgr)->Arg(640)->Arg(320)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StrideYuyv)->Arg(640)->Arg(320)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
