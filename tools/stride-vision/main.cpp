// stride-vision: the vision of paper §2 on image files (docs/tools.md, `stride-vision`).
//   classify | segment | goal | line | calibrate | marker
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "stride/host/auto_calibrate.h"
#include "stride/host/camera_config.h"
#include "stride/host/cli.h"
#include "stride/host/color_config.h"
#include "stride/host/data_dir.h"
#include "stride/host/image_io.h"
#include "stride/host/marker_finder.h"
#include "stride/math/se2.h"
#include "stride/vision/color_space.h"
#include "stride/vision/color_table.h"
#include "stride/vision/goal_finder.h"
#include "stride/vision/line_extractor.h"
#include "stride/vision/marker_detector.h"
#include "stride/vision/seed_fill.h"

namespace {

using nlohmann::ordered_json;
using stride::host::Error;
namespace sv = stride::vision;

using stride::host::round_to;

std::size_t at(int y, int width, int x) {
  return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
         static_cast<std::size_t>(x);
}

// A frame in memory with the core's view of it.
struct Frame {
  cv::Mat rgb;                     // RGB24 (empty for YUYV input)
  std::vector<std::uint8_t> yuyv;  // raw YUYV (empty for RGB input)
  sv::ImageView view;
  int width = 0, height = 0;
};

Frame load_frame(const std::string& path, const std::string& yuyv_size) {
  Frame f;
  if (!yuyv_size.empty()) {
    const cv::Size size = stride::host::parse_size(yuyv_size, "--yuyv");
    f.yuyv = stride::host::load_yuyv(path, size);
    f.width = size.width, f.height = size.height;
    f.view = {f.yuyv.data(), f.width, f.height, f.width * 2, sv::PixelFormat::kYuyv};
  } else {
    f.rgb = stride::host::load_image_rgb(path);
    f.width = f.rgb.cols, f.height = f.rgb.rows;
    f.view = {f.rgb.data, f.width, f.height, static_cast<int>(f.rgb.step[0]),
              sv::PixelFormat::kRgb24};
  }
  if (static_cast<std::size_t>(f.width) > stride::config::kMaxImageWidth ||
      static_cast<std::size_t>(f.height) > stride::config::kMaxImageHeight) {
    throw Error(path + ": " + std::to_string(f.width) + "x" + std::to_string(f.height) +
                " is larger than the vision's " + std::to_string(stride::config::kMaxImageWidth) +
                "x" + std::to_string(stride::config::kMaxImageHeight));
  }
  return f;
}

// RGB copy of any frame (for overlays).
cv::Mat frame_rgb(const Frame& f) {
  if (!f.rgb.empty()) return f.rgb;
  cv::Mat rgb(f.height, f.width, CV_8UC3);
  for (int y = 0; y < f.height; ++y) {
    for (int x = 0; x < f.width; x += 2) {
      const std::uint8_t* p = f.yuyv.data() + at(y, f.width, x) * 2;
      sv::yuv_to_rgb(p[0], p[1], p[3], rgb.ptr<std::uint8_t>(y) + 3 * x);
      sv::yuv_to_rgb(p[2], p[1], p[3], rgb.ptr<std::uint8_t>(y) + 3 * (x + 1));
    }
  }
  return rgb;
}

sv::ColorTable build_table(const stride::host::ColorConfigFile& cfg, const std::string& path) {
  sv::ColorTable table;
  stride::host::make_color_table(cfg, path, table);
  return table;
}

// Class masks of the whole frame (host convenience: the core itself works row by row).
std::vector<std::uint32_t> classify_frame(const sv::ColorTable& table, const Frame& f) {
  std::vector<std::uint32_t> masks(at(f.height, f.width, 0));
  for (int y = 0; y < f.height; ++y) {
    sv::classify_row(table, f.view, y, masks.data() + at(y, f.width, 0));
  }
  return masks;
}

std::vector<std::uint8_t> color_mask(const std::vector<std::uint32_t>& masks, std::uint32_t bit) {
  std::vector<std::uint8_t> out(masks.size());
  for (std::size_t k = 0; k < masks.size(); ++k) out[k] = (masks[k] & bit) != 0 ? 1 : 0;
  return out;
}

sv::BlobList segment_frame(const sv::ColorTable& table, const stride::host::ColorConfigFile& cfg,
                           const Frame& f, const std::string& image_path) {
  auto work = std::make_unique<sv::SeedFillWork>();
  auto blobs = std::make_unique<sv::BlobList>();
  const stride::Status status = sv::seed_fill(table, cfg.config, f.view, *work, *blobs);
  if (status == stride::Status::kCapacityExceeded) {
    throw Error(image_path + ": too many blobs or runs for the core's capacities (" +
                std::to_string(stride::config::kMaxBlobs) + " blobs, " +
                std::to_string(stride::config::kMaxRuns) + " runs)");
  }
  if (!ok(status)) throw Error(image_path + ": the seed fill rejected the image");
  return *blobs;
}

// Blobs in the contract's order: colour, n_high descending, y0, x0.
std::vector<sv::Blob> sorted_blobs(const sv::BlobList& list) {
  std::vector<sv::Blob> v(list.blobs.begin(), list.blobs.begin() + static_cast<long>(list.count));
  std::stable_sort(v.begin(), v.end(), [](const sv::Blob& a, const sv::Blob& b) {
    if (a.color != b.color) return a.color < b.color;
    if (a.n_high != b.n_high) return a.n_high > b.n_high;
    if (a.y0 != b.y0) return a.y0 < b.y0;
    return a.x0 < b.x0;
  });
  return v;
}

// The largest accepted blob of colour `color`, or nullptr.
const sv::Blob* largest_accepted(const std::vector<sv::Blob>& blobs, std::size_t color) {
  for (const sv::Blob& b : blobs) {
    if (b.color == color && b.accepted) return &b;  // sorted: the first is the largest
  }
  return nullptr;
}

ordered_json point(float x, float y) { return {round_to(x, 2), round_to(y, 2)}; }

// ---- classify -------------------------------------------------------------------------------
void run_classify(const std::string& colors, const std::string& image, const std::string& yuyv,
                  const std::string& mask_path, const std::string& box) {
  const auto cfg = stride::host::load_color_config(colors);
  const auto table = build_table(cfg, colors);
  const Frame f = load_frame(image, yuyv);
  const auto masks = classify_frame(table, f);
  const std::size_t n = cfg.names.size();
  const int shift = box == "seed" ? 16 : 0;
  cv::Mat out(f.height, f.width, n <= 8 ? CV_8UC1 : CV_16UC1);
  std::vector<long> pixels(n, 0);
  for (int y = 0; y < f.height; ++y) {
    for (int x = 0; x < f.width; ++x) {
      const std::uint32_t bits = (masks[at(y, f.width, x)] >> shift) & 0xFFFFu;
      for (std::size_t j = 0; j < n; ++j) pixels[j] += (bits >> j) & 1u;
      if (n <= 8) {
        out.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(bits);
      } else {
        out.at<std::uint16_t>(y, x) = static_cast<std::uint16_t>(bits);
      }
    }
  }
  stride::host::write_png(mask_path, out);
  ordered_json j;
  j["width"] = f.width;
  j["height"] = f.height;
  j["colors"] = ordered_json::array();
  for (std::size_t k = 0; k < n; ++k)
    j["colors"].push_back({{"name", cfg.names[k]}, {"pixels", pixels[k]}});
  stride::host::print_json(j);
}

// ---- segment --------------------------------------------------------------------------------
void run_segment(const std::string& colors, const std::string& image, const std::string& yuyv,
                 const std::string& overlay, double alpha) {
  const auto cfg = stride::host::load_color_config(colors);
  const auto table = build_table(cfg, colors);
  const Frame f = load_frame(image, yuyv);
  const auto blobs = sorted_blobs(segment_frame(table, cfg, f, image));
  ordered_json j;
  j["width"] = f.width;
  j["height"] = f.height;
  j["blobs"] = ordered_json::array();
  for (const sv::Blob& b : blobs) {
    ordered_json o;
    o["color"] = cfg.names[b.color];
    o["n_high"] = b.n_high;
    o["n_low"] = b.n_low;
    o["lambda"] = round_to(b.lambda, 4);
    o["accepted"] = b.accepted;
    o["bbox"] = {b.x0, b.y0, b.x1, b.y1};
    o["centroid"] = {round_to(static_cast<double>(b.sum_x) / b.n_high, 3),
                     round_to(static_cast<double>(b.sum_y) / b.n_high, 3)};
    o["moments"] = {
        {"mu20_px2", round_to(b.mu20_px2, 2)},
        {"mu02_px2", round_to(b.mu02_px2, 2)},
        {"mu11_px2", round_to(b.mu11_px2, 2)},
        {"orientation_deg", round_to(b.orientation_rad * 180.0 / stride::math::kPiDouble, 2)}};
    j["blobs"].push_back(o);
  }
  if (!overlay.empty()) {
    cv::Mat bgr;
    cv::cvtColor(frame_rgb(f), bgr, cv::COLOR_RGB2BGR);
    const auto masks = classify_frame(table, f);
    static const cv::Scalar kPalette[] = {{0, 255, 255}, {255, 0, 255}, {255, 255, 0}, {0, 255, 0},
                                          {255, 128, 0}, {0, 128, 255}, {128, 0, 255}, {255, 0, 0}};
    for (const sv::Blob& b : blobs) {
      // The floor is the background the other classes are seen against: left as it is.
      if (!b.accepted || cfg.names[b.color] == "floor") continue;
      const cv::Scalar colour = kPalette[b.color % 8];
      // Blend the blob's colour over its pixels inside its box (alpha: the colour's share, the
      // image keeps the rest), then frame it and mark the centroid.
      for (int y = b.y0; y <= b.y1; ++y) {
        for (int x = b.x0; x <= b.x1; ++x) {
          if ((masks[at(y, f.width, x)] & sv::grow_bit(b.color)) == 0) {
            continue;
          }
          cv::Vec3b& p = bgr.at<cv::Vec3b>(y, x);
          for (int c = 0; c < 3; ++c) {
            p[c] = cv::saturate_cast<std::uint8_t>((1.0 - alpha) * p[c] + alpha * colour[c]);
          }
        }
      }
      cv::rectangle(bgr, cv::Point(b.x0, b.y0), cv::Point(b.x1, b.y1), colour, 1);
      cv::circle(
          bgr,
          cv::Point(static_cast<int>(std::lround(b.cx_px)), static_cast<int>(std::lround(b.cy_px))),
          3, colour, -1);
      cv::putText(bgr, cfg.names[b.color], cv::Point(b.x0, std::max(10, b.y0 - 3)),
                  cv::FONT_HERSHEY_SIMPLEX, 0.4, colour, 1);
    }
    stride::host::write_png(overlay, bgr);
  }
  stride::host::print_json(j);
}

// ---- goal -----------------------------------------------------------------------------------
void run_goal(const std::string& colors, const std::string& image, const std::string& color) {
  const auto cfg = stride::host::load_color_config(colors);
  const std::size_t index = cfg.index_of(color, "--color");
  const auto table = build_table(cfg, colors);
  const Frame f = load_frame(image, "");
  const auto blobs = sorted_blobs(segment_frame(table, cfg, f, image));
  ordered_json j;
  const sv::Blob* blob = largest_accepted(blobs, index);
  sv::GoalResult goal;
  if (blob != nullptr) {
    const auto mask = color_mask(classify_frame(table, f), sv::grow_bit(index));
    const sv::MaskView view{mask.data(), f.width, f.height, f.width};
    int sx = static_cast<int>(std::lround(blob->cx_px)),
        sy = static_cast<int>(std::lround(blob->cy_px));
    // The seed point: the centroid, or the nearest pixel well inside the blob (all eight
    // neighbours inside) when the centroid falls in a hole (e.g. a marker's arrow).
    const auto interior = [&](int x, int y) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (!view.at(x + dx, y + dy)) return false;
        }
      }
      return true;
    };
    if (!interior(sx, sy)) {
      bool found = false;
      for (int r = 1; r < 200 && !found; ++r) {
        for (int dy = -r; dy <= r && !found; ++dy) {
          for (int dx = -r; dx <= r && !found; ++dx) {
            if (std::max(std::abs(dx), std::abs(dy)) != r || !interior(sx + dx, sy + dy)) continue;
            sx += dx, sy += dy, found = true;
          }
        }
      }
      if (!found) sx = blob->seed_x, sy = blob->seed_y;
    }
    if (!ok(sv::find_goal(view, sx, sy, sv::GoalParams{}, goal))) goal.found = false;
  }
  j["found"] = goal.found;
  if (goal.found) {
    j["seed"] = point(goal.seed.x, goal.seed.y);
    j["corners"] = {{"ul", point(goal.ul.x, goal.ul.y)},
                    {"ur", point(goal.ur.x, goal.ur.y)},
                    {"ll", point(goal.ll.x, goal.ll.y)},
                    {"lr", point(goal.lr.x, goal.lr.y)}};
  } else {
    j["seed"] = nullptr;
    j["corners"] = nullptr;
  }
  stride::host::print_json(j);
}

