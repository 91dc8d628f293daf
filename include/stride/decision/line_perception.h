// From a camera frame to the decision's cues (paper §2 -> §3.4): the seed fill finds the line
// colour's blobs, the largest accepted one is the line, and the line extraction gives, through the
// robot's camera model, the offset, heading and bend the marathon decision takes. The same code
// runs on the robot (V4L2 frames) and in the simulator (rendered frames).
#pragma once

#include <array>
#include <cstdint>

#include "stride/config.h"
#include "stride/decision/marathon_decision.h"
#include "stride/decision/param_ranges.h"
#include "stride/status.h"
#include "stride/vision/camera_model.h"
#include "stride/vision/color_table.h"
#include "stride/vision/image.h"
#include "stride/vision/line_extractor.h"
#include "stride/vision/marker_detector.h"
#include "stride/vision/seed_fill.h"

namespace stride::decision {

/// Tuning of the perception, each in its closed range [min, max]. The defaults are the tuning
/// that runs (data/marathon.yaml holds the same values under `perception:`).
struct PerceptionParams {
  // Centre points the line's fit needs in each half. [2, 240]
  std::int32_t line_min_points = vision::LineParams{}.min_points;
  // A row's run of line pixels goes on across holes this wide, px: under a colour cast the
  // tape's mask is speckled, and the longest unbroken piece would put the row's centre anywhere
  // on the tape. Less than the tape's width anywhere in view. [0, 640]
  std::int32_t line_max_gap_px = vision::LineParams{}.max_gap_px;
  std::uint32_t marker_min_square_px = 150;  // least pixels of a marker square's own colour
                                             // [1, 307200]
  float marker_min_confidence = 0.5f;        // least template correlation of a marker, 0..1 [0, 1]
  // The near and far fits' middles must lie this far apart on the floor for their bend to give
  // a bend and a curvature, m: a line's end close ahead leaves two short fits whose bend is
  // noise (on the HIT-2's view a whole line's fits lie some 0.15 m apart or more). [0, 1]
  float min_bend_span_m = 0.10f;
};

/// Key, field and range of each PerceptionParams field (see param_ranges.h).
template <class P, class F>
if_params_t<P, PerceptionParams> visit_params(P& p, F&& f) {
  f("line_min_points", p.line_min_points, std::int32_t{2}, std::int32_t{240});
  f("line_max_gap_px", p.line_max_gap_px, std::int32_t{0}, std::int32_t{640});
  f("marker_min_square_px", p.marker_min_square_px, std::uint32_t{1}, std::uint32_t{307200});
  f("marker_min_confidence", p.marker_min_confidence, 0.0f, 1.0f);
  f("min_bend_span_m", p.min_bend_span_m, 0.0f, 1.0f);
}

/// kOutOfRange naming the first field outside its range.
Status validate(const PerceptionParams& params);

/// Constant inputs of the perception, set up once.
struct PerceptionConfig {
  const vision::ColorTable* table = nullptr;  // built from `colors`
  const vision::ColorConfig* colors = nullptr;
  std::uint8_t line_color = 0;            // index of the line's colour in `colors`
  vision::CameraIntrinsics intrinsics{};  // of the frames given to perceive_line()
  vision::CameraPose camera{};            // the camera's nominal pose over the floor
  bool detect_markers = false;  // also look for an arrow marker, of these colours' indices
  std::uint8_t marker_dark_color = 0;
  std::uint8_t marker_light_color = 1;
  PerceptionParams params{};
};

/// Scratch memory of one perception, sized once (about 1.3 MB at 640x480: keep it static).
/// The seed fill's work and blob list are the marker detector's, shared.
struct PerceptionWork {
  vision::MarkerWork vision;
  std::array<std::uint8_t, config::kMaxImagePixels> line_mask;
};

/// What one frame showed.
struct Perception {
  LineCue line{};               // for decide()
  vision::LineResult fit{};     // the extraction behind it
  std::int32_t line_blob = -1;  // index in work.vision.blobs of the line's blob; -1: none
  MarkerCue marker{};           // for decide(), when markers are detected
  vision::MarkerResult marker_fit{};
};

/// Checks the configuration: tables and colours set, the line (and marker) colours among them,
/// intrinsics with positive focal lengths (kInvalidArgument otherwise), and the params.
Status validate(const PerceptionConfig& config);

/// Runs the vision on `image` (its size must match the intrinsics') and fills `out`. A frame
/// without an accepted line blob, or whose line does not reach the floor, gives
/// out.line.found == false (not an error); likewise a frame without a marker. A marker's
/// distance is where the ray through its box's centre meets the floor. Errors: kInvalidArgument
/// for a bad image or config,
/// kCapacityExceeded when the seed fill's capacities are exceeded; `out` is then untouched.
Status perceive_line(const PerceptionConfig& config, const vision::ImageView& image,
                     PerceptionWork& work, Perception& out);

}  // namespace stride::decision
