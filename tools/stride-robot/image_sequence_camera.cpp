#include "image_sequence_camera.h"

#include <glob.h>
#include <sys/stat.h>
#include <time.h>

#include <algorithm>
#include <cctype>
#include <cstring>

#include "stride/config.h"
#include "stride/host/error.h"
#include "stride/host/file_io.h"
#include "stride/vision/color_table.h"
#if STRIDE_ROBOT_WITH_OPENCV
#include "stride/host/image_io.h"
#endif

namespace stride::robot {
namespace {

using host::Error;

std::string lower_extension(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

bool is_frame_file(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".ppm" || ext == ".png" || ext == ".jpg" || ext == ".jpeg";
}

bool is_directory(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

std::vector<std::string> glob_paths(const std::string& pattern) {
  glob_t g{};
  std::vector<std::string> out;
  if (::glob(pattern.c_str(), 0, nullptr, &g) == 0) {
    for (std::size_t k = 0; k < g.gl_pathc; ++k) out.emplace_back(g.gl_pathv[k]);
  }
  ::globfree(&g);
  std::sort(out.begin(), out.end());
  return out;
}

// PPM header tokens: whitespace separated, '#' starts a comment to the end of the line.
bool next_token(const std::string& bytes, std::size_t& pos, std::string& token) {
  token.clear();
  while (pos < bytes.size()) {
    const char c = bytes[pos];
    if (c == '#') {
      while (pos < bytes.size() && bytes[pos] != '\n') ++pos;
    } else if (std::isspace(static_cast<unsigned char>(c)) != 0) {
      ++pos;
    } else {
      break;
    }
  }
  while (pos < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[pos])) == 0 &&
         bytes[pos] != '#') {
    token.push_back(bytes[pos++]);
  }
  return !token.empty();
}

int header_number(const std::string& bytes, std::size_t& pos, const std::string& where,
                  const char* what) {
  std::string token;
  if (!next_token(bytes, pos, token) || token.size() > 6 ||
      !std::all_of(token.begin(), token.end(),
                   [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; })) {
    throw Error(where + ": not a binary PPM (bad " + what + ")");
  }
  return std::stoi(token);
}

std::uint64_t monotonic_us() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000000u +
         static_cast<std::uint64_t>(ts.tv_nsec / 1000);
}

}  // namespace

RgbImage parse_ppm(const std::string& bytes, const std::string& where) {
  if (bytes.size() < 2 || bytes[0] != 'P' || bytes[1] != '6') {
    throw Error(where + ": not a binary PPM (P6)");
  }
  std::size_t pos = 2;
  RgbImage image;
  image.width = header_number(bytes, pos, where, "width");
  image.height = header_number(bytes, pos, where, "height");
  const int maxval = header_number(bytes, pos, where, "maxval");
  if (image.width < 1 || image.height < 1) throw Error(where + ": PPM of zero size");
  if (maxval != 255) {
    throw Error(where + ": PPM maxval " + std::to_string(maxval) + " (only 255 is read)");
  }
  if (pos >= bytes.size() || std::isspace(static_cast<unsigned char>(bytes[pos])) == 0) {
    throw Error(where + ": not a binary PPM (no whitespace before the pixels)");
  }
  ++pos;  // the single whitespace byte before the raster
  const std::size_t want =
      static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3u;
  if (bytes.size() - pos < want) {
    throw Error(where + ": PPM truncated (" + std::to_string(bytes.size() - pos) + " of " +
                std::to_string(want) + " pixel bytes)");
  }
  image.rgb.assign(bytes.begin() + static_cast<std::ptrdiff_t>(pos),
                   bytes.begin() + static_cast<std::ptrdiff_t>(pos + want));
  return image;
}

std::string encode_ppm(const hal::FrameBuffer& frame) {
  std::string out =
      "P6\n" + std::to_string(frame.width) + " " + std::to_string(frame.height) + "\n255\n";
  const std::size_t header = out.size();
  out.resize(header + static_cast<std::size_t>(frame.width) * frame.height * 3u);
  auto* rgb = reinterpret_cast<std::uint8_t*>(&out[header]);
  const std::size_t pixels = static_cast<std::size_t>(frame.width) * frame.height;
  for (std::size_t i = 0; i < pixels; ++i) {
    std::uint8_t* o = rgb + 3 * i;
    switch (frame.format) {
      case hal::PixelFormat::kRgb24: std::memcpy(o, frame.data + 3 * i, 3); break;
      case hal::PixelFormat::kBgr24:
        o[0] = frame.data[3 * i + 2], o[1] = frame.data[3 * i + 1], o[2] = frame.data[3 * i];
        break;
      case hal::PixelFormat::kYuyv: {
        const std::uint8_t* p = frame.data + 4 * (i / 2);
        vision::yuv_to_rgb(p[(i % 2) * 2], p[1], p[3], o);
        break;
      }
    }
  }
  return out;
}

