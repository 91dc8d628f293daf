// The marathon's arrow marker (FIRA HuroCup laws, docs/method.md §11): a 10 cm square, dark with a
// light arrow or light with a dark arrow, saying forward, left or right as seen in the image
// (up = forward).
//
// Candidates are the seed fill's accepted blobs of the dark and the light colour that are
// roughly square and solid once their opposite-colour inside is counted, and, while none of
// those matches closely, squares inferred around an arrow-sized blob (aligned with the image,
// and turned with the arrow's major axis) for a square that lost its colour to the light (one
// blob with a floor as bright, or as shadowed, as it; or dim or tinted out of its colour). The
// inside is sampled on a 16 x 16 grid over the square's box (fraction of arrow-coloured pixels
// per cell) and compared, by normalised cross-correlation, with arrow templates: straight arrows
// up, left and right, and the bent "turn" arrows (up, then left or right). The best template
// gives the direction; its correlation is the confidence.
#pragma once

#include <cstdint>

#include "stride/status.h"
#include "stride/vision/color_table.h"
#include "stride/vision/image.h"
#include "stride/vision/seed_fill.h"

namespace stride::vision {

/// Where a marker's arrow points, as seen in the image (up = forward); kNone: no marker. The
/// decision and the simulator's tracks use this one too.
enum class MarkerDirection : std::uint8_t { kNone, kForward, kLeft, kRight };

/// "none", "forward", "left" or "right".
constexpr const char* to_string(MarkerDirection d) {
  return d == MarkerDirection::kNone      ? "none"
         : d == MarkerDirection::kForward ? "forward"
         : d == MarkerDirection::kLeft    ? "left"
                                          : "right";
}

/// Marker-detector tuning; the two colours are indices in the colour configuration.
struct MarkerParams {
  std::uint8_t dark_color = 0;
  std::uint8_t light_color = 1;
  std::uint32_t min_square_px = 150;  ///< least pixels of the square's own colour
  float min_confidence = 0.5f;        ///< least template correlation for `found`
};

/// The best marker in view.
struct MarkerResult {
  bool found = false;
  MarkerDirection direction = MarkerDirection::kForward;
  bool light_arrow = true;  ///< dark square with a light arrow (else the reverse)
  std::uint16_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< the square's inclusive box, px
  float confidence = 0.0f;                       ///< correlation with the best template, 0..1
};

/// Scratch memory of the detector (the seed fill's, its blob list and a row of masks).
struct MarkerWork {
  SeedFillWork fill;
  BlobList blobs;
};

/// Finds the most confident marker in `image`. kInvalidArgument for bad colour indices or image;
/// the seed fill's kCapacityExceeded passes through. `out` is untouched on failure.
Status detect_marker(const ColorTable& table, const ColorConfig& cfg, const ImageView& image,
                     const MarkerParams& params, MarkerWork& work, MarkerResult& out);

/// The same on a frame whose blobs `work.blobs` already holds (seed_fill() of `image` under
/// `table`, e.g. by the line perception), so the frame is not segmented twice. Errors as
/// detect_marker() but for the seed fill's.
Status find_marker(const ColorTable& table, const ColorConfig& cfg, const ImageView& image,
                   const MarkerParams& params, MarkerWork& work, MarkerResult& out);

}  // namespace stride::vision