// ---- line -----------------------------------------------------------------------------------
ordered_json image_fit(const sv::ImageLineFit& fit) {
  return {{"u0_px", round_to(fit.u0_px, 2)},
          {"du_dv", round_to(fit.du_dv, 4)},
          {"v_range_px", {fit.v_min_px, fit.v_max_px}},
          {"points", fit.points}};
}

void run_line(const std::string& colors, const std::string& image, const std::string& color,
              const std::string& camera) {
  const auto cfg = stride::host::load_color_config(colors);
  const std::size_t index = cfg.index_of(color, "--color");
  std::unique_ptr<stride::host::CameraConfig> cam;
  if (!camera.empty()) {
    cam = std::make_unique<stride::host::CameraConfig>(stride::host::load_camera_config(camera));
  }
  const auto table = build_table(cfg, colors);
  const Frame f = load_frame(image, "");
  const auto blobs = sorted_blobs(segment_frame(table, cfg, f, image));
  const sv::Blob* blob = largest_accepted(blobs, index);
  sv::LineResult line;
  sv::CameraIntrinsics intrinsics;
  sv::CameraPose pose;
  if (blob != nullptr) {
    const auto mask = color_mask(classify_frame(table, f), sv::grow_bit(index));
    const sv::MaskView view{mask.data(), f.width, f.height, f.width};
    sv::LineCamera lc;
    if (cam) {
      intrinsics = cam->scaled_to(f.width, f.height);
      pose = cam->pose();
      lc = {&intrinsics, &pose};
    }
    if (!ok(sv::extract_line(view, *blob, sv::LineParams{}, lc, line))) line.found = false;
  }
  ordered_json j;
  j["found"] = line.found;
  if (line.found) {
    j["n_high"] = blob->n_high;
    j["bbox"] = {blob->x0, blob->y0, blob->x1, blob->y1};
    j["near"] = image_fit(line.near_fit);
    j["far"] = image_fit(line.far_fit);
    if (cam) {
      j["on_ground"] = line.on_ground;
      if (line.on_ground) {
        j["d_m"] = round_to(line.d_m, 4);
        j["heading_deg"] = round_to(line.heading_deg, 2);
        j["alpha_deg"] = round_to(line.alpha_deg, 2);
      } else {
        j["d_m"] = nullptr;
        j["heading_deg"] = nullptr;
        j["alpha_deg"] = nullptr;
      }
    }
  }
  stride::host::print_json(j);
}

