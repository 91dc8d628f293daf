// ZMP preview control on the cart-table model (Kajita et al. 2003): the centre of mass moves
// so that the ZMP p = x - (z_c / g) x'' tracks a reference, looking `preview_steps` samples
// ahead. Gains are computed here, in float with fixed-size Eigen (no heap), by iterating the
// discrete Riccati equation of the integral-augmented system.
#pragma once

#include <array>
#include <cstddef>

#include <Eigen/Core>

#include "stride/config.h"
#include "stride/status.h"

namespace stride::gait {

/// Longest preview window, in samples.
inline constexpr std::size_t kMaxPreviewSteps = config::kMaxPreviewSteps;

/// Standard gravity, m/s^2.
inline constexpr float kGravity = 9.81f;

/// The gains of the preview controller for one (period, COM height) pair.
struct PreviewGains {
  float period_s = 0.0f;
  float com_height_m = 0.0f;
  float ks = 0.0f;                                     // integral of the ZMP error
  Eigen::RowVector3f kx = Eigen::RowVector3f::Zero();  // state feedback on (x, x', x'')
  std::array<float, kMaxPreviewSteps> gp = {};         // preview gains, gp[j] for ref(k+1+j)
  std::size_t preview_steps = 0;
};

/// Computes the gains for sampling period `period_s`, COM height `com_height_m` and
/// weights q (ZMP error) and r (jerk), previewing `preview_steps` samples.
/// kInvalidArgument on non-positive inputs or preview_steps > kMaxPreviewSteps; kOutOfRange if
/// the Riccati iteration does not converge. `gains` untouched on failure.
Status compute_preview_gains(float period_s, float com_height_m, float q, float r,
                             std::size_t preview_steps, PreviewGains& gains);

/// Runs the controller along one axis over `count` samples of the reference `zmp_ref_m`
/// (held at its last value beyond the end), from rest at `zmp_ref_m[0]`. Writes the COM
/// position, velocity and acceleration per sample (any output pointer may be null except
/// com_m). kInvalidArgument on count 0 or null inputs.
Status preview_track(const PreviewGains& gains, const float* zmp_ref_m, std::size_t count,
                     float* com_m, float* com_velocity_m_s, float* com_acceleration_m_s2);

/// Cart-table ZMP of a sampled COM trajectory: p = x - (z_c / g) x'', with x'' by central
/// differences (one-sided at the ends). `zmp_m` gets `count` values. kInvalidArgument on
/// count < 3 or null pointers.
Status cart_table_zmp(const float* com_m, std::size_t count, float period_s, float com_height_m,
                      float* zmp_m);

}  // namespace stride::gait
