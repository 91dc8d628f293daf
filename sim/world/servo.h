// The servo model: a DC motor behind a gearbox with a proportional position loop, gear play
// (backlash), the rotor's inertia and the gear train's friction, powered by a Li-ion pack whose
// voltage sags with its charge and its current. docs/simulator.md "Servos" explains each part.
//
// Pure arithmetic (no ODE here): simulation.cpp turns a ServoDrive's rows into ODE joint rows.
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "robot/urdf_loader.h"
#include "stride/host/servo_file.h"

namespace stride::sim {

/// The servos of a world and the C3024 link that commands them.
struct ServoConfig {
  /// One servo per model joint (model order); empty: generic servos from the URDF's efforts and
  /// speeds (generic_servo). load_robot_servos fills it from a robot's side file.
  std::vector<host::ServoSpec> joints;
  host::BatterySpec battery;
  double initial_charge = 1.0;  // of the pack, 0..1 (1: full, 8.4 V for 2 cells)
  /// Multiplies every stall torque (a randomised world's servo strength).
  double strength_scale = 1.0;
  /// When >= 0, every servo's backlash (rad) instead of its file's.
  double backlash_override_rad = -1.0;
  /// The C3024 board takes a new set of 24 targets at most every this often: its streaming
  /// link at 115200 baud closes a set-targets-and-read loop at 50-60 Hz (measured against
  /// stride-servo-emu, docs/c3024-protocol.md). The stock 9600-baud link is far slower.
  double command_period_s = 0.020;
  /// From the controller's send to the board's receipt of a target set: the frame's time on the
  /// wire plus the host's scheduling (0 in the nominal world; a randomised world draws it).
  double command_latency_s = 0.0;
};

/// The servos of `model`'s joints and its battery from the side file next to its URDF
/// (host::robot_servos_path of model.source; servo names resolve in data/servos). Without a
/// side file `servo` is left as it is (generic servos). Throws host::Error naming the side file
/// and the joint when it names a joint the model lacks.
void load_robot_servos(const RobotModel& model, ServoConfig& servo);

/// A servo from a URDF joint's effort (stall torque) and velocity (no-load speed) at `voltage_v`,
/// with the estimated band, play, rotor and friction of a generic digital servo.
host::ServoSpec generic_servo(double effort_nm, double velocity_rad_s, double voltage_v);

/// Open-circuit voltage of one Li-ion cell at `charge` (0 empty .. 1 full): 4.2 V full, 3.3 V
/// empty, along a typical discharge curve.
double li_ion_cell_voltage(double charge);

/// A pack of Li-ion cells in series: its charge falls with the current drawn (coulomb count);
/// its terminal voltage is the cells' open-circuit voltage minus the sag of its internal
/// resistance under the last current.
class Battery {
 public:
  Battery(const host::BatterySpec& spec, double initial_charge);
  double voltage_v() const { return open_circuit_v() - spec_.internal_resistance_ohm * current_a_; }
  double open_circuit_v() const;
  double charge() const { return charge_; }
  double current_a() const { return current_a_; }
  void draw(double current_a, double seconds);

 private:
  host::BatterySpec spec_;
  double charge_ = 1.0, current_a_ = 0.0;
};

/// A servo's motor at one supply voltage.
struct MotorAt {
  double stall_nm = 0.0;
  double no_load_rad_s = 0.0;
  double torque_per_amp = 0.0;  // stall torque / stall current
};

/// The ratings interpolated linearly in voltage (extrapolated from the nearest two beyond
/// them; one rating scales in proportion to the voltage, as a DC motor's stall torque and
/// no-load speed do), the stall torque times `strength_scale`.
MotorAt motor_at(const host::ServoSpec& spec, double voltage_v, double strength_scale = 1.0);

/// The DC line: stall * u - (stall / no_load) * speed, capped at +-stall.
double dc_motor_torque(const MotorAt& motor, double u, double speed_rad_s);
/// The most torque the motor gives in the direction of `torque_sign` at `speed_rad_s`: the DC
/// line at full drive, capped at stall (never below 0).
double available_torque(const MotorAt& motor, double torque_sign, double speed_rad_s);
/// The position loop's drive fraction: 0 inside the dead band, else error / band within +-1.
double drive_fraction(const host::ServoSpec& spec, double error_rad);

/// What one physics step asks of a joint's rows (simulation.cpp: the hinge's motor row and an
/// angular motor's armature and friction rows).
struct ServoRows {
  bool engaged = true;       // the gears mesh: motor, rotor and friction act on the output
  double motor_vel = 0.0;    // motor row: target speed u * no-load speed
  double motor_fmax = 0.0;   //   its cap, the stall torque (0: torque off)
  double motor_cfm = 0.0;    //   its softness no-load speed / stall: the damper stall / no-load
  double rotor_vel = 0.0;    // armature row: the rotor's speed before the step
  double rotor_cfm = 0.0;    //   step / rotor inertia (0: no rotor row)
  double friction_nm = 0.0;  // friction row's cap
  double u = 0.0;            // the drive fraction
};

/// One servo between physics steps: its motor's present figures and the motor side of the gear
/// play, which turns on its own (rotor inertia, motor torque, friction) while the output is
/// inside the play and meshes with the output at either end of it.
class ServoDrive {
 public:
  ServoDrive(const host::ServoSpec& spec, double strength_scale, double backlash_rad);
  const host::ServoSpec& spec() const { return spec_; }
  double backlash_rad() const { return backlash_rad_; }

