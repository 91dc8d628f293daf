#include "stride/decision/line_perception.h"

#include <algorithm>

#include "stride/math/se2.h"

namespace stride::decision {
namespace {

// Grow mask of one colour inside the blob's box (the only part extract_line reads), from the
// seed fill's runs: the frame is classified once.
void fill_line_mask(const PerceptionConfig& config, const vision::ImageView& image,
                    const vision::Blob& blob, PerceptionWork& work) {
  vision::paint_color_mask(work.vision.fill, work.vision.blobs, config.line_color, blob.x0, blob.y0,
                           blob.x1, blob.y1, work.line_mask.data(), image.width_px);
}

// Floor distance ahead of an image fit's point on row `v`.
bool fit_range_at_m(const PerceptionConfig& config, const vision::ImageLineFit& fit, float v,
                    float& x_m) {
  Eigen::Vector2f ground;
  if (!vision::pixel_to_ground(config.intrinsics, config.camera, fit.u0_px + fit.du_dv * v, v,
                               ground)) {
    return false;
  }
  x_m = ground.x();
  return true;
}

// Floor distance ahead of the middle row of an image fit.
bool fit_range_m(const PerceptionConfig& config, const vision::ImageLineFit& fit, float& x_m) {
  return fit_range_at_m(config, fit, 0.5f * (fit.v_min_px + fit.v_max_px), x_m);
}

// The line where the robot stands. The camera sees the line from some 0.3 m ahead, and a
// straight fit there, carried back to the robot, misses a bend's sag: on an arc of curvature k
// seen around x_n the straight fit's intercept lies k x_n^2 / 2 off and its direction k x_n
// ahead. The bend (near to far fit) gives k; the cue is taken on that arc at x = 0. Fits nearer
// together than min_bend_span_m give no bend at all: on a piece that short (a line's end close
// ahead, or its start at the view's far edge) the fits take in the tape's end, whose rows'
// centres run straight up the image whatever the tape's direction.
LineCue cue_at_robot(const PerceptionConfig& config, const vision::LineResult& fit) {
  LineCue cue;
  cue.found = true;
  cue.offset_m = fit.near_ground.y0_m;
  cue.heading_rad = math::deg_to_rad(fit.heading_deg);
  float x_near = 0.0f, x_far = 0.0f;
  if (!fit_range_m(config, fit.near_fit, x_near) || !fit_range_m(config, fit.far_fit, x_far)) {
    return cue;
  }
  cue.near_m = x_near;
  cue.short_piece = x_far - x_near <= config.params.min_bend_span_m;
  if (!cue.short_piece) {
    cue.curve_rad = math::deg_to_rad(fit.alpha_deg);
    const float curvature = cue.curve_rad / (x_far - x_near);
    cue.curvature_per_m = curvature;
    cue.offset_m += 0.5f * curvature * x_near * x_near;
    cue.heading_rad -= curvature * x_near;
  }
  return cue;
}

// Floor distance ahead of the far fit's top row: where the line ends in view (0: off the floor).
float far_end_m(const PerceptionConfig& config, const vision::LineResult& fit) {
  float x_m = 0.0f;
  return fit_range_at_m(config, fit.far_fit, fit.far_fit.v_min_px, x_m) ? x_m : 0.0f;
}

// Where the line's far end leaves the image: its top edge, or a side in the blob's upper half
// (then it goes on past the view); else its end is in view.
enum class ViewExit : std::uint8_t { kNone, kTop, kSide };

ViewExit view_exit(const vision::ImageView& image, const vision::Blob& blob,
                   const PerceptionWork& work) {
  if (blob.y0 == 0) return ViewExit::kTop;
  const int right = image.width_px - 1;
  if (blob.x0 > 0 && blob.x1 < right) return ViewExit::kNone;
  const auto width = static_cast<std::size_t>(image.width_px);
  for (int y = blob.y0; y <= (blob.y0 + blob.y1) / 2; ++y) {
    const std::uint8_t* row = work.line_mask.data() + static_cast<std::size_t>(y) * width;
    if ((blob.x0 == 0 && row[0] != 0) || (blob.x1 == right && row[right] != 0)) {
      return ViewExit::kSide;
    }
  }
  return ViewExit::kNone;
}

// Whether `line` lies within a marker's dark square: white tape is the colour of the square's
// arrow. Within is inside the square's box with the square (or the frame's edge) close on both
// sides of the piece on its middle row: the old line's end beside a square has floor on one
// side. A dark blob over half the view wide or high is no square (a marker in view is far
// smaller) but a dark floor, whose lines are lines. Uses work.line_mask's middle row as scratch.
bool in_dark_square(const PerceptionConfig& config, const vision::ImageView& image,
                    const vision::BlobList& blobs, const vision::Blob& line, PerceptionWork& work) {
  constexpr int kSidePx = 3;  // the arrow's blurred edge lies between it and the square's black
  if (!config.detect_markers) return false;
  const int row = (line.y0 + line.y1) / 2;
  const std::uint8_t* mask_row =
      work.line_mask.data() +
      static_cast<std::size_t>(row) * static_cast<std::size_t>(image.width_px);
  for (std::size_t k = 0; k < blobs.count; ++k) {
    const vision::Blob& dark = blobs.blobs[k];
    if (dark.color != config.marker_dark_color || !dark.accepted) continue;
    if (2 * (dark.x1 - dark.x0 + 1) > image.width_px ||
        2 * (dark.y1 - dark.y0 + 1) > image.height_px) {
      continue;
    }
    if (line.x0 < dark.x0 || line.x1 > dark.x1 || line.y0 < dark.y0 || line.y1 > dark.y1) continue;
    // The piece's ends on the row, then the dark beside them.
    vision::paint_color_mask(work.vision.fill, blobs, config.line_color, line.x0, row, line.x1, row,
                             work.line_mask.data(), image.width_px);
    int left = line.x0, right = line.x1;
    while (left < right && mask_row[left] == 0) ++left;
    while (right > left && mask_row[right] == 0) --right;
    vision::paint_color_mask(
        work.vision.fill, blobs, config.marker_dark_color, std::max(0, left - kSidePx), row,
        std::min(image.width_px - 1, right + kSidePx), row, work.line_mask.data(), image.width_px);
    const auto dark_beside = [&](int from, int step) {
      for (int x = from; x != from + step * kSidePx; x += step) {
        if (x < 0 || x >= image.width_px || mask_row[x] != 0) return true;
      }
      return false;
    };
    return dark_beside(left - 1, -1) && dark_beside(right + 1, 1);
  }
  return false;
}

vision::MarkerParams marker_params(const PerceptionConfig& config) {
  vision::MarkerParams marker;
  marker.dark_color = config.marker_dark_color;
  marker.light_color = config.marker_light_color;
  marker.min_square_px = config.params.marker_min_square_px;
  marker.min_confidence = config.params.marker_min_confidence;
  return marker;
}

}  // namespace

Status validate(const PerceptionParams& params) {
  if (const char* key = first_out_of_range(params)) return report_error(Status::kOutOfRange, key);
  return Status::kOk;
}

Status validate(const PerceptionConfig& config) {
  if (config.table == nullptr || config.colors == nullptr ||
      config.line_color >= config.colors->color_count || !(config.intrinsics.fx_px > 0.0f) ||
      !(config.intrinsics.fy_px > 0.0f) ||
      (config.detect_markers && (config.marker_dark_color >= config.colors->color_count ||
                                 config.marker_light_color >= config.colors->color_count))) {
    return report_error(Status::kInvalidArgument, "PerceptionConfig");
  }
  return validate(config.params);
}

Status perceive_line(const PerceptionConfig& config, const vision::ImageView& image,
                     PerceptionWork& work, Perception& out) {
  if (validate(config) != Status::kOk) return Status::kInvalidArgument;
  if (image.width_px != config.intrinsics.width_px ||
      image.height_px != config.intrinsics.height_px) {
    return report_error(Status::kInvalidArgument, "perceive_line: frame size != intrinsics");
  }
  vision::BlobList& blobs = work.vision.blobs;
  const Status filled =
      vision::seed_fill(*config.table, *config.colors, image, work.vision.fill, blobs);
  if (filled != Status::kOk) return filled;

  Perception p;
  for (std::size_t k = 0; k < blobs.count; ++k) {
    const vision::Blob& b = blobs.blobs[k];
    if (b.color != config.line_color || !b.accepted ||
        in_dark_square(config, image, blobs, b, work)) {
      continue;
    }
    if (p.line_blob < 0 || b.n_high > blobs.blobs[static_cast<std::size_t>(p.line_blob)].n_high) {
      p.line_blob = static_cast<std::int32_t>(k);
    }
  }
  if (p.line_blob >= 0) {
    const vision::Blob& blob = blobs.blobs[static_cast<std::size_t>(p.line_blob)];
    fill_line_mask(config, image, blob, work);
    const vision::MaskView mask{work.line_mask.data(), image.width_px, image.height_px,
                                image.width_px};
    const vision::LineCamera camera{&config.intrinsics, &config.camera};
    const vision::LineParams line{config.params.line_min_points, config.params.line_max_gap_px};
    if (vision::extract_line(mask, blob, line, camera, p.fit) == Status::kOk && p.fit.found &&
        p.fit.on_ground) {
      p.line = cue_at_robot(config, p.fit);
      const ViewExit leaves = view_exit(image, blob, work);
      p.line.runs_out_of_view = leaves != ViewExit::kNone;
      // A piece that leaves through a side, not the top, is a bend taken out of view: short as
      // it is, it runs where the line goes.
      if (leaves == ViewExit::kSide) p.line.short_piece = false;
      if (!p.line.runs_out_of_view) p.line.end_m = far_end_m(config, p.fit);
    }
  }
  if (config.detect_markers) {
    // The marker's squares are among the blobs the line's seed fill already found.
    const Status found = vision::find_marker(*config.table, *config.colors, image,
                                             marker_params(config), work.vision, p.marker_fit);
    if (found != Status::kOk) return found;
    if (p.marker_fit.found) {
      p.marker.found = true;
      p.marker.direction = p.marker_fit.direction == vision::MarkerDirection::kForward
                               ? MarkerDirection::kForward
                               : (p.marker_fit.direction == vision::MarkerDirection::kLeft
                                      ? MarkerDirection::kLeft
                                      : MarkerDirection::kRight);
      Eigen::Vector2f ground;
      const float u = 0.5f * static_cast<float>(p.marker_fit.x0 + p.marker_fit.x1);
      const float v = 0.5f * static_cast<float>(p.marker_fit.y0 + p.marker_fit.y1);
      if (vision::pixel_to_ground(config.intrinsics, config.camera, u, v, ground)) {
        p.marker.distance_m = ground.x();
      }
    }
  }
  out = p;
  return Status::kOk;
}

}  // namespace stride::decision
