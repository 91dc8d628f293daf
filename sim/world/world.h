// The world `stride-sim stand` and `motion` drive: one robot placed, commanded and stepped, its
// tilt sensor, foot forces and ground truth, behind one interface that each physics engine
// implements (the ODE Simulation, world/simulation.h; MujocoWorld, mujoco/mujoco_world.h). With
// it, the rules both engines share: the tilt sensor, the fall, link frames and self-collision.
//
// Units: SI (m, kg, s, rad, N, N m). Frames: world x forward, y left, z up; floor at z = 0.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <random>
#include <vector>

#include "robot/urdf_loader.h"

namespace stride::sim {

struct WorldConfig;  // world/simulation.h

/// The tilt sensor on the trunk (imu_link): first-order lag and white noise, sampled.
struct TiltConfig {
  double noise_rad = 0.5 * 3.14159265358979323846 / 180.0;  // standard deviation
  double lag_s = 0.03;                                      // time constant
  double sample_period_s = 0.01;
};

/// Trunk roll/pitch (rad), as stride::hal::Tilt defines them.
struct TiltReading {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
};

/// A simulated robot in its world, whichever engine moves it.
class World {
 public:
  virtual ~World() = default;

  /// Places the robot before the run (the only time bodies are set directly): joint angles
  /// `q_rad` (model joint order; missing entries 0), the root body turned to `yaw_rad` with
  /// its lowest point `clearance_m` above the floor at (x_m, y_m). Velocities are zeroed,
  /// servo targets set to `q_rad`, time reset to 0.
  virtual void place(const std::vector<double>& q_rad, double x_m = 0.0, double y_m = 0.0,
                     double yaw_rad = 0.0, double clearance_m = 0.0005) = 0;
  /// Advances one physics step (servo control included).
  virtual void step() = 0;
  /// Advances by `seconds` (rounded to whole steps).
  void run(double seconds);
  /// Servo targets (model joint order), latched at the C3024's next command tick, then reached
  /// through a linear ramp over `move_time_s` (0: at once).
  virtual void command(const std::vector<double>& target_rad, double move_time_s) = 0;

  virtual const WorldConfig& config() const = 0;
  virtual double time_s() const = 0;
  virtual std::uint64_t steps() const = 0;

  virtual double joint_velocity(std::size_t j) const = 0;
  /// Torque the servo put on the child link about the joint axis in the last step (N m).
  virtual double joint_torque(std::size_t j) const = 0;
  /// The servo's current setpoint (after the C3024 latch and ramp).
  virtual double joint_setpoint(std::size_t j) const = 0;

  /// Ground truth: the COM, a body's pose (at its COM, axes as the world's in the zero pose).
  virtual Eigen::Vector3d com() const = 0;
  virtual Eigen::Isometry3d body_pose(std::size_t body) const = 0;
  /// Trunk roll/pitch without noise or lag.
  virtual TiltReading true_tilt() const = 0;
  /// Vertical floor force on a body in the last step (N); a foot's contact force.
  virtual double floor_force_n(std::size_t body) const = 0;
  /// fallen_rule on the trunk and the COM.
  virtual bool fallen() const = 0;
  /// Largest |motor torque| / the torque available at the motor's present speed over every
  /// joint off its stops and every step so far (ServoPeaks, world/servo.h).
  virtual double max_torque_ratio() const = 0;
};

/// Pose of `model`'s link frame `frame` (-1: the first) in `world`.
Eigen::Isometry3d frame_pose_of(const World& world, const RobotModel& model, int frame);

/// Roll and pitch of a frame whose rotation to the world is `r`.
TiltReading tilt_of(const Eigen::Matrix3d& r);

/// Fallen: the trunk tilts more than 50 deg from upright or the COM has sunk below 55 % of
/// its height at the start.
bool fallen_rule(const Eigen::Matrix3d& trunk_rotation, double com_z_m, double start_com_z_m);

/// One physics step of `step_s` of the tilt sensor at time `t_s`: `state` lags towards `truth`;
/// at each sample time (`next_sample_s`, advanced) `reading` becomes the state plus noise.
void update_tilt_sensor(const TiltConfig& config, double step_s, double t_s,
                        const TiltReading& truth, TiltReading& state, TiltReading& reading,
                        double& next_sample_s, std::mt19937_64& rng);

/// Whether bodies a and b may touch: only when more than two joints apart in the tree (never a
/// body with itself, its parent, its grandparent or its sibling).
bool may_self_collide(const RobotModel& model, int a, int b);

}  // namespace stride::sim
