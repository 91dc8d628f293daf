// Variable-threshold seed fill (paper §2.2, eq. 3, Table 1; docs/method.md §3).
//
// One scan of the frame: each row is classified into the work buffer's row of masks, cut into
// horizontal runs per colour (grow box), and each run is joined by union-find to the runs of the
// same colour it touches in the row above (4- or 8-connected). No recursion, no second look at
// any pixel. A blob is then exactly a connected component of a colour's grow mask holding at
// least one seed pixel; its N_high, N_low, bbox and moments are summed over its runs.
#pragma once

#include <array>
#include <cstdint>

#include "stride/config.h"
#include "stride/status.h"
#include "stride/vision/color_table.h"
#include "stride/vision/image.h"

namespace stride::vision {

/// One blob (docs/method.md §3), with exact integer sums for its moments.
struct Blob {
  std::uint8_t color = 0;                        ///< index in the colour configuration
  bool accepted = false;                         ///< passes Table 1
  std::uint32_t n_high = 0;                      ///< pixels (grow box)
  std::uint32_t n_low = 0;                       ///< of which in the seed box
  float lambda = 0.0f;                           ///< n_low / n_high
  std::uint16_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< inclusive bounding box, px
  std::uint16_t seed_x = 0, seed_y = 0;          ///< its first seed pixel in scan order
  std::uint64_t sum_x = 0, sum_y = 0;            ///< sums of pixel coordinates
  std::uint64_t sum_xx = 0, sum_yy = 0, sum_xy = 0;
  float cx_px = 0.0f, cy_px = 0.0f;                         ///< centroid (mean pixel coordinate)
  float mu20_px2 = 0.0f, mu02_px2 = 0.0f, mu11_px2 = 0.0f;  ///< central second moments / N
  float orientation_rad = 0.0f;  ///< major axis angle from +x (image), in (-pi/2, pi/2]
};

/// The blobs of one frame: every seeded component of at least min_blob pixels.
struct BlobList {
  std::array<Blob, config::kMaxBlobs> blobs{};
  std::size_t count = 0;
  std::uint32_t noise_blobs = 0;  ///< seeded components under min_blob (not listed)
  std::uint32_t runs = 0;         ///< runs the frame needed (of vision::config::kMaxRuns)
};

/// A horizontal stretch of one colour in one row (internal to the seed fill; public for sizing).
struct Run {
  std::uint16_t x0, x1, y, n_seed;
  std::uint16_t first_seed_x;  ///< 0xFFFF when the run holds no seed pixel
  std::uint8_t color, pad;
  std::uint32_t parent;  ///< union-find
  std::uint32_t next;    ///< next run of the same colour in the same row, later the blob slot
  std::uint32_t acc_high, acc_low;
};

/// Caller-provided scratch memory of the seed fill, sized once (no heap, no recursion).
struct SeedFillWork {
  std::array<Run, config::kMaxRuns> runs;
  std::array<std::uint32_t, config::kMaxImageWidth> row_masks;
};

/// Table 1 as a step function: true when a blob of n_high pixels with this lambda is a real
/// object (the row with the largest N not above n_high; below the first row: rejected).
bool lambda_accepts(const ColorConfig& cfg, std::uint32_t n_high, float lambda);

/// Finds every blob of `image` under `table` (built from `cfg`). kCapacityExceeded when the
/// frame needs more than kMaxRuns runs or has more than kMaxBlobs listed blobs; kInvalidArgument
/// or kCapacityExceeded for a bad image. `out` is untouched on failure.
Status seed_fill(const ColorTable& table, const ColorConfig& cfg, const ImageView& image,
                 SeedFillWork& work, BlobList& out);

/// The same on precomputed class masks (row-major, `stride` masks per row).
Status seed_fill_masks(const ColorConfig& cfg, const std::uint32_t* masks, int width_px,
                       int height_px, int stride, SeedFillWork& work, BlobList& out);

/// Index of the first run of row `y` or below among those the last successful seed_fill() left
/// in `work` (they lie in row order); blobs.runs when there is none.
std::uint32_t first_run_from_row(const SeedFillWork& work, const BlobList& blobs, int y);

/// Colour `color`'s grow mask over the box x0..x1, y0..y1 (inclusive, inside the frame) as 0/1
/// bytes into `mask` (row-major, `stride_bytes` a row; only the box is written), from the runs
/// the last successful seed_fill() left in `work` and `blobs`: the same bytes as classifying
/// the box again, without looking at a pixel.
void paint_color_mask(const SeedFillWork& work, const BlobList& blobs, std::uint8_t color, int x0,
                      int y0, int x1, int y1, std::uint8_t* mask, int stride_bytes);

}  // namespace stride::vision