RgbImage load_frame(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".ppm") return parse_ppm(host::read_file(path), path);
#if STRIDE_ROBOT_WITH_OPENCV
  const cv::Mat rgb = host::load_image_rgb(path);
  RgbImage image;
  image.width = rgb.cols;
  image.height = rgb.rows;
  image.rgb.resize(static_cast<std::size_t>(rgb.cols) * static_cast<std::size_t>(rgb.rows) * 3u);
  for (int y = 0; y < rgb.rows; ++y) {
    std::memcpy(
        image.rgb.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(rgb.cols) * 3u,
        rgb.ptr(y), static_cast<std::size_t>(rgb.cols) * 3u);
  }
  return image;
#else
  throw Error(path +
              ": this build reads PPM frames only (no OpenCV); convert them to binary "
              "PPM (P6), e.g. ffmpeg -i IN.png OUT.ppm");
#endif
}

std::vector<std::string> list_frames(const std::string& source, const std::string& flag) {
  std::vector<std::string> frames;
  if (is_directory(source)) {
    for (const std::string& p : glob_paths(source + "/*")) {
      if (is_frame_file(p) && !is_directory(p)) frames.push_back(p);
    }
    if (frames.empty()) {
      throw Error(flag + ": " + source + ": no .ppm, .png or .jpg frames in the directory");
    }
    return frames;
  }
  if (source.find_first_of("*?[") == std::string::npos) {
    struct stat st {};
    if (::stat(source.c_str(), &st) == 0 && S_ISREG(st.st_mode)) return {source};  // one frame
    throw Error(flag + ": " + source +
                ": no such file or directory (give a frame, a directory or a glob)");
  }
  for (const std::string& p : glob_paths(source)) {
    if (!is_directory(p)) frames.push_back(p);
  }
  if (frames.empty()) throw Error(flag + ": " + source + ": no file matches");
  return frames;
}

ImageSequenceCamera::ImageSequenceCamera(const std::string& source, bool loop,
                                         const std::string& flag)
    : loop_(loop) {
  const std::vector<std::string> paths = list_frames(source, flag);
  if (paths.size() > kMaxFrames) {
    throw Error(flag + ": " + source + ": " + std::to_string(paths.size()) + " frames (at most " +
                std::to_string(kMaxFrames) + ")");
  }
  for (const std::string& path : paths) {
    RgbImage image = load_frame(path);
    if (image.width > static_cast<int>(config::kMaxImageWidth) ||
        image.height > static_cast<int>(config::kMaxImageHeight)) {
      throw Error(path + ": " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                  " is larger than the vision's " + std::to_string(config::kMaxImageWidth) + "x" +
                  std::to_string(config::kMaxImageHeight));
    }
    if (frames_.empty()) {
      width_ = image.width;
      height_ = image.height;
    } else if (image.width != width_ || image.height != height_) {
      throw Error(path + ": " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                  ", but " + paths.front() + " is " + std::to_string(width_) + "x" +
                  std::to_string(height_) + " (one size per sequence)");
    }
    frames_.push_back(std::move(image));
  }
}

Status ImageSequenceCamera::grab(hal::FrameBuffer& frame) {
  if (next_ >= frames_.size()) {
    if (!loop_ || frames_.empty()) return Status::kIoError;
    next_ = 0;
  }
  const RgbImage& image = frames_[next_];
  if (frame.data == nullptr || frame.capacity_bytes < image.rgb.size()) {
    return Status::kCapacityExceeded;
  }
  std::memcpy(frame.data, image.rgb.data(), image.rgb.size());
  frame.width = static_cast<std::uint16_t>(image.width);
  frame.height = static_cast<std::uint16_t>(image.height);
  frame.format = hal::PixelFormat::kRgb24;
  frame.timestamp_us = monotonic_us();
  ++next_;
  ++grabbed_;
  return Status::kOk;
}

}  // namespace stride::robot
