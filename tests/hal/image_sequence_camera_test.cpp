// stride-robot's image-sequence camera (tools/stride-robot/image_sequence_camera.h): the PPM
// reader against hand-written files, PNG frames against OpenCV's own decoder, name order, the
// end of the sequence and looping, and one-line errors naming the file.
#include "image_sequence_camera.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "stride/host/error.h"

namespace stride::robot {
namespace {

const std::string kFrames = std::string(STRIDE_TEST_DATA_DIR) + "/robot/circle";

class ImageSequenceCameraTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "image_sequence_" + std::to_string(getpid());
    ASSERT_EQ(std::system(("rm -rf " + dir_ + " && mkdir -p " + dir_).c_str()), 0);
  }
  void TearDown() override { (void)std::system(("rm -rf " + dir_).c_str()); }

  // A 3x2 PPM whose pixel (x, y) is (base + x, base + y, base + 10), with a comment.
  std::string write_ppm(const std::string& name, int base) {
    std::string pixels;
    for (int y = 0; y < 2; ++y) {
      for (int x = 0; x < 3; ++x) {
        pixels.push_back(static_cast<char>(base + x));
        pixels.push_back(static_cast<char>(base + y));
        pixels.push_back(static_cast<char>(base + 10));
      }
    }
    const std::string path = dir_ + "/" + name;
    std::ofstream(path, std::ios::binary) << "P6\n# rendered\n3 2\n255\n" << pixels;
    return path;
  }

  std::string dir_;
};

TEST_F(ImageSequenceCameraTest, ParsesBinaryPpm) {
  const std::string bytes = std::string("P6 #c\n 2  1\n#more\n255\n") + "\x01\x02\x03\xfa\xfb\xfc";
  const RgbImage image = parse_ppm(bytes, "x.ppm");
  EXPECT_EQ(image.width, 2);
  EXPECT_EQ(image.height, 1);
  EXPECT_EQ(image.rgb, (std::vector<std::uint8_t>{1, 2, 3, 250, 251, 252}));
}

