// The robot's world in MuJoCo, a second engine beside ODE (world/simulation.h) to check a walk
// against: the same RobotModel (bodies, hinges with their limits, inertias, collision boxes) as
// MJCF with a free-floating root, the same servos (world/servo.h: DC motor as an implicit damper
// and a drive torque, rotor inertia as armature, gear friction as frictionloss, gear play, the
// pack, the C3024 latch), the same tilt sensor, fall rule and self-collision rule (world/world.h),
// contacts matched to WorldConfig's spring-damper and friction. docs/simulator.md "MuJoCo".
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "robot/urdf_loader.h"
#include "world/servo.h"
#include "world/simulation.h"
#include "world/world.h"

struct mjModel_;
struct mjData_;

namespace stride::sim {

/// The MJCF of `model` in `config`'s world: one body per model body (frame at its COM, axes as
/// the world's in the zero pose), a free joint on the root, hinges with their limits, the
/// floor, and an <exclude> for every body pair may_self_collide refuses.
std::string mujoco_mjcf(const RobotModel& model, const WorldConfig& config);

/// A simulated robot in MuJoCo. Not copyable (owns the MuJoCo model and data). WorldConfig's
/// solver fields (solver, quickstep_*, max_contacts_per_pair) are ODE's and are not used.
class MujocoWorld : public World {
 public:
  /// Throws host::Error naming the model when MuJoCo refuses its MJCF.
  MujocoWorld(const RobotModel& model, const WorldConfig& config = {});
  ~MujocoWorld() override;
  MujocoWorld(const MujocoWorld&) = delete;
  MujocoWorld& operator=(const MujocoWorld&) = delete;

  void place(const std::vector<double>& q_rad, double x_m = 0.0, double y_m = 0.0,
             double yaw_rad = 0.0, double clearance_m = 0.0005) override;
  void step() override;
  void command(const std::vector<double>& target_rad, double move_time_s) override;

  const WorldConfig& config() const override { return config_; }
  double time_s() const override { return static_cast<double>(steps_) * config_.step_s; }
  std::uint64_t steps() const override { return steps_; }

  double joint_angle(std::size_t j) const;
  double joint_velocity(std::size_t j) const override;
  double joint_torque(std::size_t j) const override { return joint_torque_[j]; }
  double joint_setpoint(std::size_t j) const override { return latch_.setpoints()[j]; }

  Eigen::Vector3d com() const override;
  Eigen::Isometry3d body_pose(std::size_t body) const override;
  TiltReading true_tilt() const override;
  TiltReading tilt() const { return tilt_reading_; }
  double floor_force_n(std::size_t body) const override { return floor_force_[body]; }
  bool fallen() const override;
  double max_torque_ratio() const override { return peaks_.torque_ratio; }
  double max_speed_ratio() const { return peaks_.speed_ratio; }
  double max_limit_excess_rad() const { return peaks_.limit_excess_rad; }
  const Battery& battery() const { return battery_; }

 private:
  void control();
  void measure();

  RobotModel model_;
  WorldConfig config_;
  mjModel_* m_ = nullptr;
  mjData_* d_ = nullptr;
  std::vector<int> body_id_;             // MuJoCo body of each model body
  std::vector<int> qpos_adr_, dof_adr_;  // of each model joint
  std::vector<int> geom_body_;           // model body of each MuJoCo geom (-1: the floor)
  std::uint64_t steps_ = 0;
  CommandLatch latch_;
  std::vector<ServoDrive> servos_;
  std::vector<ServoRows> rows_;        // the last step's, per joint
  std::vector<char> damper_;           // the motor's damper implicit in the last step
  std::vector<double> capped_torque_;  // the motor's torque in the last step, damper off
  std::vector<double> joint_torque_, floor_force_;
  Battery battery_;
  ServoPeaks peaks_;
  double start_com_z_ = 0.0;
  int trunk_body_ = 0;
  int imu_frame_ = -1;
  std::mt19937_64 rng_;
  TiltReading tilt_state_, tilt_reading_;
  double next_tilt_s_ = 0.0;
};

}  // namespace stride::sim
