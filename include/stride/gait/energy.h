// The energy of a motion (docs/method.md §7, paper eq. 8-12) over the 12 leg joints, from torque
// and velocity sampled at the control rate (each sample stands for one period):
//   P_av = (1/T) sum_j integral |tau_j omega_j| dt                       (eq. 8)
//   P(t) = sum_j tau_j omega_j,  D_av = sqrt((1/T) integral (P - P_av)^2 dt)  (eq. 9, 10)
//   P_L  = (1/T) sum_j integral tau_j^2 dt                               (eq. 11)
//   E    = P_av + D_av + P_L                                              (eq. 12)
#pragma once

#include <cstddef>

#include "stride/joints.h"
#include "stride/status.h"

namespace stride::gait {

/// The measures of one motion.
struct EnergyMeasures {
  float p_av_w = 0.0f;   // mean absolute mechanical power, W
  float d_av_w = 0.0f;   // standard deviation of the net power, W
  float p_l_nm2 = 0.0f;  // mean squared torque (a load term), N^2 m^2
  float e = 0.0f;        // P_av + D_av + P_L (as the paper adds them)
  float duration_s = 0.0f;
};

/// Accumulates samples; no heap, O(1) per sample (D_av from running sums of P and P^2).
class EnergyMeter {
 public:
  /// Starts over.
  void reset();

  /// Adds one sample of all joints' torques (N m) and velocities (rad/s); only the 12 leg
  /// joints count. kInvalidArgument on a non-finite leg value (the sample is then skipped).
  Status add(const JointArray<float>& torque_nm, const JointArray<float>& velocity_rad_s);

  /// Samples so far.
  std::size_t samples() const { return samples_; }

  /// The measures for samples taken every `period_s`. kInvalidArgument with no samples or a
  /// non-positive period; `out` untouched then.
  Status result(float period_s, EnergyMeasures& out) const;

 private:
  // Sums in float, pairwise over each sample's 12 joints; exact enough for motions of a few
  // thousand samples (tests check closed forms to 1e-3 relative).
  float sum_abs_power_ = 0.0f;
  float sum_power_ = 0.0f;
  float sum_power_sq_ = 0.0f;
  float sum_torque_sq_ = 0.0f;
  std::size_t samples_ = 0;
};

}  // namespace stride::gait
