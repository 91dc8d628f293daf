#include "stride/gait/energy.h"

#include <cmath>

namespace stride::gait {

void EnergyMeter::reset() { *this = EnergyMeter{}; }

Status EnergyMeter::add(const JointArray<float>& torque_nm,
                        const JointArray<float>& velocity_rad_s) {
  float abs_power = 0.0f, power = 0.0f, torque_sq = 0.0f;
  for (std::size_t j = 0; j < kNumLegJoints; ++j) {
    const float tau = torque_nm[j], omega = velocity_rad_s[j];
    if (!std::isfinite(tau) || !std::isfinite(omega)) {
      return report_error(Status::kInvalidArgument, "energy.add");
    }
    abs_power += std::fabs(tau * omega);
    power += tau * omega;
    torque_sq += tau * tau;
  }
  sum_abs_power_ += abs_power;
  sum_power_ += power;
  sum_power_sq_ += power * power;
  sum_torque_sq_ += torque_sq;
  ++samples_;
  return Status::kOk;
}

Status EnergyMeter::result(float period_s, EnergyMeasures& out) const {
  if (samples_ == 0 || !(period_s > 0.0f)) {
    return report_error(Status::kInvalidArgument, "energy.result");
  }
  const float n = static_cast<float>(samples_);
  // (1/T) integral x dt with T = n * period is the sample mean.
  const float p_av = sum_abs_power_ / n;
  const float mean_p = sum_power_ / n;
  const float mean_p_sq = sum_power_sq_ / n;
  const float variance = mean_p_sq - 2.0f * p_av * mean_p + p_av * p_av;
  EnergyMeasures m;
  m.p_av_w = p_av;
  m.d_av_w = std::sqrt(variance > 0.0f ? variance : 0.0f);
  m.p_l_nm2 = sum_torque_sq_ / n;
  m.e = m.p_av_w + m.d_av_w + m.p_l_nm2;
  m.duration_s = n * period_s;
  out = m;
  return Status::kOk;
}

}  // namespace stride::gait
