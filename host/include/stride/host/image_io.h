// Loading camera frames for the host tools: PNG, JPEG and PPM through OpenCV, raw YUYV by size,
// each failure one clear Error naming the file and what is wrong.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "stride/host/file_io.h"  // read_file

namespace stride::host {

/// Loads a PNG, JPEG or PPM file as 8-bit RGB (CV_8UC3, R first). Throws Error.
cv::Mat load_image_rgb(const std::string& path);

/// As load_image_rgb, from the file's bytes (`path` names it in errors).
cv::Mat decode_image_rgb(const std::string& data, const std::string& path);

/// Parses "WIDTHxHEIGHT" (both 1..8192) given to `flag`. Throws Error naming the flag.
cv::Size parse_size(const std::string& text, const std::string& flag);

/// Loads a raw YUYV 4:2:2 frame of `size` (exactly width * height * 2 bytes, width even).
std::vector<std::uint8_t> load_yuyv(const std::string& path, cv::Size size);

/// Encodes `image` as PNG (8- or 16-bit grey, or 3-channel BGR) and writes it atomically.
void write_png(const std::string& path, const cv::Mat& image);

}  // namespace stride::host
