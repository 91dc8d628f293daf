// The ODE world with one robot: bodies and hinges from a RobotModel, DC-motor servos on a
// sagging battery (world/servo.h) behind a C3024-like command link, a tilt sensor, foot contacts
// and ground truth. Honest physics:
// the robot moves only through its joint motors (speed- and torque-limited) and the contact
// forces of the floor; nothing holds, pushes or teleports it once the run has started.
//
// Units: SI (m, kg, s, rad, N, N m). Frames: world x forward, y left, z up; floor at z = 0.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "robot/urdf_loader.h"
#include "world/servo.h"
#include "world/world.h"

namespace stride::sim {

/// Everything about the world that is a choice (docs/simulator.md explains each).
struct WorldConfig {
  /// The constraint solver: QuickStep (projected Gauss-Seidel, `quickstep_iterations` sweeps)
  /// or dWorldStep (the exact LCP, cubic in the constraint rows). The exact solver at 2.5 ms is
  /// the cheapest setting whose walks do not change at half the step (docs/simulator.md
  /// "World"); QuickStep's torques and trunk tilt still move at 0.25 ms and 120 iterations.
  enum class Solver { kQuickStep, kExact };
  double step_s = 0.0025;  // fixed physics step; divides the 10 ms control tick
  Solver solver = Solver::kExact;
  /// Contacts as a spring-damper per foot (field-notes.md): ERP = h kp / (h kp + kd),
  /// CFM = 1 / (h kp + kd), spread over the contact points of one geom pair.
  double contact_kp = 3.5e4;      // N/m
  double contact_kd = 700.0;      // N s/m
  double friction = 0.9;          // Coulomb, floor-robot (pyramid approximation)
  double self_friction = 0.5;     // robot-robot
  int quickstep_iterations = 30;  // with Solver::kQuickStep
  double quickstep_sor_w = 1.3;   // QuickStep's over-relaxation (ODE's default)
  /// Contact points dCollide may return per geom pair (at most kMaxContactsPerPair).
  int max_contacts_per_pair = 8;
  /// With the exact solver: each servo's motor and rotor rows folded into one unbounded row, the
  /// motor's cap checked after the step (simulation.cpp, JointRows); the same solution up to
  /// round-off, found faster. The circle's outcome moves with round-off alone: the choice was
  /// made on its distribution over perturbations, no worse folded (docs/simulator.md "Speed").
  bool fold_servo_rows = true;
  bool self_collision = true;  // between bodies more than two joints apart in the tree
  std::uint64_t seed = 1;      // sensor noise
  ServoConfig servo;
  TiltConfig tilt;
};

/// The largest WorldConfig::max_contacts_per_pair.
constexpr int kMaxContactsPerPair = 8;

/// A simulated robot in its world. Not copyable (owns the ODE world).
class Simulation : public World {
 public:
  Simulation(const RobotModel& model, const WorldConfig& config = {});
  ~Simulation() override;
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Places the robot before the run (the only time bodies are set directly): joint angles
  /// `q_rad` (model joint order; missing entries 0), the root body turned to `yaw_rad` with
  /// its lowest point `clearance_m` above the floor at (x_m, y_m). Velocities are zeroed,
  /// servo targets set to `q_rad`, time reset to 0.
  void place(const std::vector<double>& q_rad, double x_m = 0.0, double y_m = 0.0,
             double yaw_rad = 0.0, double clearance_m = 0.0005) override;

  /// Advances one physics step (servo control included).
  void step() override;

  /// Servo targets (model joint order), as the C3024 takes them: latched at its next command
  /// tick, then reached through a linear ramp over `move_time_s` (0: at once).
  void command(const std::vector<double>& target_rad, double move_time_s) override;
  /// Switches every servo's torque on or off (off: only the gear train's rotor and friction
  /// act on the joints).
  void set_torque(bool on);
  /// A constant force on the trunk's centre of mass (world frame, N), applied every step until
  /// set again (zero: none, the default): a push injected as a fault (stride-sim marathon
  /// --faults push=...), the one outside force on the robot.
  void push_trunk(const Eigen::Vector3d& force_n) { trunk_push_n_ = force_n; }

