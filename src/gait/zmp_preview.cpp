#include "stride/gait/zmp_preview.h"

#include <cmath>

namespace stride::gait {

Status compute_preview_gains(float period_s, float com_height_m, float q, float r,
                             std::size_t preview_steps, PreviewGains& gains) {
  if (!(period_s > 0.0f) || !(com_height_m > 0.0f) || !(q > 0.0f) || !(r > 0.0f) ||
      preview_steps == 0 || preview_steps > kMaxPreviewSteps) {
    return report_error(Status::kInvalidArgument, "gait::compute_preview_gains: parameters");
  }
  const float t = period_s;
  Eigen::Matrix3f a;
  a << 1.0f, t, t * t / 2.0f, 0.0f, 1.0f, t, 0.0f, 0.0f, 1.0f;
  const Eigen::Vector3f b(t * t * t / 6.0f, t * t / 2.0f, t);
  const Eigen::RowVector3f c(1.0f, 0.0f, -com_height_m / kGravity);
  // Augmented state (integral of ZMP error, x, x', x'').
  Eigen::Matrix4f aa = Eigen::Matrix4f::Zero();
  aa(0, 0) = 1.0f;
  aa.block<1, 3>(0, 1) = c * a;
  aa.block<3, 3>(1, 1) = a;
  Eigen::Vector4f bb;
  bb(0) = (c * b)(0);
  bb.tail<3>() = b;
  Eigen::Matrix4f qq = Eigen::Matrix4f::Zero();
  qq(0, 0) = q;
  Eigen::Matrix4f p = qq;
  bool converged = false;
  for (int iteration = 0; iteration < 20000; ++iteration) {
    const Eigen::Vector4f pb = p * bb;
    const float denominator = r + bb.dot(pb);
    const Eigen::RowVector4f k = (pb.transpose() * aa) / denominator;
    Eigen::Matrix4f next = aa.transpose() * p * aa - (aa.transpose() * pb) * k + qq;
    next = 0.5f * (next + next.transpose());
    const float change = (next - p).cwiseAbs().maxCoeff();
    p = next;
    if (change <= 1e-6f * (1.0f + p.cwiseAbs().maxCoeff())) {
      converged = true;
      break;
    }
  }
  if (!converged || !p.allFinite()) {
    return report_error(Status::kOutOfRange,
                        "gait::compute_preview_gains: Riccati did not converge");
  }
  const Eigen::Vector4f pb = p * bb;
  const float denominator = r + bb.dot(pb);
  const Eigen::RowVector4f k = (pb.transpose() * aa) / denominator;
  PreviewGains out;
  out.period_s = period_s;
  out.com_height_m = com_height_m;
  out.ks = k(0);
  out.kx = k.tail<3>();
  const Eigen::Matrix4f ac = aa - bb * k;
  Eigen::Vector4f x = -ac.transpose() * p * Eigen::Vector4f(1.0f, 0.0f, 0.0f, 0.0f);
  out.gp[0] = -out.ks;
  for (std::size_t j = 1; j < preview_steps; ++j) {
    out.gp[j] = bb.dot(x) / denominator;
    x = ac.transpose() * x;
  }
  out.preview_steps = preview_steps;
  gains = out;
  return Status::kOk;
}

Status preview_track(const PreviewGains& gains, const float* zmp_ref_m, std::size_t count,
                     float* com_m, float* com_velocity_m_s, float* com_acceleration_m_s2) {
  if (count == 0 || zmp_ref_m == nullptr || com_m == nullptr || gains.preview_steps == 0) {
    return report_error(Status::kInvalidArgument, "gait::preview_track: arguments");
  }
  const float t = gains.period_s;
  Eigen::Matrix3f a;
  a << 1.0f, t, t * t / 2.0f, 0.0f, 1.0f, t, 0.0f, 0.0f, 1.0f;
  const Eigen::Vector3f b(t * t * t / 6.0f, t * t / 2.0f, t);
  const Eigen::RowVector3f c(1.0f, 0.0f, -gains.com_height_m / kGravity);
  Eigen::Vector3f state(zmp_ref_m[0], 0.0f, 0.0f);
  float error_sum = 0.0f;
  for (std::size_t k = 0; k < count; ++k) {
    com_m[k] = state(0);
    if (com_velocity_m_s != nullptr) com_velocity_m_s[k] = state(1);
    if (com_acceleration_m_s2 != nullptr) com_acceleration_m_s2[k] = state(2);
    error_sum += (c * state)(0) - zmp_ref_m[k];
    float preview = 0.0f;
    for (std::size_t j = 0; j < gains.preview_steps; ++j) {
      const std::size_t at = k + 1 + j < count ? k + 1 + j : count - 1;
      preview += gains.gp[j] * zmp_ref_m[at];
    }
    const float jerk = -gains.ks * error_sum - (gains.kx * state)(0) - preview;
    state = a * state + b * jerk;
  }
  return Status::kOk;
}

Status cart_table_zmp(const float* com_m, std::size_t count, float period_s, float com_height_m,
                      float* zmp_m) {
  if (count < 3 || com_m == nullptr || zmp_m == nullptr || !(period_s > 0.0f)) {
    return report_error(Status::kInvalidArgument, "gait::cart_table_zmp: arguments");
  }
  const float scale = com_height_m / kGravity / (period_s * period_s);
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t mid = k == 0 ? 1 : (k == count - 1 ? count - 2 : k);
    const float acceleration = com_m[mid + 1] - 2.0f * com_m[mid] + com_m[mid - 1];
    zmp_m[k] = com_m[k] - scale * acceleration;
  }
  return Status::kOk;
}

}  // namespace stride::gait