// ---- calibrate ------------------------------------------------------------------------------
struct Roi {
  int x, y, w, h;
};

Roi parse_roi(const std::string& text, const cv::Mat& image) {
  std::istringstream in(text);
  Roi r{};
  char c1 = 0, c2 = 0, c3 = 0;
  if (!(in >> r.x >> c1 >> r.y >> c2 >> r.w >> c3 >> r.h) || c1 != ',' || c2 != ',' || c3 != ',' ||
      !in.eof()) {
    throw Error("--roi: expected X,Y,W,H (pixels), got '" + text + "'");
  }
  // Compared as w > cols - x, not x + w > cols: the sum of two large ints overflows.
  if (r.x < 0 || r.y < 0 || r.w < 1 || r.h < 1 || r.x >= image.cols || r.y >= image.rows ||
      r.w > image.cols - r.x || r.h > image.rows - r.y) {
    throw Error("--roi: " + text + " does not lie inside the " + std::to_string(image.cols) + "x" +
                std::to_string(image.rows) + " image");
  }
  return r;
}

int clamp255(int v) { return std::min(255, std::max(0, v)); }

void draw_histogram(cv::Mat& canvas, int top, const std::vector<double>& hist, const char* label,
                    std::pair<int, int> seed, std::pair<int, int> grow, bool circular) {
  const int left = 40, height = 120, scale = 3;
  const double peak = std::max(1.0, *std::max_element(hist.begin(), hist.end()));
  const auto shade = [&](std::pair<int, int> r, const cv::Scalar& colour) {
    const auto span = [&](int a, int b) {
      cv::rectangle(canvas, cv::Point(left + a * scale, top),
                    cv::Point(left + (b + 1) * scale - 1, top + height), colour, -1);
    };
    if (circular && r.first > r.second) {
      span(r.first, 255);
      span(0, r.second);
    } else {
      span(r.first, r.second);
    }
  };
  shade(grow, cv::Scalar(235, 225, 200));
  shade(seed, cv::Scalar(200, 235, 200));
  for (int v = 0; v < 256; ++v) {
    const int bar =
        static_cast<int>(std::lround(hist[static_cast<std::size_t>(v)] * height / peak));
    if (bar > 0) {
      cv::rectangle(canvas, cv::Point(left + v * scale, top + height - bar),
                    cv::Point(left + v * scale + scale - 1, top + height), cv::Scalar(60, 60, 60),
                    -1);
    }
  }
  cv::rectangle(canvas, cv::Point(left, top), cv::Point(left + 256 * scale, top + height),
                cv::Scalar(0, 0, 0), 1);
  cv::putText(canvas, label, cv::Point(8, top + height / 2), cv::FONT_HERSHEY_SIMPLEX, 0.6,
              cv::Scalar(0, 0, 0), 1);
  for (int t = 0; t <= 256; t += 64) {
    cv::putText(canvas, std::to_string(std::min(t, 255)),
                cv::Point(left + t * scale - 8, top + height + 14), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(0, 0, 0), 1);
  }
}

