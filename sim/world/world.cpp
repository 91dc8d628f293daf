// The rules every world shares (see world.h).
#include "world.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "stride/math/se2.h"
#include "world/simulation.h"  // WorldConfig

namespace stride::sim {

void World::run(double seconds) {
  const auto n = static_cast<std::uint64_t>(std::llround(seconds / config().step_s));
  for (std::uint64_t i = 0; i < n; ++i) step();
}

Eigen::Isometry3d frame_pose_of(const World& world, const RobotModel& model, int frame) {
  const FrameSpec& f = model.frames[static_cast<std::size_t>(frame < 0 ? 0 : frame)];
  const auto b = static_cast<std::size_t>(f.body);
  // Current body pose x (zero-pose body frame)^-1 x zero-pose frame.
  return world.body_pose(b) * Eigen::Translation3d(-model.bodies[b].com) * f.pose;
}

TiltReading tilt_of(const Eigen::Matrix3d& r) {
  TiltReading t;
  t.roll_rad = std::atan2(r(2, 1), r(2, 2));
  t.pitch_rad = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  return t;
}

bool fallen_rule(const Eigen::Matrix3d& trunk_rotation, double com_z_m, double start_com_z_m) {
  const double up = std::clamp(trunk_rotation(2, 2), -1.0, 1.0);
  return std::acos(up) > 50.0 * math::kPiDouble / 180.0 || com_z_m < 0.55 * start_com_z_m;
}

void update_tilt_sensor(const TiltConfig& config, double step_s, double t_s,
                        const TiltReading& truth, TiltReading& state, TiltReading& reading,
                        double& next_sample_s, std::mt19937_64& rng) {
  const double a = 1.0 - std::exp(-step_s / std::max(config.lag_s, 1e-6));
  state.roll_rad += a * (truth.roll_rad - state.roll_rad);
  state.pitch_rad += a * (truth.pitch_rad - state.pitch_rad);
  if (t_s + 1e-12 >= next_sample_s) {
    std::normal_distribution<double> noise(0.0, config.noise_rad);
    reading.roll_rad = state.roll_rad + noise(rng);
    reading.pitch_rad = state.pitch_rad + noise(rng);
    next_sample_s += config.sample_period_s;
  }
}

bool may_self_collide(const RobotModel& model, int a, int b) {
  auto parent = [&](int body) {
    return body < 0 ? -1 : model.bodies[static_cast<std::size_t>(body)].parent;
  };
  return !(a == b || parent(a) == b || parent(b) == a || parent(parent(a)) == b ||
           parent(parent(b)) == a || (parent(a) == parent(b) && parent(a) >= 0));
}

}  // namespace stride::sim
