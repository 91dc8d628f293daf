// The head camera renderer (see render.h).
#include "render.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace stride::sim {
namespace {

// pi in double: the sums here are in double, and math::kPi is a float.
constexpr double kPi = 3.14159265358979323846;

// A painted segment prepared for fast per-pixel distance tests.
struct PaintPiece {
  bool arc = false;
  float x0 = 0, y0 = 0, dx = 0, dy = 0, length = 0;  // straight: start, unit direction, length
  float cx = 0, cy = 0, r = 0;                       // arc: centre, radius
  bool full = false;                                 // arc of at least 360 deg
  float phi0 = 0, sweep = 0, sg = 1;                 // arc: start angle, |angle|, turn sign
  float bx0 = 0, by0 = 0, bx1 = 0, by1 = 0;          // bounds
};

PaintPiece prepare(const Segment& seg) {
  PaintPiece p;
  const Pose2& s = seg.start;
  if (seg.kind == Segment::Kind::kArc) {
    p.arc = true;
    const double sg = seg.angle_rad < 0.0 ? -1.0 : 1.0;
    p.sg = static_cast<float>(sg);
    p.r = static_cast<float>(seg.radius_m);
    p.cx = static_cast<float>(s.x_m - sg * seg.radius_m * std::sin(s.heading_rad));
    p.cy = static_cast<float>(s.y_m + sg * seg.radius_m * std::cos(s.heading_rad));
    p.full = std::abs(seg.angle_rad) >= 2.0 * kPi - 1e-9;
    p.phi0 = static_cast<float>(s.heading_rad - sg * kPi / 2.0);
    p.sweep = static_cast<float>(std::abs(seg.angle_rad));
    p.bx0 = p.cx - p.r;
    p.by0 = p.cy - p.r;
    p.bx1 = p.cx + p.r;
    p.by1 = p.cy + p.r;
  } else {
    p.x0 = static_cast<float>(s.x_m);
    p.y0 = static_cast<float>(s.y_m);
    p.dx = static_cast<float>(std::cos(s.heading_rad));
    p.dy = static_cast<float>(std::sin(s.heading_rad));
    p.length = static_cast<float>(seg.length_m);
    const float x1 = p.x0 + p.dx * p.length, y1 = p.y0 + p.dy * p.length;
    p.bx0 = std::min(p.x0, x1);
    p.by0 = std::min(p.y0, y1);
    p.bx1 = std::max(p.x0, x1);
    p.by1 = std::max(p.y0, y1);
  }
  return p;
}

// Distance from (x, y) to the piece's centre line; `limit`: callers only care below it.
inline float piece_distance(const PaintPiece& p, float x, float y, float limit) {
  if (!p.arc) {
    const float rx = x - p.x0, ry = y - p.y0;
    const float t = std::clamp(rx * p.dx + ry * p.dy, 0.0f, p.length);
    const float ex = rx - t * p.dx, ey = ry - t * p.dy;
    return std::sqrt(ex * ex + ey * ey);
  }
  const float rx = x - p.cx, ry = y - p.cy;
  const float rho = std::sqrt(rx * rx + ry * ry);
  const float radial = std::abs(rho - p.r);
  if (p.full || radial > limit) return radial;
  float delta = p.sg * (std::atan2(ry, rx) - p.phi0);
  const float two_pi = static_cast<float>(2.0 * kPi);
  delta = std::fmod(delta, two_pi);
  if (delta < 0.0f) delta += two_pi;
  if (delta <= p.sweep) return radial;
  // Beyond an end: distance to the nearer end point.
  const float a0 = p.phi0, a1 = p.phi0 + p.sg * p.sweep;
  const float x0 = x - (p.cx + p.r * std::cos(a0)), y0 = y - (p.cy + p.r * std::sin(a0));
  const float x1 = x - (p.cx + p.r * std::cos(a1)), y1 = y - (p.cy + p.r * std::sin(a1));
  const float d0 = std::sqrt(x0 * x0 + y0 * y0), d1 = std::sqrt(x1 * x1 + y1 * y1);
  return std::min(d0, d1);
}

inline float coverage(float signed_distance, float footprint) {
  return std::clamp(0.5f - signed_distance / footprint, 0.0f, 1.0f);
}

// Signed distance (m; negative inside) to the arrow of a marker, in the arrow's own frame
// (p along the arrow, q across it), for a 10 cm marker.
inline float arrow_sd(float p, float q, float scale) {
  p /= scale;
  q /= scale;
  const float aq = std::abs(q);
  const float shaft = std::max(aq - 0.012f, std::abs(p + 0.015f) - 0.022f);
  // Head: the triangle (0.005, +-0.03) - (0.04, 0).
  const float nx = 0.03f, ny = 0.035f, nn = std::sqrt(nx * nx + ny * ny);
  const float side = ((p - 0.005f) * nx + (aq - 0.03f) * ny) / nn;
  const float head = std::max(0.005f - p, side);
  return std::min(shaft, head) * scale;
}

std::uint64_t mix(std::uint64_t x) {  // splitmix64
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// A gap marker prepared for per-pixel tests: centre, heading cos/sin, half size.
struct MarkerPrep {
  float x, y, c, s, half;
  int dir;
  bool dark;
};

// A shadow band prepared for per-pixel tests: a point, the unit normal, half width, gain.
struct ShadowPrep {
  float x, y, nx, ny, half, gain;
};

}  // namespace

// A distorting lens's rays, made once per camera: for each pixel of the (distorted) image the
// ideal normalised ray (x, y, 1) it sees, and how many pinhole pixels wide one of its pixels is
// there (a barrel lens's edge pixels see more floor).
struct LensMap {
  vision::CameraIntrinsics intrinsics;
  std::vector<float> x, y, magnification;  // row by row
};

namespace {

bool same_camera(const vision::CameraIntrinsics& a, const vision::CameraIntrinsics& b) {
  const vision::LensDistortion &da = a.distortion, &db = b.distortion;
  return a.width_px == b.width_px && a.height_px == b.height_px && a.fx_px == b.fx_px &&
         a.fy_px == b.fy_px && a.cx_px == b.cx_px && a.cy_px == b.cy_px && da.k1 == db.k1 &&
         da.k2 == db.k2 && da.p1 == db.p1 && da.p2 == db.p2 && da.k3 == db.k3;
}

// The real lens: OpenCV's undistortion of every pixel centre, iterated in double until it
// converges (the vision's own fixed-step undistortion is the core's, tested against this).
std::shared_ptr<const LensMap> make_lens_map(const vision::CameraIntrinsics& in) {
  auto map = std::make_shared<LensMap>();
  map->intrinsics = in;
  const int w = in.width_px, h = in.height_px;
  std::vector<cv::Point2d> pixels, ideal;
  pixels.reserve(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) pixels.emplace_back(u, v);
  }
  const cv::Matx33d k(in.fx_px, 0.0, in.cx_px, 0.0, in.fy_px, in.cy_px, 0.0, 0.0, 1.0);
  const vision::LensDistortion& d = in.distortion;
  const cv::Vec<double, 5> coefficients(d.k1, d.k2, d.p1, d.p2, d.k3);
  cv::undistortPoints(
      pixels, ideal, k, coefficients, cv::noArray(), cv::noArray(),
      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-10));
  map->x.resize(ideal.size());
  map->y.resize(ideal.size());
  map->magnification.resize(ideal.size());
  for (std::size_t i = 0; i < ideal.size(); ++i) {
    map->x[i] = static_cast<float>(ideal[i].x);
    map->y[i] = static_cast<float>(ideal[i].y);
  }
  // The ray's change per pixel step (central differences, one-sided at the border), in pinhole
  // pixels of the mean focal length.
  const double f = 0.5 * (in.fx_px + in.fy_px);
  const auto at = [&](int u, int v) { return ideal[static_cast<std::size_t>(v * w + u)]; };
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const int u0 = std::max(u - 1, 0), u1 = std::min(u + 1, w - 1);
      const int v0 = std::max(v - 1, 0), v1 = std::min(v + 1, h - 1);
      const cv::Point2d du = (at(u1, v) - at(u0, v)) / std::max(u1 - u0, 1);
      const cv::Point2d dv = (at(u, v1) - at(u, v0)) / std::max(v1 - v0, 1);
      map->magnification[static_cast<std::size_t>(v * w + u)] =
          static_cast<float>(f * std::max(std::hypot(du.x, du.y), std::hypot(dv.x, dv.y)));
    }
  }
  return map;
}