// Where a calibration's YAML goes: inside the JSON report (neither set), to `out` (the report
// names it), or alone on stdout instead of the report (`yaml`, docs/tools.md).
struct CalibrationOutput {
  std::string out;
  bool yaml = false;
};

// Prints the report `j` with the YAML placed as `where` asks.
void print_calibration(ordered_json j, const std::string& yaml, const CalibrationOutput& where) {
  if (where.yaml) {
    std::cout << yaml;
    return;
  }
  if (where.out.empty()) {
    j["yaml"] = yaml;
  } else {
    stride::host::write_file_atomically(where.out, yaml);
    j["out"] = where.out;
  }
  stride::host::print_json(j);
}

void run_calibrate(const std::string& image, const std::string& roi_text, const std::string& name,
                   const std::string& plot, const CalibrationOutput& where) {
  if (name.empty() || name.find_first_of(" :#{}[],\n\t") != std::string::npos) {
    throw Error("--name: must be a non-empty word without spaces or YAML punctuation");
  }
  const cv::Mat rgb = stride::host::load_image_rgb(image);
  const Roi roi = parse_roi(roi_text, rgb);
  std::vector<double> hh(256, 0), hs(256, 0), hi(256, 0);
  for (int y = roi.y; y < roi.y + roi.h; ++y) {
    const std::uint8_t* p = rgb.ptr<std::uint8_t>(y) + 3 * roi.x;
    for (int x = 0; x < roi.w; ++x, p += 3) {
      const sv::Hsi v = sv::rgb_to_hsi(p[0], p[1], p[2]);
      ++hh[v.h], ++hs[v.s], ++hi[v.i];
    }
  }
  const auto s_seed = stride::host::histogram_range(hs, 0.80),
             s_grow = stride::host::histogram_range(hs, 0.98);
  const auto i_seed = stride::host::histogram_range(hi, 0.80),
             i_grow = stride::host::histogram_range(hi, 0.98);
  const int s_median = stride::host::histogram_range(hs, 0.0).first;
  sv::ColorSpec spec;
  constexpr int kMargin = 8;  // widen the grow box beyond the ROI's own 98 %
  spec.kind = s_median >= stride::host::kChromaticMedianS ? sv::ColorKind::kChromatic
                                                          : sv::ColorKind::kAchromatic;
  std::pair<int, int> h_seed{0, 255}, h_grow{0, 255};
  if (spec.kind == sv::ColorKind::kChromatic) {
    h_seed = stride::host::hue_arc(hh, 0.80);
    h_grow = stride::host::hue_arc(hh, 0.98);
    const int len = (h_grow.second - h_grow.first + 256) % 256 + 1;
    if (len + 2 * kMargin < 256) {
      h_grow = {(h_grow.first - kMargin + 256) % 256, (h_grow.second + kMargin) % 256};
    } else {
      h_grow = {0, 255};
    }
  }
  spec.seed = {static_cast<std::uint8_t>(h_seed.first), static_cast<std::uint8_t>(h_seed.second),
               static_cast<std::uint8_t>(s_seed.first), static_cast<std::uint8_t>(s_seed.second),
               static_cast<std::uint8_t>(i_seed.first), static_cast<std::uint8_t>(i_seed.second)};
  spec.grow = {static_cast<std::uint8_t>(h_grow.first),
               static_cast<std::uint8_t>(h_grow.second),
               static_cast<std::uint8_t>(clamp255(s_grow.first - kMargin)),
               static_cast<std::uint8_t>(clamp255(s_grow.second + kMargin)),
               static_cast<std::uint8_t>(clamp255(i_grow.first - kMargin)),
               static_cast<std::uint8_t>(clamp255(i_grow.second + kMargin))};
  if (!sv::box_inside(spec.seed, spec.grow)) spec.grow.h_min = 0, spec.grow.h_max = 255;
  if (!plot.empty()) {
    cv::Mat canvas(3 * 150 + 40, 40 + 256 * 3 + 20, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::putText(canvas, "H, S, I of " + name + " (seed green, grow blue)", cv::Point(40, 22),
                cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0), 1);
    draw_histogram(canvas, 35, hh, "H", {spec.seed.h_min, spec.seed.h_max},
                   {spec.grow.h_min, spec.grow.h_max}, true);
    draw_histogram(canvas, 35 + 150, hs, "S", {spec.seed.s_min, spec.seed.s_max},
                   {spec.grow.s_min, spec.grow.s_max}, false);
    draw_histogram(canvas, 35 + 300, hi, "I", {spec.seed.i_min, spec.seed.i_max},
                   {spec.grow.i_min, spec.grow.i_max}, false);
    stride::host::write_png(plot, canvas);
  }
  const auto box = [](const sv::HsiBox& b) {
    return ordered_json{
        {"h", {b.h_min, b.h_max}}, {"s", {b.s_min, b.s_max}}, {"i", {b.i_min, b.i_max}}};
  };
  ordered_json j;
  j["name"] = name;
  j["pixels"] = roi.w * roi.h;
  j["kind"] = spec.kind == sv::ColorKind::kChromatic ? "chromatic" : "achromatic";
  j["seed"] = box(spec.seed);
  j["grow"] = box(spec.grow);
  print_calibration(j, stride::host::color_entry_yaml(name, spec), where);
}