  /// At rest at `angle_rad`, the gears meshed.
  void reset(double angle_rad);
  /// The rows of the next step of `step_s`, from the setpoint and the output's angle and speed.
  ServoRows plan(double setpoint_rad, double angle_rad, double speed_rad_s, double voltage_v,
                 bool torque_on, double step_s);
  /// After the step: the output's angle and speed, and the torques the motor row and all the
  /// servo's rows put on it (meshed steps only).
  void finish(double angle_rad, double speed_rad_s, double motor_torque_nm, double gear_torque_nm,
              double step_s);

  const MotorAt& motor() const { return motor_; }
  bool engaged() const { return rows_.engaged; }
  double motor_torque_nm() const { return motor_torque_nm_; }
  double motor_speed_rad_s() const { return motor_speed_; }
  /// |motor torque| / the torque available in its direction at the speed the step started
  /// from (what caps the motor row; 1: full drive).
  double torque_ratio() const;
  /// The current it draws from the pack in the last step (A).
  double current_a() const;

 private:
  host::ServoSpec spec_;
  double strength_scale_ = 1.0, backlash_rad_ = 0.0;
  MotorAt motor_;
  ServoRows rows_;
  double motor_angle_ = 0.0, motor_speed_ = 0.0;  // motor side, at the output's scale
  double start_speed_ = 0.0;                      // the output's speed as the step began
  double side_ = 1.0;                             // which end of the play meshes
  double motor_torque_nm_ = 0.0;
  bool torque_on_ = true;
};

/// Every joint's servo of `model` (model order): `servo`'s, or generic ones from the URDF's
/// efforts and speeds at the pack's nominal voltage, with its strength and backlash overrides.
/// Throws host::Error naming the model when `servo` names a different number of joints.
std::vector<ServoDrive> make_servo_drives(const RobotModel& model, const ServoConfig& servo);

/// The C3024's command link: a target set reaches the board `arrive_s` after it is sent, is
/// latched at the board's next command tick (at most one every command period; of the sets that
/// arrived since the last tick, the newest), then the setpoints ramp to it linearly over its
/// move time.
class CommandLatch {
 public:
  /// Setpoints `q_rad`, nothing in flight, the next tick at once.
  void reset(const std::vector<double>& q_rad);
  /// New targets (missing entries: the present setpoints), clamped to the joints' limits, that
  /// reach the board at `arrive_s`.
  void command(const RobotModel& model, const std::vector<double>& target_rad, double move_time_s,
               double arrive_s);
  /// The setpoints at time `t_s`, latching the newest arrived target set when the board's tick
  /// is due.
  void update(double t_s, double command_period_s);
  const std::vector<double>& setpoints() const { return setpoint_; }

 private:
  struct Sent {
    std::vector<double> target_rad;
    double move_time_s = 0.0, arrive_s = 0.0;
  };
  std::vector<double> setpoint_, ramp_from_, ramp_to_;
  double ramp_start_s_ = 0.0, ramp_time_s_ = 0.0;
  std::deque<Sent> in_flight_;  // in the order sent, which is the order they arrive
  double next_command_s_ = 0.0;
};

/// A run's peaks over every joint and step: the torque ratio (ServoDrive::torque_ratio) of the
/// joints off their stops (within 0.01 rad of a stop the stop carries the load), |speed| / the
/// present no-load speed, and the excursion beyond a joint limit (rad).
struct ServoPeaks {
  double torque_ratio = 0.0, speed_ratio = 0.0, limit_excess_rad = 0.0;
  /// After a step: the joint, its servo, its angle and speed.
  void add(const JointSpec& joint, const ServoDrive& servo, double angle_rad, double speed_rad_s);
};

}  // namespace stride::sim
