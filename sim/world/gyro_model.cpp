// The simulated MPU-6050 gyro (see gyro_model.h).
#include "world/gyro_model.h"

#include <algorithm>
#include <cmath>

namespace stride::sim {
namespace {

// The gyro's draws come from their own stream, so that adding it leaves the world's other
// sensors' noise as it was.
constexpr std::uint64_t kGyroStream = 0x9e3779b97f4a7c15ull;

}  // namespace

GyroModel::GyroModel(const GyroConfig& config, std::uint64_t seed)
    : config_(config), rng_(seed ^ kGyroStream) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  bias_rad_s_ = config_.initial_bias_rad_s * unit(rng_);
  scale_error_ = config_.scale_error * unit(rng_);
  cross_x_ = config_.cross_axis * unit(rng_);
  cross_y_ = config_.cross_axis * unit(rng_);
}

double GyroModel::sample(const Eigen::Vector3d& turn_rad, double dt_s) {
  if (!(dt_s > 0.0)) return bias_rad_s_;
  std::normal_distribution<double> normal(0.0, 1.0);
  const Eigen::Vector3d rate = turn_rad / dt_s;
  // White rate noise averaged over dt has a standard deviation of density / sqrt(dt).
  const double noise = config_.noise_density_rad_s_sqrt_hz / std::sqrt(dt_s) * normal(rng_);
  double reading = (1.0 + scale_error_) * rate.z() + cross_x_ * rate.x() + cross_y_ * rate.y() +
                   bias_rad_s_ + noise;
  bias_rad_s_ += config_.bias_walk_rad_s_sqrt_s * std::sqrt(dt_s) * normal(rng_);
  reading = std::clamp(reading, -config_.range_rad_s, config_.range_rad_s);
  if (config_.resolution_rad_s > 0.0) {
    reading = std::round(reading / config_.resolution_rad_s) * config_.resolution_rad_s;
  }
  return reading;
}

SimGyro::SimGyro(const Simulation& sim, const GyroConfig& config, std::uint64_t seed)
    : sim_(&sim),
      frame_(sim.model().find_frame("imu_link")),
      model_(config, seed),
      sample_period_s_(config.sample_period_s),
      last_rotation_(sim.frame_pose(frame_).linear()),
      last_time_s_(sim.time_s()) {}

Status SimGyro::read(hal::YawRate& rate) {
  const double now_s = sim_->time_s();
  const double dt_s = now_s - last_time_s_;
  if (dt_s + 1e-9 >= sample_period_s_ && dt_s > 0.0) {
    const Eigen::Matrix3d rotation = sim_->frame_pose(frame_).linear();
    // The turn over the interval in the sensor's frame: R_last^T R_now as a rotation vector.
    const Eigen::AngleAxisd turn(last_rotation_.transpose() * rotation);
    last_rate_rad_s_ = static_cast<float>(model_.sample(turn.angle() * turn.axis(), dt_s));
    last_rotation_ = rotation;
    last_time_s_ = now_s;
  }
  rate.rate_rad_s = last_rate_rad_s_;
  return Status::kOk;
}

double SimGyro::true_yaw_rad() const {
  const Eigen::Vector3d x = sim_->frame_pose(frame_).linear().col(0);
  return std::atan2(x.y(), x.x());
}

}  // namespace stride::sim