// The camera's rays, the ray pixel_to_ground casts: ray(u, v) = A u + B v + C (ground frame)
// for a pinhole, R (x, y, 1) with the lens map's ideal (x, y) for a distorting lens.
struct CameraRays {
  Eigen::Vector3f A, B, C, P;
  Eigen::Matrix3f R;
  const LensMap* lens = nullptr;  // null: a pinhole
  float f = 0.0f;                 // mean focal length, px
  float max_range = 0.0f;         // floor farther than this shows the background

  // Where pixel (u, v)'s ray meets the floor, how far from the camera, and the ground
  // footprint of one pixel there (along the steepest direction); false above the horizon.
  bool cast(int u, int v, float& gx, float& gy, float& range, float& fp) const {
    float rx = 0.0f, ry = 0.0f, rz = 0.0f, magnification = 1.0f;
    if (lens == nullptr) {
      const float uf = static_cast<float>(u), vf = static_cast<float>(v);
      rx = A.x() * uf + (B.x() * vf + C.x());
      ry = A.y() * uf + (B.y() * vf + C.y());
      rz = A.z() * uf + (B.z() * vf + C.z());
    } else {
      const auto i = static_cast<std::size_t>(v * lens->intrinsics.width_px + u);
      const Eigen::Vector3f ray = R * Eigen::Vector3f(lens->x[i], lens->y[i], 1.0f);
      rx = ray.x();
      ry = ray.y();
      rz = ray.z();
      magnification = lens->magnification[i];
    }
    if (!(rz < -1e-6f)) return false;
    const float t = -P.z() / rz;
    gx = P.x() + t * rx;
    gy = P.y() + t * ry;
    const float r2 = rx * rx + ry * ry + rz * rz;
    range = t * std::sqrt(r2);
    fp = t * r2 / (f * -rz);
    if (lens != nullptr) fp *= magnification;
    return true;
  }
  // The same, false also beyond the range: the pixel shows the background.
  bool ground_of(int u, int v, float& gx, float& gy, float& fp) const {
    float range = 0.0f;
    return cast(u, v, gx, gy, range, fp) && range <= max_range;
  }
};