// Colours calibrated on the spot: the whole configuration from frames of the robot standing on
// the line (auto_calibrate.h); `base` gives what the frames cannot (marker colours unseen).
void run_calibrate_auto(const std::vector<std::string>& images, const std::string& base_path,
                        const CalibrationOutput& where) {
  const auto base = stride::host::load_color_config(base_path);
  std::vector<stride::host::CalibrationFrame> frames;
  for (const std::string& path : images) {
    frames.push_back({load_frame(path, "").rgb, path});
  }
  const stride::host::AutoCalibration result = stride::host::auto_calibrate(frames, base);
  std::string comment = "Colours calibrated on the spot by `stride-vision calibrate --auto` from";
  for (const std::string& path : images) comment += "\n  " + path;
  print_calibration(result.report, stride::host::color_config_yaml(result.colors, comment), where);
}

// ---- marker ---------------------------------------------------------------------------------
void run_marker(const std::string& colors, const std::string& image) {
  const auto cfg = stride::host::load_color_config(colors);
  const Frame f = load_frame(image, "");
  const sv::MarkerResult m = stride::host::find_marker(cfg, f.view, colors, image);
  ordered_json j;
  j["found"] = m.found;
  if (m.found) {
    j["direction"] = sv::to_string(m.direction);
    j["bbox"] = {m.x0, m.y0, m.x1, m.y1};
    j["confidence"] = round_to(m.confidence, 3);
    j["polarity"] = m.light_arrow ? "light_arrow" : "dark_arrow";
  } else {
    j["direction"] = nullptr;
    j["bbox"] = nullptr;
    j["confidence"] = round_to(m.confidence, 3);
  }
  stride::host::print_json(j);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Stride vision: HSI colour classes, seed fill, goal, line and marker",
               "stride-vision"};
  app.require_subcommand(1);
  std::string colors, image, yuyv, mask, box = "grow", overlay, color, camera, roi, name, plot;

  auto* classify = app.add_subcommand("classify", "write the colour-class mask of an image");
  classify->add_option("--colors", colors, "colour configuration YAML")->required();
  classify->add_option("--image", image, "PNG, JPEG, PPM (or raw YUYV with --yuyv)")->required();
  classify->add_option("--mask", mask, "output PNG (8-bit up to 8 colours, else 16-bit)")
      ->required();
  classify->add_option("--box", box, "grow (default) or seed")
      ->check(CLI::IsMember({"grow", "seed"}));
  classify->add_option("--yuyv", yuyv, "the image is raw YUYV 4:2:2 of WIDTHxHEIGHT");
  classify->callback([&] { run_classify(colors, image, yuyv, mask, box); });

  auto* segment = app.add_subcommand("segment", "list the blobs of the seed fill");
  segment->add_option("--colors", colors, "colour configuration YAML")->required();
  segment->add_option("--image", image, "PNG, JPEG, PPM (or raw YUYV with --yuyv)")->required();
  double alpha = 0.5;
  segment->add_option("--overlay", overlay,
                      "blend the accepted blobs over the image, the floor left unpainted (PNG)");
  segment->add_option("--alpha", alpha, "--overlay: the classes' share of a blended pixel")
      ->check(stride::host::FiniteRange(0.0, 1.0));
  segment->add_option("--yuyv", yuyv, "the image is raw YUYV 4:2:2 of WIDTHxHEIGHT");
  segment->callback([&] { run_segment(colors, image, yuyv, overlay, alpha); });

  auto* goal = app.add_subcommand("goal", "find the rectangle (goal) of a colour");
  goal->add_option("--colors", colors, "colour configuration YAML")->required();
  goal->add_option("--image", image, "PNG, JPEG or PPM")->required();
  goal->add_option("--color", color, "colour name")->required();
  goal->callback([&] { run_goal(colors, image, color); });

  auto* line = app.add_subcommand("line", "fit the marathon line of a colour");
  line->add_option("--colors", colors, "colour configuration YAML")->required();
  line->add_option("--image", image, "PNG, JPEG or PPM")->required();
  line->add_option("--color", color, "colour name")->required();
  line->add_option("--camera", camera, "camera model YAML (data/cameras/*.yaml)");
  line->callback([&] { run_line(colors, image, color, camera); });

  auto* calibrate = app.add_subcommand(
      "calibrate", "make a colour entry from an ROI, or (--auto) a whole configuration");
  std::vector<std::string> images;
  CalibrationOutput where;
  std::string base = stride::host::data_path("colors/marathon.yaml");
  bool automatic = false;
  calibrate->add_option("--image", images, "PNG, JPEG or PPM (--auto: one or more)")->required();
  auto* roi_option = calibrate->add_option("--roi", roi, "X,Y,W,H in pixels");
  auto* name_option = calibrate->add_option("--name", name, "colour name");
  auto* plot_option = calibrate->add_option("--plot", plot, "draw the H, S, I histograms (PNG)");
  auto* auto_flag = calibrate->add_flag(
      "--auto", automatic,
      "find the line, floor and marker in frames of the robot standing on the line at the start");
  auto* out_option = calibrate->add_option(
      "--out", where.out,
      "write the YAML here (the colour entry, or with --auto the configuration); the JSON "
      "report names it");
  calibrate
      ->add_flag("--yaml", where.yaml, "print the YAML alone on stdout instead of the JSON report")
      ->excludes(out_option);
  auto* base_option = calibrate->add_option(
      "--colors", base,
      "--auto: connectivity, min_blob, lambda table and unseen marker colours from this "
      "(default data/colors/marathon.yaml)");
  auto_flag->excludes(roi_option)->excludes(name_option)->excludes(plot_option);
  calibrate->callback([&] {
    if (automatic) {
      run_calibrate_auto(images, base, where);
      return;
    }
    if (base_option->count() > 0) throw CLI::ValidationError("--colors", "needs --auto");
    if (roi_option->count() == 0) throw CLI::RequiredError("--roi");
    if (name_option->count() == 0) throw CLI::RequiredError("--name");
    if (images.size() != 1) throw CLI::ValidationError("--image", "one image without --auto");
    run_calibrate(images[0], roi, name, plot, where);
  });

  auto* marker = app.add_subcommand("marker", "find a marathon arrow marker");
  marker->add_option("--colors", colors, "colour configuration YAML")->required();
  marker->add_option("--image", image, "PNG, JPEG or PPM")->required();
  marker->callback([&] { run_marker(colors, image); });

  return stride::host::run_tool(app, argc, argv);
}
