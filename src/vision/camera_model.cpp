#include "stride/vision/camera_model.h"

namespace stride::vision {

bool undistort_normalized(const LensDistortion& d, float xd, float yd, Eigen::Vector2f& ideal) {
  constexpr float kMaxResidual = 1e-4f;
  float x = xd, y = yd;
  for (int step = 0; step < kUndistortSteps; ++step) {
    const Eigen::Vector2f at = distort_normalized(d, x, y);
    const float ex = at.x() - xd, ey = at.y() - yd;
    // The forward model's Jacobian: radial' = dradial/d(r2), the tangential terms' derivatives.
    const float r2 = x * x + y * y;
    const float radial = 1.0f + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3));
    const float radial_slope = d.k1 + r2 * (2.0f * d.k2 + 3.0f * r2 * d.k3);
    const float jxx = radial + 2.0f * radial_slope * x * x + 2.0f * d.p1 * y + 6.0f * d.p2 * x;
    const float jyy = radial + 2.0f * radial_slope * y * y + 6.0f * d.p1 * y + 2.0f * d.p2 * x;
    const float jxy = 2.0f * radial_slope * x * y + 2.0f * d.p1 * x + 2.0f * d.p2 * y;
    const float det = jxx * jyy - jxy * jxy;
    if (!(det > 0.0f)) return false;  // the model folds over here: no single inverse
    x -= (jyy * ex - jxy * ey) / det;
    y -= (jxx * ey - jxy * ex) / det;
  }
  const Eigen::Vector2f at = distort_normalized(d, x, y);
  const float ex = at.x() - xd, ey = at.y() - yd;
  if (!(ex * ex + ey * ey <= kMaxResidual * kMaxResidual)) return false;
  ideal = Eigen::Vector2f(x, y);
  return true;
}

}  // namespace stride::vision