CameraRays camera_rays(const vision::CameraIntrinsics& in, const vision::CameraPose& pose,
                       double max_range_m, const LensMap* lens) {
  const Eigen::Matrix3f& R = pose.optical_to_ground;
  CameraRays rays;
  rays.A = R.col(0) / in.fx_px;
  rays.B = R.col(1) / in.fy_px;
  rays.C = R.col(2) - rays.A * in.cx_px - rays.B * in.cy_px;
  rays.R = R;
  rays.lens = lens;
  rays.P = pose.position_m;
  rays.f = 0.5f * (in.fx_px + in.fy_px);
  rays.max_range = static_cast<float>(max_range_m);
  return rays;
}

// What of the scene lies within `reach` of the camera (every shadow: they are few and long).
struct NearScene {
  float half_w = 0.0f;  // half the line's width
  std::vector<PaintPiece> pieces;
  std::vector<MarkerPrep> markers;
  std::vector<Distractor> near;
  std::vector<ShadowPrep> shadows;
};

NearScene near_scene(const Track& track, const std::vector<Distractor>& distractors,
                     const Lighting& lighting, const Eigen::Vector3f& P, float reach) {
  NearScene scene;
  const float vx0 = P.x() - reach, vy0 = P.y() - reach, vx1 = P.x() + reach, vy1 = P.y() + reach;
  scene.half_w = static_cast<float>(track.line_width_m() / 2.0);
  const float half_w = scene.half_w;
  for (const auto& seg : track.segments()) {
    if (!seg.painted()) continue;
    PaintPiece p = prepare(seg);
    if (p.bx1 + half_w < vx0 || p.bx0 - half_w > vx1 || p.by1 + half_w < vy0 ||
        p.by0 - half_w > vy1) {
      continue;
    }
    scene.pieces.push_back(p);
  }
  for (const auto& m : track.markers()) {
    if (std::abs(static_cast<float>(m.pose.x_m) - P.x()) > reach ||
        std::abs(static_cast<float>(m.pose.y_m) - P.y()) > reach) {
      continue;
    }
    scene.markers.push_back({static_cast<float>(m.pose.x_m), static_cast<float>(m.pose.y_m),
                             static_cast<float>(std::cos(m.pose.heading_rad)),
                             static_cast<float>(std::sin(m.pose.heading_rad)),
                             static_cast<float>(m.size_m / 2.0), static_cast<int>(m.direction),
                             m.dark_square});
  }
  for (const auto& d : distractors) {
    if (std::abs(static_cast<float>(d.x_m) - P.x()) < reach &&
        std::abs(static_cast<float>(d.y_m) - P.y()) < reach) {
      scene.near.push_back(d);
    }
  }
  for (const auto& s : lighting.shadows) {
    scene.shadows.push_back({static_cast<float>(s.x_m), static_cast<float>(s.y_m),
                             static_cast<float>(-std::sin(s.heading_rad)),
                             static_cast<float>(std::cos(s.heading_rad)),
                             static_cast<float>(s.width_m / 2.0), static_cast<float>(s.gain)});
  }
  return scene;
}

