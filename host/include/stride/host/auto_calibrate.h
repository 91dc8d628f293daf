// Colours calibrated on the spot (docs/tools.md, `stride-vision calibrate --auto`): from frames
// of the robot standing on the line at the start, the line (the elongated region unlike the
// floor that runs up the image from the bottom centre), the floor and, where a frame shows one
// at the line's end, the arrow marker's dark and light parts, as a whole colour configuration
// whose boxes hold every frame's pixels of each part. H, S and I are the core's
// (stride/vision/color_space.h), and the result is checked on every frame with the core's own
// colour table and seed fill.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "stride/host/color_config.h"

namespace stride::host {

/// Smallest [lo, hi] holding `fraction` of a 256-bin histogram, trimming both tails equally.
std::pair<int, int> histogram_range(const std::vector<double>& hist, double fraction);

/// Shortest arc of the hue circle holding `fraction` of a 256-bin hue histogram:
/// [start, end], mod 256 (start > end when it wraps through 0).
std::pair<int, int> hue_arc(const std::vector<double>& hist, double fraction);

/// Least median saturation of a colour calibrated as chromatic (hue-restricted).
constexpr int kChromaticMedianS = 50;

/// One frame to calibrate from: 8-bit RGB (CV_8UC3, R first) and the name errors give it.
struct CalibrationFrame {
  cv::Mat rgb;
  std::string name;
};

/// The calibration: the configuration (line, floor, marker_dark, marker_light in that order;
/// the markers only when a frame shows one or `base` has them) and what was found and chosen.
struct AutoCalibration {
  ColorConfigFile colors;
  nlohmann::ordered_json report;
};

/// Calibrates from `frames`. `base` gives connectivity, min_blob and the lambda table, and the
/// marker colours when no frame shows a marker. A frame without a line adds its floor only.
/// Throws Error naming the frame for one the core cannot take (larger than 640x480, not 8-bit
/// RGB), and when no frame shows a line.
AutoCalibration auto_calibrate(const std::vector<CalibrationFrame>& frames,
                               const ColorConfigFile& base);

/// A whole colour configuration as YAML (docs/formats.md), each line of `comment` a # line.
std::string color_config_yaml(const ColorConfigFile& colors, const std::string& comment);

}  // namespace stride::host