TEST_F(ImageSequenceCameraTest, RejectsBadPpm) {
  const auto message = [](const std::string& bytes) {
    try {
      (void)parse_ppm(bytes, "f.ppm");
    } catch (const host::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("P3\n1 1\n255\n1 2 3\n"), "f.ppm: not a binary PPM (P6)");
  EXPECT_EQ(message("P6\n1 1\n65535\n123456"), "f.ppm: PPM maxval 65535 (only 255 is read)");
  EXPECT_EQ(message("P6\n2 2\n255\nabc"), "f.ppm: PPM truncated (3 of 12 pixel bytes)");
  EXPECT_EQ(message("P6\nx 2\n255\n"), "f.ppm: not a binary PPM (bad width)");
  EXPECT_EQ(message("P6\n0 2\n255\n"), "f.ppm: PPM of zero size");
  EXPECT_EQ(message("P6\n1 1\n255"), "f.ppm: not a binary PPM (no whitespace before the pixels)");
}

TEST_F(ImageSequenceCameraTest, PlaysFramesInNameOrderThenEnds) {
  write_ppm("b.ppm", 100);
  write_ppm("a.ppm", 50);
  write_ppm("c.PPM", 150);
  std::ofstream(dir_ + "/notes.txt") << "not a frame";
  ImageSequenceCamera camera(dir_, false, "--images");
  ASSERT_EQ(camera.frame_count(), 3u);
  EXPECT_EQ(camera.width(), 3);
  EXPECT_EQ(camera.height(), 2);
  std::vector<std::uint8_t> memory(18, 0);
  for (const int base : {50, 100, 150}) {
    EXPECT_FALSE(camera.exhausted());
    hal::FrameBuffer frame{memory.data(), memory.size()};
    ASSERT_EQ(camera.grab(frame), Status::kOk);
    EXPECT_EQ(frame.width, 3);
    EXPECT_EQ(frame.height, 2);
    EXPECT_EQ(frame.format, hal::PixelFormat::kRgb24);
    EXPECT_GT(frame.timestamp_us, 0u);
    EXPECT_EQ(memory[0], base);              // (0, 0) red
    EXPECT_EQ(memory[3 * 5], base + 2);      // (2, 1) red
    EXPECT_EQ(memory[3 * 5 + 1], base + 1);  // (2, 1) green
  }
  EXPECT_TRUE(camera.exhausted());
  hal::FrameBuffer frame{memory.data(), memory.size()};
  const std::vector<std::uint8_t> before = memory;
  EXPECT_EQ(camera.grab(frame), Status::kIoError);
  EXPECT_EQ(memory, before);
  EXPECT_EQ(camera.grabbed(), 3u);
}

TEST_F(ImageSequenceCameraTest, LoopsAndRefusesSmallBuffers) {
  write_ppm("f1.ppm", 10);
  write_ppm("f2.ppm", 20);
  ImageSequenceCamera camera(dir_ + "/f*.ppm", true, "--images");
  std::vector<std::uint8_t> memory(18, 0);
  std::vector<int> seen;
  for (int k = 0; k < 5; ++k) {
    hal::FrameBuffer frame{memory.data(), memory.size()};
    ASSERT_EQ(camera.grab(frame), Status::kOk);
    seen.push_back(memory[0]);
  }
  EXPECT_EQ(seen, (std::vector<int>{10, 20, 10, 20, 10}));
  EXPECT_FALSE(camera.exhausted());
  std::vector<std::uint8_t> small(17, 7);
  hal::FrameBuffer frame{small.data(), small.size()};
  EXPECT_EQ(camera.grab(frame), Status::kCapacityExceeded);
  EXPECT_EQ(small, std::vector<std::uint8_t>(17, 7));
  EXPECT_EQ(frame.width, 0);
}

TEST_F(ImageSequenceCameraTest, PngFramesMatchOpenCv) {
  ImageSequenceCamera camera(kFrames + "/frame_0[0-2].png", false, "--images");
  ASSERT_EQ(camera.frame_count(), 3u);
  std::vector<std::uint8_t> memory(320 * 240 * 3);
  for (int k = 0; k < 3; ++k) {
    hal::FrameBuffer frame{memory.data(), memory.size()};
    ASSERT_EQ(camera.grab(frame), Status::kOk);
    cv::Mat bgr = cv::imread(kFrames + "/frame_0" + std::to_string(k) + ".png", cv::IMREAD_COLOR);
    ASSERT_FALSE(bgr.empty());
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    ASSERT_EQ(frame.width, rgb.cols);
    ASSERT_EQ(frame.height, rgb.rows);
    ASSERT_TRUE(rgb.isContinuous());
    EXPECT_EQ(std::vector<std::uint8_t>(rgb.data, rgb.data + rgb.total() * 3), memory) << k;
  }
}

TEST_F(ImageSequenceCameraTest, EncodesFramesAsPpm) {
  // YUYV (what the webcam gives) against OpenCV's own conversion, pixel by pixel.
  std::vector<std::uint8_t> yuyv(8 * 4 * 2);
  for (std::size_t i = 0; i < yuyv.size(); ++i) yuyv[i] = static_cast<std::uint8_t>(i * 37 + 11);
  hal::FrameBuffer frame{yuyv.data(), yuyv.size(), 8, 4, hal::PixelFormat::kYuyv, 0};
  const RgbImage got = parse_ppm(encode_ppm(frame), "yuyv");
  ASSERT_EQ(got.width, 8);
  ASSERT_EQ(got.height, 4);
  cv::Mat rgb;
  cv::cvtColor(cv::Mat(4, 8, CV_8UC2, yuyv.data()), rgb, cv::COLOR_YUV2RGB_YUYV);
  for (std::size_t i = 0; i < got.rgb.size(); ++i) {
    EXPECT_NEAR(got.rgb[i], rgb.data[i], 1) << i;
  }
  // RGB as it is, BGR swapped.
  std::vector<std::uint8_t> bgr = {1, 2, 3, 4, 5, 6};
  hal::FrameBuffer bgr_frame{bgr.data(), bgr.size(), 2, 1, hal::PixelFormat::kBgr24, 0};
  EXPECT_EQ(parse_ppm(encode_ppm(bgr_frame), "bgr").rgb,
            (std::vector<std::uint8_t>{3, 2, 1, 6, 5, 4}));
  hal::FrameBuffer rgb_frame{bgr.data(), bgr.size(), 2, 1, hal::PixelFormat::kRgb24, 0};
  EXPECT_EQ(parse_ppm(encode_ppm(rgb_frame), "rgb").rgb, bgr);
}

TEST_F(ImageSequenceCameraTest, ErrorsNameTheFlagOrFile) {
  const auto message = [](const std::string& source) {
    try {
      ImageSequenceCamera camera(source, false, "--images");
    } catch (const host::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(dir_), "--images: " + dir_ + ": no .ppm, .png or .jpg frames in the directory");
  EXPECT_EQ(message(dir_ + "/nothing"),
            "--images: " + dir_ +
                "/nothing: no such file or directory (give a frame, a directory or a glob)");
  EXPECT_EQ(message(dir_ + "/*.ppm"), "--images: " + dir_ + "/*.ppm: no file matches");
  write_ppm("a.ppm", 1);
  std::ofstream(dir_ + "/b.ppm") << "P6\n2 2\n255\n" << std::string(12, 'x');
  EXPECT_EQ(message(dir_),
            dir_ + "/b.ppm: 2x2, but " + dir_ + "/a.ppm is 3x2 (one size per sequence)");
  std::ofstream(dir_ + "/b.ppm") << "P6\n641 2\n255\n" << std::string(641 * 2 * 3, 'x');
  EXPECT_EQ(message(dir_), dir_ + "/b.ppm: 641x2 is larger than the vision's 640x480");
  std::ofstream(dir_ + "/b.ppm") << "GIF89a";
  EXPECT_EQ(message(dir_), dir_ + "/b.ppm: not a binary PPM (P6)");
  std::ofstream(dir_ + "/b.ppm") << "P6\n3 2\n255\n" << std::string(18, 'x');
  std::ofstream(dir_ + "/c.png") << "not a png";
  EXPECT_NE(message(dir_).find(dir_ + "/c.png: "), std::string::npos) << message(dir_);
}

}  // namespace
}  // namespace stride::robot