// The colours and the light's gains, in float, and the conversion of a shaded colour to a pixel.
struct Palette {
  float lr[3], fr[3], bg[3];  // line, floor, background
  float gain0 = 1.0f, gu = 0.0f, gv = 0.0f;
  float cast[3];
  float half_w_px = 0.0f, half_h_px = 0.0f;  // image centre

  Palette(const Track& track, const RenderOptions& options, const Lighting& lighting, int w,
          int h) {
    for (std::size_t c = 0; c < 3; ++c) {
      lr[c] = static_cast<float>(track.line_rgb()[c]);
      fr[c] = static_cast<float>(track.floor_rgb()[c]);
      bg[c] = static_cast<float>(options.background_rgb[c]);
      cast[c] = static_cast<float>(lighting.cast[c]);
    }
    gain0 = static_cast<float>(lighting.brightness);
    gu = static_cast<float>(lighting.gradient_u) / static_cast<float>(w);
    gv = static_cast<float>(lighting.gradient_v) / static_cast<float>(h);
    half_w_px = 0.5f * static_cast<float>(w);
    half_h_px = 0.5f * static_cast<float>(h);
  }
  // Writes colour `col` at pixel (u, v) of `row` under the light's gain there.
  void put(std::uint8_t* row, int u, float uf, float vf, const float* col) const {
    const float gain = gain0 * (1.0f + gu * (uf - half_w_px) + gv * (vf - half_h_px));
    for (int c = 0; c < 3; ++c) {
      const float value = col[c] * gain * cast[c];
      row[3 * u + c] = static_cast<std::uint8_t>(std::clamp(value + 0.5f, 0.0f, 255.0f));
    }
  }
};

// One 16x16 tile's share of the scene. A pinhole tile whose four corners see the floor sees a
// convex patch of it (the rays are linear in u, v), inside the circle of radius `reach` about
// its corners' mean; a distorting lens bends the rays, so there every pixel of the tile bounds
// the patch. A piece, marker or patch farther than that plus its own reach cannot touch any of
// the tile's pixels, so it is left out of their tests; the image is the same as testing them
// all (RenderOptions::tile_culling = false, kept as the benchmark's and the test's reference).
struct TileScene {
  int u0 = 0, u1 = 0, v0 = 0, v1 = 0;  // pixels [u0, u1) x [v0, v1)
  bool culled = false;                 // all bounding pixels see the floor: the lists are culled
  float fp_max = 0.0f, range_max = 0.0f;
  std::vector<std::array<float, 2>> bound;  // the bounding pixels' ground points
  std::vector<const PaintPiece*> pieces;
  std::vector<const MarkerPrep*> markers;
  std::vector<const Distractor*> near;
};

