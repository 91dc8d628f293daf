#include "stride/vision/marker_detector.h"

#include <cmath>
#include <cstdint>

#include "hsi_fast.h"
#include "stride/math/se2.h"
#include "stride/vision/color_space.h"

namespace stride::vision {
namespace {

constexpr int kGrid = 16;
constexpr int kCells = kGrid * kGrid;

constexpr float abs_of(float v) { return v < 0.0f ? -v : v; }

// Arrow shapes in the square's unit box (u right, v down), pointing up.
constexpr bool straight_up(float u, float v) {
  if (v >= 0.12f && v <= 0.5f && abs_of(u - 0.5f) <= 0.34f * (v - 0.12f) / 0.38f) return true;
  return v > 0.5f && v <= 0.88f && abs_of(u - 0.5f) <= 0.11f;
}
// The "turn right" arrow: a stem up from the bottom, a bar to the right, a head pointing right.
constexpr bool bent_right(float u, float v) {
  if (u >= 0.14f && u <= 0.36f && v >= 0.36f && v <= 0.88f) return true;
  if (u >= 0.14f && u <= 0.66f && v >= 0.36f && v <= 0.58f) return true;
  return u >= 0.62f && u <= 0.9f && abs_of(v - 0.47f) <= 0.3f * (0.9f - u) / 0.28f;
}

enum class Shape : std::uint8_t { kUp, kRight, kLeft, kBentRight, kBentLeft };
constexpr Shape kShapes[] = {Shape::kUp, Shape::kRight, Shape::kLeft, Shape::kBentRight,
                             Shape::kBentLeft};
constexpr std::size_t kShapeCount = sizeof kShapes / sizeof kShapes[0];

constexpr bool shape_at(Shape s, float u, float v) {
  switch (s) {
    case Shape::kUp: return straight_up(u, v);
    case Shape::kRight: return straight_up(v, 1.0f - u);  // rotated a quarter turn clockwise
    case Shape::kLeft: return straight_up(v, u);
    case Shape::kBentRight: return bent_right(u, v);
    case Shape::kBentLeft: return bent_right(1.0f - u, v);
  }
  return false;
}

MarkerDirection direction_of(Shape s) {
  switch (s) {
    case Shape::kUp: return MarkerDirection::kForward;
    case Shape::kLeft:
    case Shape::kBentLeft: return MarkerDirection::kLeft;
    default: return MarkerDirection::kRight;
  }
}

// A template sampled 2 x 2 per cell, as counts 0..4 of its samples inside the arrow, with the
// sums its correlation needs: sum T and N sum T^2 - (sum T)^2 over the N cells.
struct Template {
  std::uint8_t quarters[kCells] = {};
  std::int32_t sum = 0;
  std::int32_t spread = 0;
};

constexpr Template make_template(Shape s) {
  Template t{};
  std::int32_t squares = 0;
  for (int c = 0; c < kCells; ++c) {
    const int gx = c % kGrid, gy = c / kGrid;
    int inside = 0;
    for (int k = 0; k < 4; ++k) {
      const float u = (static_cast<float>(gx) + 0.25f + 0.5f * static_cast<float>(k % 2)) / kGrid;
      const float v = (static_cast<float>(gy) + 0.25f + 0.5f * static_cast<float>(k / 2)) / kGrid;
      inside += shape_at(s, u, v) ? 1 : 0;
    }
    t.quarters[c] = static_cast<std::uint8_t>(inside);
    t.sum += inside;
    squares += inside * inside;
  }
  t.spread = kCells * squares - t.sum * t.sum;
  return t;
}

struct Templates {
  Template shape[kShapeCount];
};
constexpr Templates make_templates() {
  Templates all{};
  for (std::size_t k = 0; k < kShapeCount; ++k) all.shape[k] = make_template(kShapes[k]);
  return all;
}
// Built by the compiler: the templates are constants, so no frame pays for them.
constexpr Templates kTemplates = make_templates();

// Normalised cross-correlation of a grid (per cell, samples 0..kSub^2 inside the arrow) with a
// template. The correlation is invariant to the two scales, so it is formed from integer sums:
// (N sum GT - sum G sum T) / sqrt((N sum T^2 - (sum T)^2) (N sum G^2 - (sum G)^2)).
float correlate(const std::uint8_t* grid, std::int32_t grid_sum, std::int32_t grid_spread,
                const Template& t) {
  if (t.spread <= 0 || grid_spread <= 0) return 0.0f;
  std::int32_t dot = 0;
  for (int c = 0; c < kCells; ++c) dot += grid[c] * t.quarters[c];
  const std::int32_t covariance = kCells * dot - grid_sum * t.sum;
  return static_cast<float>(covariance) /
         std::sqrt(static_cast<float>(t.spread) * static_cast<float>(grid_spread));
}

// The RGB of pixel (x, y) of any format; false outside the image.
bool pixel_rgb(const ImageView& im, int x, int y, std::uint8_t rgb[3]) {
  if (x < 0 || y < 0 || x >= im.width_px || y >= im.height_px) return false;
  const std::uint8_t* row = im.data + static_cast<long>(y) * im.stride_bytes;
  switch (im.format) {
    case PixelFormat::kRgb24:
      rgb[0] = row[3 * x], rgb[1] = row[3 * x + 1], rgb[2] = row[3 * x + 2];
      break;
    case PixelFormat::kBgr24:
      rgb[0] = row[3 * x + 2], rgb[1] = row[3 * x + 1], rgb[2] = row[3 * x];
      break;
    case PixelFormat::kYuyv: {
      const std::uint8_t* p = row + 4 * (x / 2);
      yuv_to_rgb(p[(x % 2) * 2], p[1], p[3], rgb);
      break;
    }
  }
  return true;
}

// Least template correlation of a square cut by the frame's edge.
constexpr float kCutMinConfidence = 0.8f;

// Least difference of mean intensity between arrow and square (8-bit levels).
constexpr float kMinContrast = 40.0f;

// A square inferred from its arrow: the arrow's least size and the share of the
// square's side its box spans (the templates' 0.68-0.76).
constexpr std::uint32_t kMinArrowPx = 40;
constexpr float kArrowSpan = 0.72f;
// The floor is sampled this many half sides from an inferred square's centre: a fifth of the
// square beyond each side.
constexpr float kFloorRingHalfSides = 1.4f;

// Share of the square's samples the arrow covers (the templates' lie well inside).
constexpr float kMinArrowShare = 0.08f;
constexpr float kMaxArrowShare = 0.6f;

// A blob of the square's colour: least side and most side ratio of its box (px), least share
// of its box the four corners span (else they make no square), least share of the corners'
// quadrilateral that is square or arrow.
constexpr int kMinSquareSidePx = 10;
constexpr int kMaxSquareAspect = 3;
constexpr float kMinCornerAreaShare = 0.25f;
constexpr float kMinSolidShare = 0.6f;

// a * b for a < 2^63, b < 2^32, as high and low words, to compare products exactly.
struct Wide {
  std::uint64_t high;
  std::uint32_t low;
};
Wide multiply(std::uint64_t a, std::uint32_t b) {
  const std::uint64_t low = (a & 0xFFFFFFFFu) * b;
  return Wide{(a >> 32) * b + (low >> 32), static_cast<std::uint32_t>(low)};
}
bool greater(const Wide& a, const Wide& b) {
  return a.high != b.high ? a.high > b.high : a.low > b.low;
}

// Otsu's threshold of a histogram of `total` samples: levels <= split are one class; the means
// of both classes. The between-class variance n_low n_high (m_high - m_low)^2 is
// (s_high n_low - s_low n_high)^2 / (n_low n_high) with the classes' sums s, compared in
// integers: the first level of the largest wins. A level without samples leaves both classes
// as they were, so it cannot beat the level before it.
void otsu(const std::uint16_t histogram[256], int total, int& split, float& low_mean,
          float& high_mean) {
  std::int64_t sum = 0;
  for (int i = 0; i < 256; ++i) sum += i * histogram[i];
  std::int64_t low_sum = 0;
  std::int64_t low_count = 0;
  bool found = false;
  std::uint64_t best_square = 0;  // (s_high n_low - s_low n_high)^2 of the best split ...
  std::uint32_t best_weight = 1;  // ... and its n_low n_high
  std::int64_t best_low_sum = 0, best_low_count = 0;
  for (int t = 0; t < 255; ++t) {
    if (histogram[t] == 0) continue;
    low_count += histogram[t];
    low_sum += t * histogram[t];
    const std::int64_t high_count = total - low_count;
    if (high_count == 0) continue;
    const std::int64_t diff = (sum - low_sum) * low_count - low_sum * high_count;
    const auto square = static_cast<std::uint64_t>(diff * diff);
    const auto weight = static_cast<std::uint32_t>(low_count * high_count);
    // square / weight > best_square / best_weight, cross-multiplied.
    if (!found || greater(multiply(square, best_weight), multiply(best_square, weight))) {
      found = true;
      best_square = square;
      best_weight = weight;
      split = t;
      best_low_sum = low_sum;
      best_low_count = low_count;
    }
  }
  if (!found) return;
  low_mean = static_cast<float>(best_low_sum) / static_cast<float>(best_low_count);
  high_mean = static_cast<float>(sum - best_low_sum) / static_cast<float>(total - best_low_count);
}

// Area of the quadrilateral ul, ur, lr, ll (shoelace), px^2.
float quad_area(const float corner[4][2]) {
  const int order[4] = {0, 1, 3, 2};  // ul, ur, lr, ll: round the outline
  float twice = 0.0f;
  for (int k = 0; k < 4; ++k) {
    const float* a = corner[order[k]];
    const float* b = corner[order[(k + 1) % 4]];
    twice += a[0] * b[1] - b[0] * a[1];
  }
  return 0.5f * std::fabs(twice);
}

// The square's samples: kSide x kSide points of the bilinear map of the unit square onto the
// corners (cx, cy in 1/kFix px), at u = (2 i + 1) / (2 kSide), i = 0..kSide-1 (and v alike).
// In integers the map is exact: 4 kSide^2 kFix P(u, v) = A(v) + 2 kSide u B(v), linear along a
// row. Each sample's intensity goes to `level` (row-major) and `histogram`; a point outside the
// image reads as black.
constexpr int kSub = 3;
constexpr int kSide = kGrid * kSub;  // samples along a side
constexpr int kSamples = kSide * kSide;
constexpr std::int32_t kFix = 64, kDen = 4 * kSide * kSide * kFix;

// The RGB channel sum at (x, y), inside the image.
template <bool kYuyv>
std::uint32_t channel_sum(const ImageView& image, int x, int y) {
  const std::uint8_t* row = image.data + static_cast<long>(y) * image.stride_bytes;
  if (kYuyv) {
    const std::uint8_t* p = row + 4 * (x / 2);
    return detail::yuv_channel_sum(p[(x % 2) * 2], p[1], p[3]);
  }
  return 0u + row[3 * x] + row[3 * x + 1] + row[3 * x + 2];  // RGB24 and BGR24 alike
}

template <bool kYuyv>
void sample_levels(const ImageView& image, const std::int32_t cx[4], const std::int32_t cy[4],
                   std::uint8_t* level, std::uint16_t histogram[256]) {
  // The samples lie in the corners' convex hull: with every corner inside the image, so is
  // every sample, and none needs a check.
  bool inside = true;
  for (int q = 0; q < 4; ++q) {
    inside = inside && cx[q] >= 0 && cy[q] >= 0 && cx[q] <= kFix * (image.width_px - 1) &&
             cy[q] <= kFix * (image.height_px - 1);
  }
  for (int vi = 0; vi < kSide; ++vi) {
    const std::int32_t v = 2 * vi + 1, rv = 2 * kSide - v;
    const std::int32_t ax = 2 * kSide * (rv * cx[0] + v * cx[2]);
    const std::int32_t ay = 2 * kSide * (rv * cy[0] + v * cy[2]);
    const std::int32_t bx = rv * (cx[1] - cx[0]) + v * (cx[3] - cx[2]);
    const std::int32_t by = rv * (cy[1] - cy[0]) + v * (cy[3] - cy[2]);
    std::int32_t nx = ax + bx, ny = ay + by;  // at u index 0: 2 i + 1 = 1
    for (int ui = 0; ui < kSide; ++ui, nx += 2 * bx, ny += 2 * by, ++level) {
      // Rounded half up, as lround for the non-negative coordinates inside the image.
      const int x = (nx + kDen / 2) / kDen, y = (ny + kDen / 2) / kDen;
      std::uint32_t sum = 0;
      if (inside || (x >= 0 && y >= 0 && x < image.width_px && y < image.height_px)) {
        sum = channel_sum<kYuyv>(image, x, y);
      }
      *level = detail::kThirds.of[sum];
      ++histogram[*level];
    }
  }
}

// Scores the square with corners `corner` (ul, ur, ll, lr; inside the image) against the arrow
// templates and keeps the best in `best`. `surround`: for a square inferred from its arrow, the
// darkest of the floor just outside it, which must lie nearer the square's light side than the
// arrow's mean does, so that the arrow stands alone on lighter floor (negative: no such check).
// Under dim light the floor falls below the split between the arrow and its white square.
void score_square(const ImageView& image, const float corner[4][2], bool dark_square, bool cut,
                  const std::uint16_t box[4], float surround, MarkerResult& best) {
  // The square's inside, sampled 3 x 3 per cell of the grid in the square's own frame through
  // the bilinear map of the unit square onto the corners (rotation and perspective). The arrow
  // is told from the square by intensity, split where Otsu's rule puts it for this square:
  // under dim, bright or uneven light a white arrow on black may fall out of the light
  // colour's box while it still stands well apart from its square.
  std::int32_t cx[4], cy[4];
  for (int q = 0; q < 4; ++q) {
    cx[q] = static_cast<std::int32_t>(std::lround(corner[q][0] * static_cast<float>(kFix)));
    cy[q] = static_cast<std::int32_t>(std::lround(corner[q][1] * static_cast<float>(kFix)));
  }
  std::uint8_t level[kSamples];
  std::uint16_t histogram[256] = {};
  if (image.format == PixelFormat::kYuyv) {
    sample_levels<true>(image, cx, cy, level, histogram);
  } else {
    sample_levels<false>(image, cx, cy, level, histogram);
  }
  int split = 0;
  float low_mean = 0.0f, high_mean = 0.0f;
  otsu(histogram, kSamples, split, low_mean, high_mean);
  if (high_mean - low_mean < kMinContrast) return;  // one tone: no arrow inside
  if (surround >= 0.0f && surround <= 0.5f * (low_mean + static_cast<float>(split))) return;
  // Per cell, how many of its kSub^2 samples are arrow.
  std::uint8_t grid[kCells] = {};
  std::int32_t arrow_samples = 0;
  const std::uint8_t* at = level;
  for (int vi = 0; vi < kSide; ++vi) {
    std::uint8_t* cells = grid + (vi / kSub) * kGrid;
    for (int gx = 0; gx < kGrid; ++gx) {
      for (int sub = 0; sub < kSub; ++sub, ++at) {
        const bool arrow = dark_square ? *at > split : *at <= split;
        cells[gx] = static_cast<std::uint8_t>(cells[gx] + (arrow ? 1 : 0));
        arrow_samples += arrow ? 1 : 0;
      }
    }
  }
  const float arrow_share = static_cast<float>(arrow_samples) / kSamples;
  if (arrow_share < kMinArrowShare || arrow_share > kMaxArrowShare) return;
  std::int32_t grid_sum = 0, grid_squares = 0;
  for (int c = 0; c < kCells; ++c) grid_sum += grid[c], grid_squares += grid[c] * grid[c];
  const std::int32_t grid_spread = kCells * grid_squares - grid_sum * grid_sum;
  for (std::size_t k = 0; k < kShapeCount; ++k) {
    const float score = correlate(grid, grid_sum, grid_spread, kTemplates.shape[k]);
    if (cut && score < kCutMinConfidence) continue;
    if (score > best.confidence) {
      best.confidence = score;
      best.direction = direction_of(kShapes[k]);
      best.light_arrow = dark_square;
      best.x0 = box[0], best.y0 = box[1], best.x1 = box[2], best.y1 = box[3];
    }
  }
}

}  // namespace

namespace {

bool marker_colours_valid(const ColorTable& table, const ColorConfig& cfg,
                          const MarkerParams& params) {
  return params.dark_color < cfg.color_count && params.light_color < cfg.color_count &&
         params.dark_color != params.light_color && table.color_count == cfg.color_count;
}

// What the scan of a blob's box finds: the square's corners and its two colours' pixels.
struct SquareOutline {
  float corner[4][2] = {};  // ul, ur, ll, lr
  std::uint32_t arrow_px = 0, square_px = 0;
};

// Whether one pixel can carry both mask bits `bits` (on every axis some value has both).
bool may_share(const ColorTable& table, std::uint32_t bits) {
  const auto any_has = [bits](const std::array<std::uint32_t, 256>& axis) {
    for (std::uint32_t m : axis) {
      if ((m & bits) == bits) return true;
    }
    return false;
  };
  return any_has(table.h_class) && any_has(table.s_class) && any_has(table.i_class);
}

// Keeps (x, y) as corner q when its score beats the best so far, or ties it earlier in scan
// order (rows, then columns): the first pixel of the box's scan with the highest score.
void keep_corner(SquareOutline& out, int best_score[4], int q, int score, int x, int y) {
  const float fx = static_cast<float>(x), fy = static_cast<float>(y);
  if (score > best_score[q] ||
      (score == best_score[q] &&
       (fy < out.corner[q][1] || (fy == out.corner[q][1] && fx < out.corner[q][0])))) {
    best_score[q] = score;
    out.corner[q][0] = fx;
    out.corner[q][1] = fy;
  }
}

// The square's corners: extreme pixels of square-or-arrow along the diagonals (valid for
// rotations well under 45 deg). From the seed fill's runs when no pixel can be both colours:
// along a row the scores are monotone, so each run's ends are its only candidates.
SquareOutline trace_square(const ColorTable& table, const ImageView& image, const Blob& sq,
                           std::uint8_t arrow_color, MarkerWork& work) {
  const std::uint32_t square_bit = grow_bit(sq.color), arrow_bit = grow_bit(arrow_color);
  SquareOutline out;
  // Scores to maximise: -(x+y) for ul, x-y for ur, y-x for ll, x+y for lr.
  int best_score[4] = {-(1 << 30), -(1 << 30), -(1 << 30), -(1 << 30)};
  if (!may_share(table, square_bit | arrow_bit)) {
    for (std::uint32_t k = first_run_from_row(work.fill, work.blobs, sq.y0);
         k < work.blobs.runs && int{work.fill.runs[k].y} <= sq.y1; ++k) {
      const Run& r = work.fill.runs[k];
      const bool arrow = r.color == arrow_color;
      if ((!arrow && r.color != sq.color) || r.x1 < sq.x0 || r.x0 > sq.x1) continue;
      const int y = r.y, from = r.x0 > sq.x0 ? r.x0 : sq.x0, to = r.x1 < sq.x1 ? r.x1 : sq.x1;
      (arrow ? out.arrow_px : out.square_px) += static_cast<std::uint32_t>(to - from + 1);
      keep_corner(out, best_score, 0, -(from + y), from, y);
      keep_corner(out, best_score, 1, to - y, to, y);
      keep_corner(out, best_score, 2, y - from, from, y);
      keep_corner(out, best_score, 3, to + y, to, y);
    }
    return out;
  }
  for (int y = sq.y0; y <= sq.y1; ++y) {
    classify_span(table, image, y, sq.x0, sq.x1, work.fill.row_masks.data());
    for (int x = sq.x0; x <= sq.x1; ++x) {
      const std::uint32_t m = work.fill.row_masks[static_cast<std::size_t>(x)];
      const bool arrow = (m & arrow_bit) != 0, square = (m & square_bit) != 0;
      out.arrow_px += arrow ? 1u : 0u;
      out.square_px += (!arrow && square) ? 1u : 0u;
      if (!arrow && !square) continue;
      const int score[4] = {-(x + y), x - y, y - x, x + y};
      for (int q = 0; q < 4; ++q) {
        if (score[q] > best_score[q]) {
          best_score[q] = score[q];
          out.corner[q][0] = static_cast<float>(x);
          out.corner[q][1] = static_cast<float>(y);
        }
      }
    }
  }
  return out;
}

// Scores every accepted blob of the dark or the light colour that is roughly a solid square.
void score_coloured_squares(const ColorTable& table, const ImageView& image,
                            const MarkerParams& params, MarkerWork& work, MarkerResult& best) {
  for (std::size_t k = 0; k < work.blobs.count; ++k) {
    const Blob& sq = work.blobs.blobs[k];
    const bool dark_square = sq.color == params.dark_color;
    if (!sq.accepted || (!dark_square && sq.color != params.light_color)) continue;
    if (sq.n_high < params.min_square_px) continue;
    const int w = sq.x1 - sq.x0 + 1, h = sq.y1 - sq.y0 + 1;
    if (w < kMinSquareSidePx || h < kMinSquareSidePx || w > kMaxSquareAspect * h ||
        h > kMaxSquareAspect * w) {
      continue;
    }
    // A square cut by the frame's edge may show only part of its arrow, and part of a turn
    // arrow reads as a straight one (and the reverse): such a square must match its arrow
    // closely. (Not left for a later frame: a robot sees a marker whole over only about 0.28 m
    // of its walk, and may walk up to 0.82 m between two looks.)
    const bool cut =
        sq.x0 <= 0 || sq.y0 <= 0 || sq.x1 >= image.width_px - 1 || sq.y1 >= image.height_px - 1;
    const std::uint8_t arrow_color = dark_square ? params.light_color : params.dark_color;
    const SquareOutline outline = trace_square(table, image, sq, arrow_color, work);
    // Shares of the square's own area (its four corners', not its box's: a square turned by
    // 20 deg and seen in perspective fills only some 55 % of its box).
    const float area = quad_area(outline.corner);
    if (!(area >= kMinCornerAreaShare * static_cast<float>(w * h))) continue;
    const float solid = static_cast<float>(outline.arrow_px + outline.square_px) / area;
    if (solid < kMinSolidShare) continue;
    const std::uint16_t box[4] = {sq.x0, sq.y0, sq.x1, sq.y1};
    score_square(image, outline.corner, dark_square, cut, box, -1.0f, best);
  }
}

// The darkest intensity of the floor at the four points `r` beyond the centre (cx, cy) along
// x and y (inside the image).
float floor_darkest(const ImageView& image, float cx, float cy, float rx, float ry) {
  const float ring[4][2] = {{cx - rx, cy}, {cx + rx, cy}, {cx, cy - ry}, {cx, cy + ry}};
  float darkest = 255.0f;
  for (const auto& at : ring) {
    std::uint8_t rgb[3] = {0, 0, 0};
    (void)pixel_rgb(image, static_cast<int>(std::lround(at[0])),
                    static_cast<int>(std::lround(at[1])), rgb);
    darkest = std::fmin(darkest, static_cast<float>(intensity(rgb[0], rgb[1], rgb[2])));
  }
  return darkest;
}

// The inferred square around an arrow centred at (cx, cy), of half sides (hx, hy), turned by
// `tilt` (rad, image): its corners (ul, ur, ll, lr), false where one falls outside the image
// (the floor's ring keeps the square aligned with the image inside it, not a turned one).
bool turned_square(const ImageView& image, float cx, float cy, float hx, float hy, float tilt,
                   float corner[4][2]) {
  const float c = std::cos(tilt), s = std::sin(tilt);
  const float ux[4] = {-hx, hx, -hx, hx}, uy[4] = {-hy, -hy, hy, hy};
  bool inside = true;
  for (int q = 0; q < 4; ++q) {
    corner[q][0] = cx + c * ux[q] - s * uy[q];
    corner[q][1] = cy + s * ux[q] + c * uy[q];
    inside = inside && corner[q][0] >= 0.0f && corner[q][1] >= 0.0f &&
             corner[q][0] <= static_cast<float>(image.width_px - 1) &&
             corner[q][1] <= static_cast<float>(image.height_px - 1);
  }
  return inside;
}

// Least tilt of an arrow's major axis from the nearest image axis for which the square turned
// with it is scored too.
constexpr float kMinTiltRad = 0.03f;

// A square may not be its colour at all. In bright light a light square and the floor fill
// one blob, in dim light it falls out of its box; in a shadow a black square and the floor
// fill one dark blob and its white arrow turns floor-grey. Its arrow still stands apart: the
// square is inferred around a dark blob (a light square) or an accepted blob of any other
// colour (a black one), as an arrow spans some 0.72 of its square's side, and must match its
// arrow as closely as a square cut by the frame. The square is also tried turned with the
// arrow's major axis (from the nearest image axis): the arrow of a marker seen turned by a few
// degrees no longer matches a square aligned with the image's axes.
void score_inferred_squares(const ImageView& image, const MarkerParams& params,
                            const MarkerWork& work, MarkerResult& best) {
  for (std::size_t k = 0; k < work.blobs.count; ++k) {
    const Blob& arrow = work.blobs.blobs[k];
    const bool dark_square = arrow.color != params.dark_color;
    if (arrow.n_high < kMinArrowPx || (dark_square && !arrow.accepted)) continue;
    const float cx = 0.5f * static_cast<float>(arrow.x0 + arrow.x1);
    const float cy = 0.5f * static_cast<float>(arrow.y0 + arrow.y1);
    const float hx = 0.5f * static_cast<float>(arrow.x1 - arrow.x0 + 1) / kArrowSpan;
    const float hy = 0.5f * static_cast<float>(arrow.y1 - arrow.y0 + 1) / kArrowSpan;
    // The floor's samples must lie in the image.
    const float rx = kFloorRingHalfSides * hx, ry = kFloorRingHalfSides * hy;
    if (cx - rx < 0.0f || cy - ry < 0.0f || cx + rx > static_cast<float>(image.width_px - 1) ||
        cy + ry > static_cast<float>(image.height_px - 1)) {
      continue;
    }
    // A light square must stand on floor lighter than its arrow all round (a black one's floor
    // may be as dark as it, in a shadow).
    const float floor_min = dark_square ? -1.0f : floor_darkest(image, cx, cy, rx, ry);
    const std::uint16_t box[4] = {
        static_cast<std::uint16_t>(cx - hx), static_cast<std::uint16_t>(cy - hy),
        static_cast<std::uint16_t>(cx + hx), static_cast<std::uint16_t>(cy + hy)};
    float corner[4][2] = {
        {cx - hx, cy - hy}, {cx + hx, cy - hy}, {cx - hx, cy + hy}, {cx + hx, cy + hy}};
    score_square(image, corner, dark_square, true, box, floor_min, best);
    // A straight arrow's major axis runs along its square's side; a bent one's between its
    // arms, where the square aligned with the image fits it.
    const float quarter_turn = 0.5f * math::kPi;
    const float tilt =
        arrow.orientation_rad - quarter_turn * std::round(arrow.orientation_rad / quarter_turn);
    if (std::fabs(tilt) >= kMinTiltRad && turned_square(image, cx, cy, hx, hy, tilt, corner)) {
      score_square(image, corner, dark_square, true, box, floor_min, best);
    }
  }
}

}  // namespace

Status detect_marker(const ColorTable& table, const ColorConfig& cfg, const ImageView& image,
                     const MarkerParams& params, MarkerWork& work, MarkerResult& out) {
  if (!marker_colours_valid(table, cfg, params)) {
    return report_error(Status::kInvalidArgument, "vision::detect_marker colours");
  }
  const Status filled = seed_fill(table, cfg, image, work.fill, work.blobs);
  if (!ok(filled)) return filled;  // already reported
  return find_marker(table, cfg, image, params, work, out);
}

Status find_marker(const ColorTable& table, const ColorConfig& cfg, const ImageView& image,
                   const MarkerParams& params, MarkerWork& work, MarkerResult& out) {
  if (!marker_colours_valid(table, cfg, params)) {
    return report_error(Status::kInvalidArgument, "vision::find_marker colours");
  }
  MarkerResult best;
  score_coloured_squares(table, image, params, work, best);
  // A square of its colour that matches as closely as an inferred one must leaves none to infer
  // that could beat it by much, and the look's budget has no room for them.
  if (best.confidence < kCutMinConfidence) score_inferred_squares(image, params, work, best);
  best.found = best.confidence >= params.min_confidence;
  if (best.confidence < 0.0f) best.confidence = 0.0f;
  out = best;
  return Status::kOk;
}

}  // namespace stride::vision
