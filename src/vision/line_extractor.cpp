#include "stride/vision/line_extractor.h"

#include <cmath>
#include <cstddef>

namespace stride::vision {
namespace {

constexpr float kRadToDeg = 57.29577951308232f;

struct Sums {
  float n = 0, st = 0, sv = 0, stt = 0, stv = 0;
  void add(float t, float v) { n += 1.0f, st += t, sv += v, stt += t * t, stv += t * v; }
  // v = a + b t by least squares; false with fewer than two distinct t.
  bool fit(float& a, float& b) const {
    const float den = n * stt - st * st;
    if (n < 2.0f || std::fabs(den) <= 1e-9f * n * stt) return false;
    b = (n * stv - st * sv) / den;
    a = (sv - b * st) / n;
    return true;
  }
};

}  // namespace

Status extract_line(const MaskView& mask, const Blob& blob, const LineParams& params,
                    const LineCamera& camera, LineResult& out) {
  if (mask.data == nullptr || mask.width_px <= 0 || mask.height_px <= 0 ||
      blob.x1 >= mask.width_px || blob.y1 >= mask.height_px || blob.x0 > blob.x1 ||
      blob.y0 > blob.y1 || params.min_points < 2 || params.max_gap_px < 0) {
    return report_error(Status::kInvalidArgument, "vision::extract_line");
  }
  float us[config::kMaxLinePoints], vs[config::kMaxLinePoints];
  std::size_t count = 0;
  for (int v = blob.y0; v <= blob.y1 && count < config::kMaxLinePoints; ++v) {
    // A run goes on across a hole of up to max_gap_px: under a colour cast the tape's grow mask
    // is speckled, and the longest unbroken piece of a row would put its centre anywhere.
    int best_len = 0, best_start = 0;
    const auto keep_longest = [&](int first, int last) {
      if (last - first + 1 > best_len) best_len = last - first + 1, best_start = first;
    };
    int start = -1, end = -1;
    for (int u = blob.x0; u <= blob.x1; ++u) {
      if (!mask.at(u, v)) continue;
      if (start >= 0 && u - end - 1 > params.max_gap_px) {
        keep_longest(start, end);
        start = -1;
      }
      if (start < 0) start = u;
      end = u;
    }
    if (start >= 0) keep_longest(start, end);
    if (best_len == 0) continue;
    us[count] = static_cast<float>(best_start) + 0.5f * static_cast<float>(best_len - 1);
    vs[count] = static_cast<float>(v);
    ++count;
  }
  LineResult r;
  const float v_mid = 0.5f * (static_cast<float>(blob.y0) + static_cast<float>(blob.y1));
  Sums near_s, far_s;
  for (std::size_t k = 0; k < count; ++k) (vs[k] >= v_mid ? near_s : far_s).add(vs[k], us[k]);
  const auto min_points = static_cast<float>(params.min_points);
  if (near_s.n < min_points || far_s.n < min_points ||
      !near_s.fit(r.near_fit.u0_px, r.near_fit.du_dv) ||
      !far_s.fit(r.far_fit.u0_px, r.far_fit.du_dv)) {
    out = r;
    return Status::kOk;
  }
  r.found = true;
  r.near_fit.points = static_cast<std::uint16_t>(near_s.n);
  r.far_fit.points = static_cast<std::uint16_t>(far_s.n);
  r.near_fit.v_min_px = v_mid, r.near_fit.v_max_px = static_cast<float>(blob.y1);
  r.far_fit.v_min_px = static_cast<float>(blob.y0), r.far_fit.v_max_px = v_mid;
  for (std::size_t k = 0; k < count; ++k) {
    if (vs[k] >= v_mid) {
      r.near_fit.v_min_px = vs[k] < r.near_fit.v_min_px ? vs[k] : r.near_fit.v_min_px;
    } else {
      r.far_fit.v_max_px = vs[k];
    }
  }
  if (camera.intrinsics != nullptr && camera.pose != nullptr) {
    // The camera's foot frame: origin below the camera, x along its yaw.
    const Eigen::Matrix3f& rot = camera.pose->optical_to_ground;
    const Eigen::Vector3f axis = rot.col(2);
    const float yaw = std::atan2(axis.y(), axis.x());
    const float cy = std::cos(yaw), sy = std::sin(yaw);
    const Eigen::Vector2f foot = camera.pose->position_m.head<2>();
    Sums near_g, far_g;
    bool all_hit = true;
    for (std::size_t k = 0; k < count; ++k) {
      Eigen::Vector2f g;
      if (!pixel_to_ground(*camera.intrinsics, *camera.pose, us[k], vs[k], g)) {
        all_hit = false;
        continue;
      }
      const Eigen::Vector2f rel = g - foot;
      const float x = cy * rel.x() + sy * rel.y(), y = -sy * rel.x() + cy * rel.y();
      (vs[k] >= v_mid ? near_g : far_g).add(x, y);
    }
    if (all_hit && near_g.fit(r.near_ground.y0_m, r.near_ground.dy_dx) &&
        far_g.fit(r.far_ground.y0_m, r.far_ground.dy_dx)) {
      r.on_ground = true;
      r.near_ground.points = static_cast<std::uint16_t>(near_g.n);
      r.far_ground.points = static_cast<std::uint16_t>(far_g.n);
      const float m = r.near_ground.dy_dx;
      r.d_m = r.near_ground.y0_m / std::sqrt(1.0f + m * m);
      r.heading_deg = std::atan(m) * kRadToDeg;
      r.alpha_deg = std::atan(r.far_ground.dy_dx) * kRadToDeg - r.heading_deg;
    }
  }
  out = r;
  return Status::kOk;
}

}  // namespace stride::vision