// The tile's bounding ground points (a pinhole's four corners, a lens's every pixel) and
// bounds; false (no culling) when one of them does not see the floor. `cx`, `cy`: the points'
// mean, `reach_tile`: their largest distance to it.
bool tile_bounds(const CameraRays& rays, TileScene& tile, float& cx, float& cy, float& reach_tile) {
  const bool every_pixel = rays.lens != nullptr;
  const int count = every_pixel ? (tile.u1 - tile.u0) * (tile.v1 - tile.v0) : 4;
  const float weight = 1.0f / static_cast<float>(count);
  for (int k = 0; k < count; ++k) {
    const int w = tile.u1 - tile.u0;
    const int u = every_pixel ? tile.u0 + k % w : (k % 2 == 0 ? tile.u0 : tile.u1 - 1);
    const int v = every_pixel ? tile.v0 + k / w : (k < 2 ? tile.v0 : tile.v1 - 1);
    // Beyond the range counts as seen here: only the bound matters.
    float gx = 0.0f, gy = 0.0f, range = 0.0f, fp = 0.0f;
    if (!rays.cast(u, v, gx, gy, range, fp)) return false;
    tile.bound.push_back({gx, gy});
    tile.fp_max = std::max(tile.fp_max, fp);
    tile.range_max = std::max(tile.range_max, range);
    cx += weight * gx;
    cy += weight * gy;
  }
  for (const auto& c : tile.bound) {
    reach_tile = std::max(reach_tile, std::hypot(c[0] - cx, c[1] - cy));
  }
  // The footprint grows with distance, so a corner holds its tile's largest; a margin covers
  // the float rounding of both bounds.
  tile.fp_max *= 1.01f;
  reach_tile += 1e-4f;
  return true;
}

void cull_tile(const CameraRays& rays, const NearScene& scene, bool culling, TileScene& tile) {
  tile.pieces.clear();
  tile.markers.clear();
  tile.near.clear();
  tile.fp_max = 0.0f;
  tile.range_max = 0.0f;
  tile.bound.clear();
  float cx = 0.0f, cy = 0.0f, reach_tile = 0.0f;
  // Without culling every list holds everything, whatever the bounds.
  const bool cull = culling && tile_bounds(rays, tile, cx, cy, reach_tile);
  tile.culled = cull;
  const float fp_max = tile.fp_max;
  for (const auto& p : scene.pieces) {
    if (!cull || piece_distance(p, cx, cy, std::numeric_limits<float>::infinity()) - reach_tile <=
                     scene.half_w + fp_max) {
      tile.pieces.push_back(&p);
    }
  }
  for (const auto& m : scene.markers) {
    const float near_m = 0.08f + fp_max + reach_tile;
    if (!cull || (std::abs(cx - m.x) <= near_m && std::abs(cy - m.y) <= near_m)) {
      tile.markers.push_back(&m);
    }
  }
  for (const auto& d : scene.near) {
    const float near_d = static_cast<float>(d.radius_m) + fp_max + reach_tile;
    if (!cull || (std::abs(cx - static_cast<float>(d.x_m)) <= near_d &&
                  std::abs(cy - static_cast<float>(d.y_m)) <= near_d)) {
      tile.near.push_back(&d);
    }
  }
}

// A tile of plain floor (nothing painted near it, all of it in range, each shadow's edge clear
// of it) has one floor colour, `col`: only the light's gradient varies over it. The range is
// convex over a pinhole's patch and a shadow's signed offset linear, so the bounding points
// bound both.
bool plain_floor(const TileScene& tile, const NearScene& scene, float max_range,
                 const Palette& palette, float* col) {
  if (!(tile.culled && tile.pieces.empty() && tile.markers.empty() && tile.near.empty() &&
        tile.range_max < max_range * 0.9999f)) {
    return false;
  }
  for (std::size_t c = 0; c < 3; ++c) col[c] = palette.fr[c];
  for (const ShadowPrep& sh : scene.shadows) {
    float lo = std::numeric_limits<float>::infinity(), hi = -lo;
    for (const auto& c : tile.bound) {
      const float signed_off = (c[0] - sh.x) * sh.nx + (c[1] - sh.y) * sh.ny;
      lo = std::min(lo, signed_off);
      hi = std::max(hi, signed_off);
    }
    const float edge = 0.025f + 1e-4f;
    float k = 0.0f;
    if (lo > sh.half + edge || hi < -(sh.half + edge)) {
      k = 0.0f;  // wholly outside the shadow
    } else if (lo > -(sh.half - edge) && hi < sh.half - edge) {
      k = 1.0f;  // wholly inside
    } else {
      return false;
    }
    const float g = 1.0f + k * (sh.gain - 1.0f);
    for (int c = 0; c < 3; ++c) col[c] *= g;
  }
  return true;
}

