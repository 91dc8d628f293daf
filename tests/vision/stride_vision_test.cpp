// stride-vision end to end (docs/formats.md): JSON fields and order, the mask and plot files, and
// every bad input as one stderr line with a non-zero exit.
#include <gtest/gtest.h>
#include "tool_run.h"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "stride/host/color_config.h"

namespace {

const std::string kBin = STRIDE_VISION_BIN;
const std::string kImages = STRIDE_TEST_DATA_DIR "/images/";
const std::string kColors = STRIDE_SOURCE_DIR "/data/colors/marathon.yaml";
const std::string kCamera = STRIDE_SOURCE_DIR "/data/cameras/pro5000.yaml";

struct Result {
  int code;
  std::string out, err;
};

std::string tmp(const std::string& name) {
  return testing::TempDir() + "stride_vision_test_" + name;
}

void write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

Result run(const std::string& args) {
  const stride::test::ToolRun t = stride::test::run_command(kBin + " " + args);
  return Result{t.status, t.out, t.err};
}

std::vector<std::string> keys(const nlohmann::ordered_json& j) {
  std::vector<std::string> k;
  for (auto it = j.begin(); it != j.end(); ++it) k.push_back(it.key());
  return k;
}

// One line on stderr naming `what`, a non-zero exit, nothing on stdout.
void expect_one_line_error(const Result& r, const std::string& what) {
  EXPECT_NE(r.code, 0) << r.out;
  EXPECT_TRUE(r.out.empty()) << r.out;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
}

TEST(StrideVision, SegmentPrintsBlobsWithSortedKeys) {
  const Result r = run("segment --colors " + kColors + " --image " + kImages +
                       "fira-marathon_image0.png --overlay " + tmp("overlay.png"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::ordered_json::parse(r.out);
  EXPECT_EQ(keys(j), (std::vector<std::string>{"blobs", "height", "width"}));
  EXPECT_EQ(j["width"], 640);
  ASSERT_GE(j["blobs"].size(), 2u);
  const std::vector<std::string> want = {"accepted", "bbox",    "centroid", "color",
                                         "lambda",   "moments", "n_high",   "n_low"};
  EXPECT_EQ(keys(j["blobs"][0]), want) << j["blobs"][0].dump();
  EXPECT_EQ(j["blobs"][0]["color"], "line");
  EXPECT_TRUE(j["blobs"][0]["accepted"]);
  // Sorted by colour order, then n_high descending.
  for (std::size_t n = 1; n < j["blobs"].size(); ++n) {
    const auto &a = j["blobs"][n - 1], &b = j["blobs"][n];
    if (a["color"] == b["color"]) {
      EXPECT_GE(a["n_high"], b["n_high"]);
    }
  }
  const cv::Mat overlay = cv::imread(tmp("overlay.png"));
  EXPECT_EQ(overlay.cols, 640);
}

TEST(StrideVision, ClassifyWritesTheBitMaskAndCountsPixels) {
  const Result r = run("classify --colors " + kColors + " --image " + kImages +
                       "fira-marathon_image560.png --mask " + tmp("mask.png"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::ordered_json::parse(r.out);
  EXPECT_EQ(keys(j), (std::vector<std::string>{"colors", "height", "width"}));
  const cv::Mat mask = cv::imread(tmp("mask.png"), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(mask.type(), CV_8UC1);
  ASSERT_EQ(mask.size(), cv::Size(640, 480));
  for (std::size_t c = 0; c < j["colors"].size(); ++c) {
    cv::Mat bit;
    cv::bitwise_and(mask, cv::Scalar(1 << c), bit);
    EXPECT_EQ(cv::countNonZero(bit), j["colors"][c]["pixels"].get<int>()) << c;
  }
  EXPECT_GT(j["colors"][0]["pixels"].get<int>(), 3000);  // the red line
  // The seed boxes are inside the grow boxes: fewer pixels.
  const Result s = run("classify --colors " + kColors + " --image " + kImages +
                       "fira-marathon_image560.png --box seed --mask " + tmp("seed.png"));
  ASSERT_EQ(s.code, 0) << s.err;
  EXPECT_LT(nlohmann::json::parse(s.out)["colors"][0]["pixels"].get<int>(),
            j["colors"][0]["pixels"].get<int>());
}

TEST(StrideVision, YuyvInputAndItsSizeCheck) {
  cv::Mat yuyv(480, 640, CV_8UC2, cv::Scalar(128, 128));
  for (int y = 100; y < 200; ++y) {
    for (int x = 200; x < 300; ++x)
      yuyv.at<cv::Vec2b>(y, x) = x % 2 == 0 ? cv::Vec2b(81, 90) : cv::Vec2b(81, 240);
  }
  const std::string raw(reinterpret_cast<const char*>(yuyv.data), yuyv.total() * 2);
  write(tmp("frame.yuyv"), raw);
  const Result r =
      run("segment --colors " + kColors + " --image " + tmp("frame.yuyv") + " --yuyv 640x480");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_GE(j["blobs"].size(), 1u);
  EXPECT_EQ(j["blobs"][0]["color"], "line");
  EXPECT_EQ(j["blobs"][0]["n_high"], 10000);
  expect_one_line_error(
      run("segment --colors " + kColors + " --image " + tmp("frame.yuyv") + " --yuyv 640x479"),
      "frame.yuyv");
  expect_one_line_error(run("classify --colors " + kColors + " --image " + tmp("frame.yuyv") +
                            " --yuyv 64ax48 --mask " + tmp("m.png")),
                        "--yuyv");
}

TEST(StrideVision, GoalFindsTheCornersOfARectangle) {
  cv::Mat img(240, 320, CV_8UC3, cv::Scalar(140, 140, 140));
  cv::rectangle(img, cv::Point(60, 50), cv::Point(250, 170), cv::Scalar(30, 20, 210),
                -1);  // BGR red
  cv::imwrite(tmp("goal.png"), img);
  const Result r =
      run("goal --colors " + kColors + " --image " + tmp("goal.png") + " --color line");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::ordered_json::parse(r.out);
  EXPECT_EQ(keys(j), (std::vector<std::string>{"corners", "found", "seed"}));
  ASSERT_TRUE(j["found"]);
  EXPECT_NEAR(j["corners"]["ul"][0].get<double>(), 60, 1.0);
  EXPECT_NEAR(j["corners"]["ul"][1].get<double>(), 50, 1.0);
  EXPECT_NEAR(j["corners"]["lr"][0].get<double>(), 250, 1.0);
  EXPECT_NEAR(j["corners"]["lr"][1].get<double>(), 170, 1.0);
  expect_one_line_error(
      run("goal --colors " + kColors + " --image " + tmp("goal.png") + " --color purple"),
      "--color");
}

TEST(StrideVision, LineOnTheRealFramesWithTheCamera) {
  const Result r = run("line --colors " + kColors + " --image " + kImages +
                       "fira-marathon_image0.png --color line --camera " + kCamera);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j["found"]);
  ASSERT_TRUE(j["d_m"].is_number());
  // The tape runs up the middle of the frame, nearly straight ahead.
  EXPECT_LT(std::abs(j["d_m"].get<double>()), 0.1);
  EXPECT_LT(std::abs(j["heading_deg"].get<double>()), 10.0);
  const Result gap = run("line --colors " + kColors + " --image " + kImages +
                         "fira-marathon_image740.png --color line");
  ASSERT_EQ(gap.code, 0) << gap.err;
  EXPECT_FALSE(nlohmann::json::parse(gap.out)["found"]);
}

TEST(StrideVision, CalibrateMakesAnEntryThatLoadsAndAPlot) {
  const Result r =
      run("calibrate --image " + kImages +
          "fira-marathon_image560.png --roi 232,300,14,150 --name tape --plot " + tmp("hist.png"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto report = nlohmann::json::parse(r.out);
  EXPECT_EQ(report["name"], "tape");
  EXPECT_EQ(report["pixels"], 14 * 150);
  const auto cfg = stride::host::parse_color_config("colors:\n" + report["yaml"].get<std::string>(),
                                                    "calibrate output");
  ASSERT_EQ(cfg.names.size(), 1u);
  EXPECT_EQ(cfg.names[0], "tape");
  const auto& c = cfg.config.colors[0];
  EXPECT_EQ(c.kind, stride::vision::ColorKind::kChromatic);
  EXPECT_GT(c.grow.h_min, c.grow.h_max);  // red: its grow interval wraps through 0
  EXPECT_TRUE(stride::vision::box_inside(c.seed, c.grow));
  const cv::Mat plot = cv::imread(tmp("hist.png"));
  EXPECT_GT(plot.rows, 300);
  for (const char* roi : {"600,400,100,100", "1,1,2147483647,1", "1,1,1,2147483647"}) {
    expect_one_line_error(run("calibrate --image " + kImages + "fira-marathon_image560.png --roi " +
                              roi + " --name x"),
                          "--roi");
  }
}

TEST(StrideVision, MarkerOnTheRealFrames) {
  // image560 shows the black marker with a white "turn right" arrow above the line's end.
  const Result r =
      run("marker --colors " + kColors + " --image " + kImages + "fira-marathon_image560.png");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::ordered_json::parse(r.out);
  const std::vector<std::string> want = {"bbox", "confidence", "direction", "found", "polarity"};
  EXPECT_EQ(keys(j), want) << r.out;
  ASSERT_TRUE(j["found"]);
  EXPECT_EQ(j["direction"], "right");
  // The square spans about x 192..313, y 131..234 in the frame.
  EXPECT_NEAR(j["bbox"][0].get<double>(), 192, 8);
  EXPECT_NEAR(j["bbox"][1].get<double>(), 131, 8);
  EXPECT_NEAR(j["bbox"][2].get<double>(), 313, 8);
  EXPECT_NEAR(j["bbox"][3].get<double>(), 234, 8);
  EXPECT_GT(j["confidence"].get<double>(), 0.6);
  for (const char* none :
       {"fira-marathon_image0.png", "fira-marathon_image740.png", "fira-marathon_image900.png"}) {
    const Result n = run("marker --colors " + kColors + " --image " + kImages + none);
    ASSERT_EQ(n.code, 0) << n.err;
    EXPECT_FALSE(nlohmann::json::parse(n.out)["found"]) << none;
  }
  write(tmp("nomarker.yaml"), "colors:\n  - {name: a, box: {h: [0, 9]}}\n");
  expect_one_line_error(run("marker --colors " + tmp("nomarker.yaml") + " --image " + kImages +
                            "fira-marathon_image560.png"),
                        "marker_dark");
}

TEST(StrideVision, BadInputIsOneClearLine) {
  const std::string img = kImages + "fira-marathon_image0.png";
  expect_one_line_error(run("segment --colors " + kColors + " --image /nonexistent.png"),
                        "/nonexistent.png");
  write(tmp("corrupt.png"), std::string("\x89PNG\r\n\x1a\n", 8) + "garbage");
  expect_one_line_error(run("segment --colors " + kColors + " --image " + tmp("corrupt.png")),
                        "corrupt.png");
  write(tmp("text.png"), "hello");
  expect_one_line_error(run("segment --colors " + kColors + " --image " + tmp("text.png")),
                        "text.png");
  write(tmp("bad.yaml"), "colors: [ {name: a, box: {h: [1, 2]\n");
  expect_one_line_error(run("segment --colors " + tmp("bad.yaml") + " --image " + img), "bad.yaml");
  write(tmp("outside.yaml"),
        "colors:\n  - name: a\n    seed: {h: [10, 20], s: [0, 255], i: [0, 255]}\n"
        "    grow: {h: [12, 30], s: [0, 255], i: [0, 255]}\n");
  expect_one_line_error(run("segment --colors " + tmp("outside.yaml") + " --image " + img),
                        "seed box is not inside the grow box");
  std::string many = "colors:\n";
  for (int k = 0; k < 17; ++k) many += "  - {name: c" + std::to_string(k) + ", box: {h: [0, 9]}}\n";
  write(tmp("many.yaml"), many);
  expect_one_line_error(run("segment --colors " + tmp("many.yaml") + " --image " + img),
                        "at most 16");
  write(tmp("range.yaml"), "colors:\n  - {name: a, box: {s: [0, 300]}}\n");
  expect_one_line_error(run("segment --colors " + tmp("range.yaml") + " --image " + img),
                        "colors[0] (a).box.s");
  write(tmp("cam.yaml"), "width_px: 640\nheight_px: 480\nfx_px: -3\nfy_px: 600\n");
  expect_one_line_error(run("line --colors " + kColors + " --image " + img +
                            " --color line --camera " + tmp("cam.yaml")),
                        "cam.yaml");
  // A failed classify does not leave a mask file behind.
  std::remove(tmp("never.png").c_str());
  expect_one_line_error(run("classify --colors " + tmp("bad.yaml") + " --image " + img +
                            " --mask " + tmp("never.png")),
                        "bad.yaml");
  EXPECT_FALSE(std::ifstream(tmp("never.png")).good());
  const Result usage = run("segment --image " + img);
  EXPECT_NE(usage.code, 0);
  EXPECT_EQ(usage.err.find('\n'), usage.err.size() - 1) << usage.err;
}

}  // namespace
