// Integer HSI of a 640x480 frame against OpenCV's cvtColor to HSV in the same process.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "stride/vision/color_space.h"

namespace {

cv::Mat frame_rgb() {
  cv::Mat bgr = cv::imread(STRIDE_TEST_DATA_DIR "/images/fira-marathon_image0.png");
  if (bgr.empty()) bgr = cv::Mat(480, 640, CV_8UC3, cv::Scalar(40, 80, 200));
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

void BM_OpenCvRgbToHsvFull(benchmark::State& state) {
  const cv::Mat rgb = frame_rgb();
  cv::Mat hsv;
  for (auto _ : state) {
    cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV_FULL);
    benchmark::DoNotOptimize(hsv.data);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(rgb.total()));
}

void BM_StrideRgbToHsi(benchmark::State& state) {
  const cv::Mat rgb = frame_rgb();
  std::vector<stride::vision::Hsi> out(rgb.total());
  for (auto _ : state) {
    const std::uint8_t* p = rgb.data;
    for (std::size_t n = 0; n < out.size(); ++n, p += 3) {
      out[n] = stride::vision::rgb_to_hsi(p[0], p[1], p[2]);
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(rgb.total()));
}

BENCHMARK(BM_OpenCvRgbToHsvFull)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StrideRgbToHsi)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