// The distractor patches over the floor colour at ground point (gx, gy), footprint fp.
void paint_distractors(const TileScene& tile, float gx, float gy, float fp, float* col) {
  for (const Distractor* d : tile.near) {
    const float ex = gx - static_cast<float>(d->x_m);
    const float ey = gy - static_cast<float>(d->y_m);
    const float reach_d = static_cast<float>(d->radius_m) + fp;
    if (std::abs(ex) > reach_d || std::abs(ey) > reach_d) continue;
    const float sd = std::sqrt(ex * ex + ey * ey) - static_cast<float>(d->radius_m);
    const float a = coverage(sd, fp);
    if (a > 0.0f) {
      for (int c = 0; c < 3; ++c) col[c] += a * (d->rgb[static_cast<std::size_t>(c)] - col[c]);
    }
  }
}

// The painted line: the largest coverage of any piece.
void paint_line(const TileScene& tile, float half_w, const float* line_rgb, float gx, float gy,
                float fp, float* col) {
  float line_cov = 0.0f;
  for (const PaintPiece* p : tile.pieces) {
    const float band = half_w + fp;
    if (gx < p->bx0 - band || gx > p->bx1 + band || gy < p->by0 - band || gy > p->by1 + band) {
      continue;
    }
    const float d = piece_distance(*p, gx, gy, band);
    line_cov = std::max(line_cov, coverage(d - half_w, fp));
    if (line_cov >= 1.0f) break;
  }
  if (line_cov > 0.0f) {
    for (int c = 0; c < 3; ++c) col[c] += line_cov * (line_rgb[c] - col[c]);
  }
}

// The gap markers: a square with an arrow in the contrasting grey.
void paint_markers(const TileScene& tile, float gx, float gy, float fp, float* col) {
  for (const MarkerPrep* m : tile.markers) {
    const float ex = gx - m->x, ey = gy - m->y;
    if (std::abs(ex) > 0.08f + fp || std::abs(ey) > 0.08f + fp) continue;
    const float a = ex * m->c + ey * m->s;   // along the marker's heading
    const float b = -ex * m->s + ey * m->c;  // to its left
    const float sq = std::max(std::abs(a), std::abs(b)) - m->half;
    const float sq_cov = coverage(sq, fp);
    if (sq_cov <= 0.0f) continue;
    float ap = a, aq = b;  // the arrow's own frame
    if (m->dir == static_cast<int>(MarkerDirection::kLeft)) {
      ap = b;
      aq = -a;
    } else if (m->dir == static_cast<int>(MarkerDirection::kRight)) {
      ap = -b;
      aq = a;
    }
    const float ar_cov = coverage(arrow_sd(ap, aq, m->half / 0.05f), fp);
    const float square = m->dark ? 20.0f : 235.0f, arrow = m->dark ? 235.0f : 20.0f;
    const float value = square + ar_cov * (arrow - square);
    for (int c = 0; c < 3; ++c) col[c] += sq_cov * (value - col[c]);
  }
}

// The soft shadow bands darken whatever lies under them.
void apply_shadows(const NearScene& scene, float gx, float gy, float* col) {
  for (const auto& sh : scene.shadows) {
    const float off = std::abs((gx - sh.x) * sh.nx + (gy - sh.y) * sh.ny);
    const float k = std::clamp((sh.half - off) / 0.05f + 0.5f, 0.0f, 1.0f);
    const float g = 1.0f + k * (sh.gain - 1.0f);
    for (int c = 0; c < 3; ++c) col[c] *= g;
  }
}

// Shades the tile's pixels one by one: background, or floor with patches, line, markers and
// shadows over it.
void shade_tile(const CameraRays& rays, const NearScene& scene, const TileScene& tile,
                const Palette& palette, cv::Mat& rgb) {
  for (int v = tile.v0; v < tile.v1; ++v) {
    auto* row = rgb.ptr<std::uint8_t>(v);
    const float vf = static_cast<float>(v);
    for (int u = tile.u0; u < tile.u1; ++u) {
      const float uf = static_cast<float>(u);
      float col[3];
      float gx = 0.0f, gy = 0.0f, fp = 0.0f;
      if (!rays.ground_of(u, v, gx, gy, fp)) {
        for (int c = 0; c < 3; ++c) col[c] = palette.bg[c];
      } else {
        for (int c = 0; c < 3; ++c) col[c] = palette.fr[c];
        paint_distractors(tile, gx, gy, fp, col);
        paint_line(tile, scene.half_w, palette.lr, gx, gy, fp, col);
        paint_markers(tile, gx, gy, fp, col);
        apply_shadows(scene, gx, gy, col);
      }
      palette.put(row, u, uf, vf, col);
    }
  }
}

