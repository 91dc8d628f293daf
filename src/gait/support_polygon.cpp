// The support-polygon checks of a walking pattern (walking_pattern.h): the cart-table ZMP of
// every sample against the convex hull of the soles that bear weight.
#include "stride/gait/walking_pattern.h"

#include <cmath>

namespace stride::gait {

namespace {

// Signed distance of (px, py) to a convex polygon given counter-clockwise (inside positive).
float signed_distance(const float* xs, const float* ys, std::size_t n, float px, float py) {
  float best = 1e9f;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const float ex = xs[j] - xs[i], ey = ys[j] - ys[i];
    const float length = std::hypot(ex, ey);
    if (length < 1e-9f) continue;
    const float d = (ex * (py - ys[i]) - ey * (px - xs[i])) / length;  // left of edge: inside
    if (d < best) best = d;
  }
  return best;
}

float cross(float ox, float oy, float ax, float ay, float bx, float by) {
  return (ax - ox) * (by - oy) - (ay - oy) * (bx - ox);
}

// Convex hull (Andrew's monotone chain) of up to 8 points, counter-clockwise.
std::size_t convex_hull(float* xs, float* ys, std::size_t n, float* hx, float* hy) {
  for (std::size_t i = 1; i < n; ++i) {  // insertion sort by (x, y)
    for (std::size_t j = i;
         j > 0 && (xs[j] < xs[j - 1] || (xs[j] == xs[j - 1] && ys[j] < ys[j - 1])); --j) {
      const float tx = xs[j], ty = ys[j];
      xs[j] = xs[j - 1];
      ys[j] = ys[j - 1];
      xs[j - 1] = tx;
      ys[j - 1] = ty;
    }
  }
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (k >= 2 && cross(hx[k - 2], hy[k - 2], hx[k - 1], hy[k - 1], xs[i], ys[i]) <= 0.0f) --k;
    hx[k] = xs[i];
    hy[k] = ys[i];
    ++k;
  }
  const std::size_t lower = k + 1;
  for (std::size_t i = n - 1; i-- > 0;) {
    while (k >= lower && cross(hx[k - 2], hy[k - 2], hx[k - 1], hy[k - 1], xs[i], ys[i]) <= 0.0f) {
      --k;
    }
    hx[k] = xs[i];
    hy[k] = ys[i];
    ++k;
  }
  return k - 1;
}

}  // namespace

Status zmp_margin(const RobotModel& model, const WalkingPattern& pattern, float& margin_m) {
  if (pattern.count < 3 || pattern.count > kMaxPatternSamples) {
    return report_error(Status::kInvalidArgument, "gait::zmp_margin: pattern size");
  }
  std::array<float, kMaxPatternSamples> cx{}, cy{}, zx{}, zy{};
  for (std::size_t k = 0; k < pattern.count; ++k) {
    cx[k] = pattern.samples[k].com_x_m;
    cy[k] = pattern.samples[k].com_y_m;
  }
  Status status =
      cart_table_zmp(cx.data(), pattern.count, pattern.period_s, pattern.com_height_m, zx.data());
  if (ok(status)) {
    status =
        cart_table_zmp(cy.data(), pattern.count, pattern.period_s, pattern.com_height_m, zy.data());
  }
  if (!ok(status)) return status;
  float worst = 1e9f;
  for (std::size_t k = 0; k < pattern.count; ++k) {
    float d = 0.0f;
    status = support_margin(model, pattern.samples[k], zx[k], zy[k], d);
    if (!ok(status)) return status;
    if (d < worst) worst = d;
  }
  margin_m = worst;
  return Status::kOk;
}

Status support_margin(const RobotModel& model, const PatternSample& s, float x_m, float y_m,
                      float& margin_m) {
  const float hl = 0.5f * model.leg.foot_length_m, hw = 0.5f * model.leg.foot_width_m;
  float xs[8], ys[8];
  std::size_t n = 0;
  for (std::size_t f = 0; f < 2; ++f) {
    if (!s.support[f]) continue;
    const Footstep& foot = s.feet[f];
    const float c = std::cos(foot.yaw_rad), sn = std::sin(foot.yaw_rad);
    const float corners[4][2] = {{hl, hw}, {-hl, hw}, {-hl, -hw}, {hl, -hw}};
    for (const auto& corner : corners) {
      xs[n] = foot.x_m + c * corner[0] - sn * corner[1];
      ys[n] = foot.y_m + sn * corner[0] + c * corner[1];
      ++n;
    }
  }
  if (n == 0) {  // a flight phase has no support polygon
    return report_error(Status::kInvalidArgument, "gait::support_margin: no foot supports");
  }
  float hx[9], hy[9];
  const std::size_t hull = convex_hull(xs, ys, n, hx, hy);
  margin_m = signed_distance(hx, hy, hull, x_m, y_m);
  return Status::kOk;
}

}  // namespace stride::gait