  const RobotModel& model() const { return model_; }
  const WorldConfig& config() const override { return config_; }
  double time_s() const override { return static_cast<double>(steps_) * config_.step_s; }
  std::uint64_t steps() const override { return steps_; }
  /// The solver's runs since place(): one a step, more where folded rows' guesses failed.
  std::uint64_t solves() const { return solves_; }

  std::size_t joint_count() const { return model_.joints.size(); }
  double joint_angle(std::size_t j) const;
  double joint_velocity(std::size_t j) const override;
  /// Torque the servo applied to the child link about the joint axis in the last step (N m):
  /// motor, rotor inertia and gear friction (and the stop, when the joint rests on one), from
  /// ODE's joint feedback or, for folded rows, their laws at the step's end speed.
  double joint_torque(std::size_t j) const override;
  /// A joint's servo (its motor at the present voltage, the gear play) and the pack.
  const ServoDrive& servo(std::size_t j) const { return servos_[j]; }
  const Battery& battery() const { return battery_; }
  /// The servo's current setpoint (after the C3024 latch and ramp).
  double joint_setpoint(std::size_t j) const override { return latch_.setpoints()[j]; }

  /// Ground truth.
  Eigen::Vector3d com() const override;
  Eigen::Isometry3d body_pose(std::size_t body) const override;
  Eigen::Vector3d body_velocity(std::size_t body) const;
  /// Pose of a URDF link's frame (e.g. "camera_link", "imu_link"), -1 -> root.
  Eigen::Isometry3d frame_pose(int frame) const;
  /// Trunk roll/pitch without noise or lag (the truth), and as the sensor reports it.
  TiltReading true_tilt() const override;
  TiltReading tilt() const { return tilt_reading_; }
  /// Vertical floor force on a body in the last step (N); a foot's contact force.
  double floor_force_n(std::size_t body) const override { return floor_force_[body]; }
  /// True once the trunk tilts more than 50 deg or the COM sinks below 55 % of its start.
  bool fallen() const override;
  /// Largest |motor torque| / the torque available at the motor's present speed (the DC line
  /// at full drive, capped at stall; 1 means full drive), and |velocity| / the present no-load
  /// speed, over every joint and step so far. Joints resting on a stop (within 0.01 rad) are
  /// left out of the torque ratio, since there the stop carries the load.
  double max_torque_ratio() const override { return peaks_.torque_ratio; }
  double max_speed_ratio() const { return peaks_.speed_ratio; }
  /// Largest excursion beyond a joint limit seen so far (rad, 0 if none).
  double max_limit_excess_rad() const { return peaks_.limit_excess_rad; }

 private:
  struct Ode;
  struct JointRows;
  // Each joint's rows of the next step (JointRows).
  void control();
  // Sets the rows in ODE (JointRows::fold: folded, else bounded) and runs the solver once.
  void apply_rows();
  void solve();
  // Axial torques on the child of the last step: the hinge's motor (or stop) row, and the
  // gear's rotor and friction rows.
  double hinge_torque(std::size_t j) const;
  double gear_torque(std::size_t j) const;
  void update_tilt();

  RobotModel model_;
  WorldConfig config_;
  std::unique_ptr<Ode> ode_;
  std::uint64_t steps_ = 0, solves_ = 0;
  bool torque_on_ = true;
  CommandLatch latch_;
  std::vector<double> floor_force_;
  std::vector<ServoDrive> servos_;
  std::vector<JointRows> rows_;
  std::vector<double> output_torque_nm_;  // joint_torque of the last step
  Battery battery_;
  ServoPeaks peaks_;
  double start_com_z_ = 0.0;
  int trunk_body_ = 0;
  int imu_frame_ = -1;
  std::mt19937_64 rng_;
  unsigned long ode_rand_ = 0;  // this world's state of ODE's constraint-reordering generator
  TiltReading tilt_state_, tilt_reading_;
  double next_tilt_s_ = 0.0;
  Eigen::Vector3d trunk_push_n_ = Eigen::Vector3d::Zero();
};

}  // namespace stride::sim