void fill_tile(const TileScene& tile, const Palette& palette, const float* col, cv::Mat& rgb) {
  for (int v = tile.v0; v < tile.v1; ++v) {
    auto* row = rgb.ptr<std::uint8_t>(v);
    const float vf = static_cast<float>(v);
    for (int u = tile.u0; u < tile.u1; ++u) palette.put(row, u, static_cast<float>(u), vf, col);
  }
}

// Gaussian noise from a precomputed table, read sequentially from the offset `key` picks.
void add_noise(const std::vector<std::int16_t>& noise, std::uint64_t key, cv::Mat& rgb) {
  const std::size_t mask = noise.size() - 1;
  std::size_t at = static_cast<std::size_t>(key) & mask;
  const std::size_t n = 3 * static_cast<std::size_t>(rgb.cols);
  for (int v = 0; v < rgb.rows; ++v) {
    auto* row = rgb.ptr<std::uint8_t>(v);
    // In runs that do not wrap around the table, so the compiler can vectorise them.
    for (std::size_t i = 0; i < n;) {
      const std::size_t run = std::min(n - i, noise.size() - at);
      std::uint8_t* out = row + i;
      const std::int16_t* add = noise.data() + at;
      for (std::size_t j = 0; j < run; ++j) {
        const int value = out[j] + add[j];
        out[j] = static_cast<std::uint8_t>(value < 0 ? 0 : value > 255 ? 255 : value);
      }
      i += run;
      at = (at + run) & mask;
    }
  }
}

}  // namespace

Lighting lighting_from_seed(std::uint64_t light_seed, const Track& track) {
  Lighting light;
  if (light_seed == 0) return light;
  std::mt19937_64 rng(mix(light_seed));
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto uni = [&](double a, double b) { return a + (b - a) * u01(rng); };
  light.brightness = uni(0.65, 1.3);
  light.gradient_u = uni(-0.3, 0.3);
  light.gradient_v = uni(-0.3, 0.3);
  for (auto& c : light.cast) c = uni(0.9, 1.1);
  light.noise_sigma = uni(1.5, 6.0);
  light.blur_sigma_px = uni(0.4, 1.0);
  const int shadows = static_cast<int>(uni(0.0, 3.0));
  for (int i = 0; i < shadows; ++i) {
    const Pose2 at = track.pose_at(uni(0.0, track.length_m()));
    Lighting::Shadow s;
    s.x_m = at.x_m + uni(-0.5, 0.5);
    s.y_m = at.y_m + uni(-0.5, 0.5);
    s.heading_rad = uni(0.0, 2.0 * kPi);
    s.width_m = uni(0.1, 0.5);
    s.gain = uni(0.55, 0.8);
    light.shadows.push_back(s);
  }
  return light;
}

std::vector<Distractor> make_distractors(const Track& track, std::uint64_t seed, int count) {
  std::vector<Distractor> out;
  std::mt19937_64 rng(mix(seed ^ 0xD15C0ull));
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto uni = [&](double a, double b) { return a + (b - a) * u01(rng); };
  for (int i = 0, tries = 0; i < count && tries < 100 * (count + 1); ++tries) {
    const Pose2 at = track.pose_at(uni(0.0, track.length_m()));
    Distractor d;
    d.radius_m = uni(0.03, 0.15);
    const double side = (u01(rng) < 0.5 ? -1.0 : 1.0) * (uni(0.1, 1.0) + d.radius_m);
    d.x_m = at.x_m - side * std::sin(at.heading_rad);
    d.y_m = at.y_m + side * std::cos(at.heading_rad);
    if (track.distance_to_paint_m(d.x_m, d.y_m) < d.radius_m + track.line_width_m()) continue;
    // Half of them near the line's hue (a darker or paler version of it), half anything.
    if (u01(rng) < 0.5) {
      const double k = uni(0.5, 1.3);
      for (std::size_t c = 0; c < 3; ++c) {
        d.rgb[c] = static_cast<std::uint8_t>(std::clamp(track.line_rgb()[c] * k, 0.0, 255.0));
      }
    } else {
      const double h = uni(0.0, 6.0);
      const double x = 1.0 - std::abs(std::fmod(h, 2.0) - 1.0);
      const std::array<std::array<double, 3>, 6> table{
          {{1, x, 0}, {x, 1, 0}, {0, 1, x}, {0, x, 1}, {x, 0, 1}, {1, 0, x}}};
      const auto& rgb = table[static_cast<std::size_t>(h) % 6];
      const double v = uni(120.0, 240.0);
      for (std::size_t c = 0; c < 3; ++c) d.rgb[c] = static_cast<std::uint8_t>(rgb[c] * v);
    }
    out.push_back(d);
    ++i;
  }
  return out;
}

