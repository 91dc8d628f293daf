// The simulated yaw-rate gyro on the trunk (imu_link): the z channel of an InvenSense
// MPU-6050 at its +-250 deg/s range (datasheet PS-MPU-6000A-00 rev 3.4, section 6.1), behind
// the core's hal::Gyro. Each part is drawn once from the seed within the datasheet's figures:
//   rate noise density       0.005 deg/s/sqrt(Hz), white
//   initial zero-rate output uniform in +-20 deg/s (the initial ZRO tolerance)
//   sensitivity error        uniform in +-3 % (the scale factor tolerance at 25 C)
//   cross-axis sensitivity   uniform in +-2 % of the x and y rates
//   resolution               131 LSB per deg/s
// and the bias wanders as a random walk of 0.002 deg/s/sqrt(s) (the datasheet gives no figure:
// 0.12 deg/s in an hour, what 1 K of warming moves the ZRO at its worst-case +-20 deg/s over
// -40..85 C).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <random>

#include "stride/hal/gyro.h"
#include "stride/math/se2.h"
#include "world/simulation.h"

namespace stride::sim {

inline constexpr double kGyroRadPerDeg = math::kPiDouble / 180.0;

/// A gyro part's datasheet figures (SI: rad, s). Zeros give an ideal gyro.
struct GyroConfig {
  double sample_period_s = 0.01;  // 100 Hz output data rate
  double noise_density_rad_s_sqrt_hz = 0.005 * kGyroRadPerDeg;
  double initial_bias_rad_s = 20.0 * kGyroRadPerDeg;
  double bias_walk_rad_s_sqrt_s = 0.002 * kGyroRadPerDeg;
  double scale_error = 0.03;
  double cross_axis = 0.02;
  double resolution_rad_s = kGyroRadPerDeg / 131.0;
  double range_rad_s = 250.0 * kGyroRadPerDeg;
};

/// One part: its errors drawn from `seed`, then each sample's noise and the bias's walk.
class GyroModel {
 public:
  GyroModel(const GyroConfig& config, std::uint64_t seed);

  /// The z reading after the sensor turned by `turn_rad` (a rotation vector in its own frame)
  /// over `dt_s`: the mean rate of the interval with the part's errors, rad/s.
  double sample(const Eigen::Vector3d& turn_rad, double dt_s);

  double bias_rad_s() const { return bias_rad_s_; }
  double scale_error() const { return scale_error_; }

 private:
  GyroConfig config_;
  std::mt19937_64 rng_;
  double bias_rad_s_ = 0.0;
  double scale_error_ = 0.0;
  double cross_x_ = 0.0, cross_y_ = 0.0;
};

/// The gyro on the simulated robot's imu_link (its root body without one). A read once a
/// sample period has passed since the last sample gives a new one, the mean over that time
/// (the part's low-pass filter, as a box); a read sooner gives the last sample again.
class SimGyro : public hal::Gyro {
 public:
  /// Samples from now on.
  SimGyro(const Simulation& sim, const GyroConfig& config, std::uint64_t seed);
  Status read(hal::YawRate& rate) override;

  const GyroModel& model() const { return model_; }
  /// The sensor frame's yaw about the world's up axis now (truth, rad), for the referee.
  double true_yaw_rad() const;

 private:
  const Simulation* sim_;
  int frame_;
  GyroModel model_;
  double sample_period_s_;
  Eigen::Matrix3d last_rotation_;
  double last_time_s_;
  float last_rate_rad_s_ = 0.0f;
};

}  // namespace stride::sim
