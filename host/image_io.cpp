#include "stride/host/image_io.h"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "stride/host/cli.h"
#include "stride/host/file_io.h"

namespace stride::host {

cv::Mat load_image_rgb(const std::string& path) { return decode_image_rgb(read_file(path), path); }

cv::Mat decode_image_rgb(const std::string& data, const std::string& path) {
  const auto starts = [&](const char* magic, std::size_t n) {
    return data.size() >= n && data.compare(0, n, magic, n) == 0;
  };
  const bool png = starts("\x89PNG\r\n\x1a\n", 8), jpeg = starts("\xFF\xD8\xFF", 3);
  const bool ppm = starts("P6", 2) || starts("P3", 2);
  if (!png && !jpeg && !ppm) throw Error(path + ": not a PNG, JPEG or PPM image");
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  cv::Mat bgr;
  {
    const StderrSilenced quiet;  // libpng and libjpeg complain on stderr
    try {
      const cv::Mat buffer(1, static_cast<int>(data.size()), CV_8UC1,
                           const_cast<char*>(data.data()));
      bgr = cv::imdecode(buffer, cv::IMREAD_COLOR);
    } catch (const cv::Exception&) {
      bgr.release();
    }
  }
  if (bgr.empty()) throw Error(path + ": corrupt or truncated image");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

cv::Size parse_size(const std::string& text, const std::string& flag) {
  std::istringstream in(text);
  int w = 0, h = 0;
  char x = 0;
  if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || !in.eof() || w < 1 || h < 1 || w > 8192 ||
      h > 8192) {
    throw Error(flag + ": expected WIDTHxHEIGHT (e.g. 640x480), got '" + text + "'");
  }
  return {w, h};
}

std::vector<std::uint8_t> load_yuyv(const std::string& path, cv::Size size) {
  if (size.width % 2 != 0) throw Error(path + ": YUYV width must be even");
  const std::string data = read_file(path);
  const std::size_t want =
      static_cast<std::size_t>(size.width) * static_cast<std::size_t>(size.height) * 2u;
  if (data.size() != want) {
    throw Error(path + ": YUYV " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                " needs " + std::to_string(want) + " bytes, file has " +
                std::to_string(data.size()));
  }
  return {data.begin(), data.end()};
}

void write_png(const std::string& path, const cv::Mat& image) {
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(".png", image, bytes)) throw Error(path + ": PNG encoding failed");
  write_file_atomically(path, std::string(bytes.begin(), bytes.end()));
}

}  // namespace stride::host