FloorRenderer::FloorRenderer(const Track& track, const RenderOptions& options)
    : track_(&track),
      options_(options),
      lighting_(lighting_from_seed(options.light_seed, track)),
      distractors_(make_distractors(track, options.distractor_seed, options.distractors)) {
  if (lighting_.noise_sigma > 0.0) {
    std::mt19937_64 rng(mix(options.light_seed ^ 0x5EEDull));
    std::normal_distribution<double> normal(0.0, lighting_.noise_sigma);
    noise_.resize(std::size_t{1} << 18);
    for (auto& n : noise_) n = static_cast<std::int16_t>(std::lround(normal(rng)));
  }
}

void FloorRenderer::render(const vision::CameraIntrinsics& in, const vision::CameraPose& pose,
                           cv::Mat& rgb, std::uint64_t frame_index) const {
  const int w = in.width_px, h = in.height_px;
  rgb.create(h, w, CV_8UC3);
  if (in.distortion.none()) {
    lens_map_.reset();
  } else if (!lens_map_ || !same_camera(lens_map_->intrinsics, in)) {
    lens_map_ = make_lens_map(in);
  }
  const CameraRays rays = camera_rays(in, pose, options_.max_range_m, lens_map_.get());
  // Visible floor bounds (clipped by max range) to pick the pieces worth testing.
  const float reach = rays.max_range + 0.2f;
  const NearScene scene = near_scene(*track_, distractors_, lighting_, rays.P, reach);
  const Palette palette(*track_, options_, lighting_, w, h);
  constexpr int kTile = 16;
  TileScene tile;
  for (int v0 = 0; v0 < h; v0 += kTile) {
    for (int u0 = 0; u0 < w; u0 += kTile) {
      tile.u0 = u0;
      tile.u1 = std::min(w, u0 + kTile);
      tile.v0 = v0;
      tile.v1 = std::min(h, v0 + kTile);
      cull_tile(rays, scene, options_.tile_culling, tile);
      float plain_col[3];
      if (plain_floor(tile, scene, rays.max_range, palette, plain_col)) {
        fill_tile(tile, palette, plain_col, rgb);
      } else {
        shade_tile(rays, scene, tile, palette, rgb);
      }
    }
  }
  if (lighting_.blur_sigma_px > 0.0) {
    cv::GaussianBlur(rgb, rgb, cv::Size(0, 0), lighting_.blur_sigma_px);
  }
  if (lighting_.noise_sigma > 0.0 && !noise_.empty()) {
    add_noise(noise_, mix(options_.light_seed * 1000003ull + frame_index), rgb);
  }
}

cv::Mat render_camera_image(const Track& track, const vision::CameraIntrinsics& intrinsics,
                            const vision::CameraPose& pose, const RenderOptions& options) {
  FloorRenderer renderer(track, options);
  cv::Mat rgb;
  renderer.render(intrinsics, pose, rgb);
  return rgb;
}

vision::CameraIntrinsics head_camera_intrinsics(int width_px, int height_px) {
  vision::CameraIntrinsics in;
  in.width_px = width_px;
  in.height_px = height_px;
  const double hfov_rad = 50.0 * kPi / 180.0;  // as data/cameras/pro5000.yaml assumes
  in.fx_px = static_cast<float>(width_px / 2.0 / std::tan(hfov_rad / 2.0));
  in.fy_px = in.fx_px;
  in.cx_px = static_cast<float>((width_px - 1) / 2.0);
  in.cy_px = static_cast<float>((height_px - 1) / 2.0);
  return in;
}

}  // namespace stride::sim
