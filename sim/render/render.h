// The head camera's view of the floor: the track's line, gap markers and optional distractor
// patches, under seeded lighting variation. Each pixel's ray is cast onto the floor with
// stride::vision::pixel_to_ground's geometry (camera_model.h), so the vision's pixel -> ground
// mapping and the renderer agree exactly for a pinhole; a distorting lens's rays come from
// OpenCV's undistortion, independent of the vision's own.
//
// Images are cv::Mat CV_8UC3 in R, G, B channel order (convert to BGR before cv::imwrite).
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "stride/vision/camera_model.h"
#include "track/track.h"

namespace stride::sim {

/// Lighting of one scene. The identity (gain 1, no gradient, cast, shadow, noise or blur) is
/// what light seed 0 gives.
struct Lighting {
  double brightness = 1.0;              // global gain
  double gradient_u = 0.0;              // gain change from the image's left to right edge
  double gradient_v = 0.0;              // gain change from the top to the bottom edge
  std::array<double, 3> cast{1, 1, 1};  // per-channel gains (R, G, B)
  double noise_sigma = 0.0;             // Gaussian pixel noise, in 8-bit levels
  double blur_sigma_px = 0.0;           // Gaussian blur; 0: none
  /// Soft shadows lying on the floor: straight bands (point, direction, width, gain).
  struct Shadow {
    double x_m = 0.0, y_m = 0.0, heading_rad = 0.0, width_m = 0.3, gain = 0.7;
  };
  std::vector<Shadow> shadows;
};

/// Lighting drawn from `light_seed` (0: the identity): brightness 0.65-1.3, gradients up to
/// +-0.3, colour casts up to +-10 %, noise 1.5-6 levels, blur 0.4-1.0 px, up to 2 shadows
/// placed near `track`'s line.
Lighting lighting_from_seed(std::uint64_t light_seed, const Track& track);

/// A coloured patch on the floor (a disc), a distractor for the vision.
struct Distractor {
  double x_m = 0.0, y_m = 0.0, radius_m = 0.05;
  std::array<std::uint8_t, 3> rgb{255, 0, 0};
};

/// `count` distractor discs drawn from `seed`, 3-15 cm in radius, placed 0.1-1.0 m beside the
/// line (never on it), in random saturated colours, some close to the line's hue.
std::vector<Distractor> make_distractors(const Track& track, std::uint64_t seed, int count);

/// What a scene holds besides the track.
struct RenderOptions {
  std::uint64_t light_seed = 0;  // 0: clean, uniform light
  int distractors = 0;           // number of distractor patches
  std::uint64_t distractor_seed = 1;
  double max_range_m = 8.0;  // floor farther than this is drawn as background
  std::array<std::uint8_t, 3> background_rgb{120, 120, 125};  // above the horizon
  // Test only the line pieces, markers and patches near each 16x16 tile's patch of floor (the
  // same image, faster); false tests every one at every pixel (the reference).
  bool tile_culling = true;
};

struct LensMap;

/// Renders one track's floor for any camera. Construction draws the scene (lighting,
/// distractors); render() is then cheap and deterministic for a given frame index (the pixel
/// noise is seeded by light seed and frame index). A camera whose lens distorts is rendered as
/// that lens sees: each pixel casts the undistorted ray of its distorted position, from a map
/// made on the first frame of that camera (so one renderer serves one thread).
class FloorRenderer {
 public:
  FloorRenderer(const Track& track, const RenderOptions& options);

  /// Renders into `rgb` (reallocated to the intrinsics' size, CV_8UC3, R-G-B order).
  void render(const vision::CameraIntrinsics& intrinsics, const vision::CameraPose& pose,
              cv::Mat& rgb, std::uint64_t frame_index = 0) const;

  const Lighting& lighting() const { return lighting_; }
  const std::vector<Distractor>& distractors() const { return distractors_; }
  const Track& track() const { return *track_; }

 private:
  const Track* track_;
  RenderOptions options_;
  Lighting lighting_;
  std::vector<Distractor> distractors_;
  std::vector<std::int16_t> noise_;                  // Gaussian samples of the lighting's sigma
  mutable std::shared_ptr<const LensMap> lens_map_;  // the last distorting camera's rays
};

/// One-shot convenience: a frame of `track` seen from `pose`.
cv::Mat render_camera_image(const Track& track, const vision::CameraIntrinsics& intrinsics,
                            const vision::CameraPose& pose, const RenderOptions& options = {});

/// Intrinsics of the HIT-2's head camera (Logitech QuickCam Pro 5000: 50 deg horizontal field
/// of view as data/cameras/pro5000.yaml assumes, square pixels, centred principal point) at
/// 640x480 or 320x240 (any size).
vision::CameraIntrinsics head_camera_intrinsics(int width_px, int height_px);

}  // namespace stride::sim
