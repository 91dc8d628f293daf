#include "stride/vision/marker_detector.h"

#include <cmath>
#include <cstdint>

#include "stride/vision/color_space.h"

namespace stride::vision {
namespace {

constexpr int kGrid = 16;
constexpr int kCells = kGrid * kGrid;

// Arrow shapes in the square's unit box (u right, v down), pointing up.
bool straight_up(float u, float v) {
  if (v >= 0.12f && v <= 0.5f && std::fabs(u - 0.5f) <= 0.34f * (v - 0.12f) / 0.38f) return true;
  return v > 0.5f && v <= 0.88f && std::fabs(u - 0.5f) <= 0.11f;
}
// The "turn right" arrow: a stem up from the bottom, a bar to the right, a head pointing right.
bool bent_right(float u, float v) {
  if (u >= 0.14f && u <= 0.36f && v >= 0.36f && v <= 0.88f) return true;
  if (u >= 0.14f && u <= 0.66f && v >= 0.36f && v <= 0.58f) return true;
  return u >= 0.62f && u <= 0.9f && std::fabs(v - 0.47f) <= 0.3f * (0.9f - u) / 0.28f;
}

enum class Shape : std::uint8_t { kUp, kRight, kLeft, kBentRight, kBentLeft };
constexpr Shape kShapes[] = {Shape::kUp, Shape::kRight, Shape::kLeft, Shape::kBentRight,
                             Shape::kBentLeft};

bool shape_at(Shape s, float u, float v) {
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

// Normalised cross-correlation of a grid with a template sampled 2 x 2 per cell.
float correlate(const float* grid, Shape s) {
  float t[kCells];
  float tm = 0.0f, gm = 0.0f;
  for (int c = 0; c < kCells; ++c) {
    const int gx = c % kGrid, gy = c / kGrid;
    float acc = 0.0f;
    for (int k = 0; k < 4; ++k) {
      const float u = (static_cast<float>(gx) + 0.25f + 0.5f * static_cast<float>(k % 2)) / kGrid;
      const float v = (static_cast<float>(gy) + 0.25f + 0.5f * static_cast<float>(k / 2)) / kGrid;
      acc += shape_at(s, u, v) ? 0.25f : 0.0f;
    }
    t[c] = acc;
    tm += acc;
    gm += grid[c];
  }
  tm /= kCells;
  gm /= kCells;
  float dot = 0.0f, tt = 0.0f, gg = 0.0f;
  for (int c = 0; c < kCells; ++c) {
    const float a = grid[c] - gm, b = t[c] - tm;
    dot += a * b, tt += b * b, gg += a * a;
  }
  if (tt <= 0.0f || gg <= 1e-9f) return 0.0f;
  return dot / std::sqrt(tt * gg);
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

// Otsu's threshold of a histogram of `total` samples: levels <= split are one class; the means
// of both classes.
void otsu(const std::uint16_t histogram[256], int total, int& split, float& low_mean,
          float& high_mean) {
  float sum = 0.0f;
  for (int i = 0; i < 256; ++i) sum += static_cast<float>(i) * histogram[i];
  float low_sum = 0.0f, best = -1.0f;
  int low_count = 0;
  for (int t = 0; t < 255; ++t) {
    low_count += histogram[t];
    low_sum += static_cast<float>(t) * histogram[t];
    const int high_count = total - low_count;
    if (low_count == 0 || high_count == 0) continue;
    const float ml = low_sum / static_cast<float>(low_count);
    const float mh = (sum - low_sum) / static_cast<float>(high_count);
    const float between =
        static_cast<float>(low_count) * static_cast<float>(high_count) * (mh - ml) * (mh - ml);
    if (between > best) {
      best = between;
      split = t;
      low_mean = ml;
      high_mean = mh;
    }
  }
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

// Scores the square with corners `corner` (ul, ur, ll, lr; inside the image) against the arrow
// templates and keeps the best in `best`. `surround`: for a square inferred from its arrow, the
// darkest of the floor just outside it, which must fall on the square's (light) side of the
// split, so that the arrow stands alone on light floor (negative: no such check).
void score_square(const ImageView& image, const float corner[4][2], bool dark_square, bool cut,
                  const std::uint16_t box[4], float surround, MarkerResult& best) {
  // The square's inside, sampled 3 x 3 per cell of the grid in the square's own frame through
  // the bilinear map of the unit square onto the corners (rotation and perspective). The arrow
  // is told from the square by intensity, split where Otsu's rule puts it for this square:
  // under dim, bright or uneven light a white arrow on black may fall out of the light
  // colour's box while it still stands well apart from its square.
  constexpr int kSub = 3;
  constexpr int kSamples = kCells * kSub * kSub;
  std::uint8_t level[kSamples];
  std::uint16_t histogram[256] = {};
  for (int n = 0; n < kSamples; ++n) {
    const int c = n / (kSub * kSub), sub = n % (kSub * kSub);
    const float u =
        (static_cast<float>(c % kGrid) + (0.5f + static_cast<float>(sub % kSub)) / kSub) / kGrid;
    const float v =
        (static_cast<float>(c / kGrid) + (0.5f + static_cast<float>(sub / kSub)) / kSub) / kGrid;
    const float wu[4] = {(1 - u) * (1 - v), u * (1 - v), (1 - u) * v, u * v};
    float px = 0.0f, py = 0.0f;
    for (int q = 0; q < 4; ++q) px += wu[q] * corner[q][0], py += wu[q] * corner[q][1];
    std::uint8_t rgb[3] = {0, 0, 0};
    (void)pixel_rgb(image, static_cast<int>(std::lround(px)), static_cast<int>(std::lround(py)),
                    rgb);  // the corners lie inside the image
    level[n] = intensity(rgb[0], rgb[1], rgb[2]);
    ++histogram[level[n]];
  }
  int split = 0;
  float low_mean = 0.0f, high_mean = 0.0f;
  otsu(histogram, kSamples, split, low_mean, high_mean);
  if (high_mean - low_mean < kMinContrast) return;  // one tone: no arrow inside
  if (surround >= 0.0f && surround <= static_cast<float>(split)) return;
  float grid[kCells] = {};
  float arrow_share = 0.0f;
  for (int n = 0; n < kSamples; ++n) {
    const bool arrow = dark_square ? level[n] > split : level[n] <= split;
    if (arrow) grid[n / (kSub * kSub)] += 1.0f / (kSub * kSub);
    arrow_share += arrow ? 1.0f / kSamples : 0.0f;
  }
  if (arrow_share < kMinArrowShare || arrow_share > kMaxArrowShare) return;
  for (Shape s : kShapes) {
    const float score = correlate(grid, s);
    if (cut && score < kCutMinConfidence) continue;
    if (score > best.confidence) {
      best.confidence = score;
      best.direction = direction_of(s);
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

// The square's corners: extreme pixels of square-or-arrow along the diagonals (valid for
// rotations well under 45 deg).
SquareOutline trace_square(const ColorTable& table, const ImageView& image, const Blob& sq,
                           std::uint32_t arrow_bit, MarkerWork& work) {
  const std::uint32_t square_bit = grow_bit(sq.color);
  SquareOutline out;
  // Scores to maximise: -(x+y) for ul, x-y for ur, y-x for ll, x+y for lr.
  int best_score[4] = {-(1 << 30), -(1 << 30), -(1 << 30), -(1 << 30)};
  for (int y = sq.y0; y <= sq.y1; ++y) {
    classify_row(table, image, y, work.fill.row_masks.data());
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
    const std::uint32_t arrow_bit = grow_bit(dark_square ? params.light_color : params.dark_color);
    const SquareOutline outline = trace_square(table, image, sq, arrow_bit, work);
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

// A square may not be its colour at all. In bright light a light square and the floor fill
// one blob, in dim light it falls out of its box; in a shadow a black square and the floor
// fill one dark blob and its white arrow turns floor-grey. Its arrow still stands apart: the
// square is inferred around a dark blob (a light square) or an accepted blob of any other
// colour (a black one), as an arrow spans some 0.72 of its square's side, and must match its
// arrow as closely as a square cut by the frame.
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
    // A light square must stand on light floor all round (a black one's floor may be as dark
    // as it, in a shadow).
    const float floor_min = dark_square ? -1.0f : floor_darkest(image, cx, cy, rx, ry);
    const float corner[4][2] = {
        {cx - hx, cy - hy}, {cx + hx, cy - hy}, {cx - hx, cy + hy}, {cx + hx, cy + hy}};
    const std::uint16_t box[4] = {
        static_cast<std::uint16_t>(cx - hx), static_cast<std::uint16_t>(cy - hy),
        static_cast<std::uint16_t>(cx + hx), static_cast<std::uint16_t>(cy + hy)};
    score_square(image, corner, dark_square, true, box, floor_min, best);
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
  score_inferred_squares(image, params, work, best);
  best.found = best.confidence >= params.min_confidence;
  if (best.confidence < 0.0f) best.confidence = 0.0f;
  out = best;
  return Status::kOk;
}

}  // namespace stride::vision
