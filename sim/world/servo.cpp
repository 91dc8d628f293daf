// The servo model and the battery (see servo.h).
#include "servo.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>

#include "stride/host/data_dir.h"
#include "stride/host/error.h"
#include "stride/math/se2.h"

namespace stride::sim {
namespace {

constexpr double kRadPerDeg = math::kPiDouble / 180.0;

// A generic digital servo, for URDFs without a side file (all estimates): the band and dead
// band of data/servos/hsr-5990tg.yaml, a play of 0.3 deg (Dynamixel MX: 0.33 deg), a rotor of
// 5e-4 kg m^2 and a friction of 2 % per N m of stall (the MX-106's identified 4.2e-3 and
// 0.1-0.2 N m scale so), 1 N m/A and 10 mA at rest.
constexpr double kGenericBandRad = 3.0 * kRadPerDeg;
constexpr double kGenericDeadBandRad = 0.1 * kRadPerDeg;
constexpr double kGenericBacklashRad = 0.3 * kRadPerDeg;
constexpr double kGenericRotorPerNm = 5e-4;
constexpr double kGenericFrictionPerNm = 0.02;
constexpr double kGenericTorquePerAmp = 1.0;
constexpr double kGenericIdleA = 0.01;

// A typical Li-ion (NMC) cell's open-circuit voltage at 0, 10, ..., 100 % charge, read off
// published low-rate discharge curves (an estimate; the shape matters more than the digits).
constexpr std::array<double, 11> kCellVolts = {3.30, 3.50, 3.62, 3.68, 3.72, 3.76,
                                               3.82, 3.89, 3.97, 4.06, 4.20};

double lerp(double a, double b, double t) { return a + t * (b - a); }

}  // namespace

void load_robot_servos(const RobotModel& model, ServoConfig& servo) {
  const std::string side = host::robot_servos_path(model.source);
  if (!std::filesystem::exists(side)) return;
  const host::RobotServos robot = host::load_robot_servos(side, host::data_path("servos"));
  servo.joints.assign(model.joints.size(), robot.default_servo);
  for (const auto& [name, spec] : robot.joint_servos) {
    const int j = model.find_joint(name);
    if (j < 0) throw host::Error(side + ": joints." + name + ": the robot has no such joint");
    servo.joints[static_cast<std::size_t>(j)] = spec;
  }
  servo.battery = robot.battery;
}

host::ServoSpec generic_servo(double effort_nm, double velocity_rad_s, double voltage_v) {
  host::ServoSpec s;
  s.model = "generic (URDF effort and velocity)";
  s.ratings = {{voltage_v, effort_nm, velocity_rad_s, effort_nm / kGenericTorquePerAmp}};
  s.proportional_band_rad = kGenericBandRad;
  s.dead_band_rad = kGenericDeadBandRad;
  s.backlash_rad = kGenericBacklashRad;
  s.rotor_inertia_kg_m2 = kGenericRotorPerNm * effort_nm;
  s.friction_nm = kGenericFrictionPerNm * effort_nm;
  s.idle_current_a = kGenericIdleA;
  return s;
}

double li_ion_cell_voltage(double charge) {
  const double x = std::clamp(charge, 0.0, 1.0) * 10.0;
  const auto i = std::min(static_cast<std::size_t>(x), kCellVolts.size() - 2);
  return lerp(kCellVolts[i], kCellVolts[i + 1], x - static_cast<double>(i));
}

Battery::Battery(const host::BatterySpec& spec, double initial_charge)
    : spec_(spec), charge_(std::clamp(initial_charge, 0.0, 1.0)) {}

double Battery::open_circuit_v() const { return spec_.cells * li_ion_cell_voltage(charge_); }

void Battery::draw(double current_a, double seconds) {
  current_a_ = current_a;
  charge_ = std::max(0.0, charge_ - current_a * seconds / (3600.0 * spec_.capacity_ah));
}

MotorAt motor_at(const host::ServoSpec& spec, double voltage_v, double strength_scale) {
  const auto& r = spec.ratings;
  double stall = 0.0, speed = 0.0, current = 0.0;
  if (r.size() == 1) {
    const double k = voltage_v / r[0].voltage_v;
    stall = k * r[0].stall_torque_nm;
    speed = k * r[0].no_load_speed_rad_s;
    current = k * r[0].stall_current_a;
  } else {
    std::size_t i = 0;
    while (i + 2 < r.size() && voltage_v > r[i + 1].voltage_v) ++i;
    const double t = (voltage_v - r[i].voltage_v) / (r[i + 1].voltage_v - r[i].voltage_v);
    stall = lerp(r[i].stall_torque_nm, r[i + 1].stall_torque_nm, t);
    speed = lerp(r[i].no_load_speed_rad_s, r[i + 1].no_load_speed_rad_s, t);
    current = lerp(r[i].stall_current_a, r[i + 1].stall_current_a, t);
  }
  // A flat pack far below the ratings leaves a motor too weak to matter, never a negative one.
  constexpr double kTiny = 1e-6;
  MotorAt m;
  m.stall_nm = std::max(kTiny, stall * strength_scale);
  m.no_load_rad_s = std::max(kTiny, speed);
  m.torque_per_amp = std::max(kTiny, stall) / std::max(kTiny, current);
  return m;
}

double dc_motor_torque(const MotorAt& m, double u, double speed_rad_s) {
  const double t = m.stall_nm * u - m.stall_nm / m.no_load_rad_s * speed_rad_s;
  return std::clamp(t, -m.stall_nm, m.stall_nm);
}

double available_torque(const MotorAt& m, double torque_sign, double speed_rad_s) {
  const double along = torque_sign >= 0.0 ? speed_rad_s : -speed_rad_s;
  return std::clamp(m.stall_nm * (1.0 - along / m.no_load_rad_s), 0.0, m.stall_nm);
}

double drive_fraction(const host::ServoSpec& spec, double error_rad) {
  if (std::abs(error_rad) < spec.dead_band_rad) return 0.0;
  return std::clamp(error_rad / spec.proportional_band_rad, -1.0, 1.0);
}

ServoDrive::ServoDrive(const host::ServoSpec& spec, double strength_scale, double backlash_rad)
    : spec_(spec), strength_scale_(strength_scale), backlash_rad_(std::max(0.0, backlash_rad)) {}

void ServoDrive::reset(double angle_rad) {
  side_ = 1.0;
  motor_angle_ = angle_rad + 0.5 * backlash_rad_;
  motor_speed_ = 0.0;
  motor_torque_nm_ = 0.0;
  rows_ = ServoRows{};
}

ServoRows ServoDrive::plan(double setpoint_rad, double angle_rad, double speed_rad_s,
                           double voltage_v, bool torque_on, double step_s) {
  motor_ = motor_at(spec_, voltage_v, strength_scale_);
  torque_on_ = torque_on;
  start_speed_ = speed_rad_s;
  const double half = 0.5 * backlash_rad_;
  ServoRows rows;
  // Meshed at either end of the play (always, without play).
  rows.engaged = half <= 0.0 || std::abs(motor_angle_ - angle_rad) >= half * (1.0 - 1e-9);
  if (half <= 0.0) motor_speed_ = speed_rad_s;
  rows.u = torque_on ? drive_fraction(spec_, setpoint_rad - angle_rad) : 0.0;
  rows.motor_vel = rows.u * motor_.no_load_rad_s;
  rows.motor_fmax = torque_on ? motor_.stall_nm : 0.0;
  rows.motor_cfm = motor_.no_load_rad_s / motor_.stall_nm;
  rows.rotor_vel = motor_speed_;
  rows.rotor_cfm = spec_.rotor_inertia_kg_m2 > 0.0 ? step_s / spec_.rotor_inertia_kg_m2 : 0.0;
  rows.friction_nm = spec_.friction_nm;
  rows_ = rows;
  return rows;
}

void ServoDrive::finish(double angle_rad, double speed_rad_s, double motor_torque_nm,
                        double gear_torque_nm, double step_s) {
  const double half = 0.5 * backlash_rad_;
  if (rows_.engaged) {
    motor_torque_nm_ = motor_torque_nm;
    motor_speed_ = speed_rad_s;
    // A mesh only pushes: once the gears would pull on the output they part, a hair inside
    // the play, and the motor side turns on its own from the next step.
    const bool parting = half > 0.0 && gear_torque_nm * side_ < 0.0;
    motor_angle_ = angle_rad + side_ * half * (parting ? 1.0 - 1e-6 : 1.0);
    return;
  }
  // The motor side alone: rotor inertia J driven by the DC line (implicit in its speed) and
  // slowed by the gear friction.
  const double kd = torque_on_ ? motor_.stall_nm / motor_.no_load_rad_s : 0.0;
  const double drive = torque_on_ ? motor_.stall_nm * rows_.u : 0.0;
  const double j = spec_.rotor_inertia_kg_m2;
  double w = 0.0;
  if (j > 0.0) {
    w = (j * motor_speed_ + step_s * drive) / (j + step_s * kd);
    const double slow = step_s * spec_.friction_nm / (j + step_s * kd);
    w = std::abs(w) <= slow ? 0.0 : w - std::copysign(slow, w);
  } else if (kd > 0.0 && std::abs(drive) > spec_.friction_nm) {
    w = (drive - std::copysign(spec_.friction_nm, drive)) / kd;
  }
  motor_speed_ = w;
  motor_torque_nm_ = dc_motor_torque(motor_, rows_.u, w);
  motor_angle_ += step_s * w;
  const double gap = motor_angle_ - angle_rad;
  if (std::abs(gap) >= half) {  // the play has closed: the gears mesh at this end
    side_ = gap >= 0.0 ? 1.0 : -1.0;
    motor_angle_ = angle_rad + side_ * half;
  }
}

double ServoDrive::torque_ratio() const {
  const double sign = motor_torque_nm_ >= 0.0 ? 1.0 : -1.0;
  // Meshed, the motor row's cap is the line at the step's start speed and its damper the line at
  // the end speed (motor_speed_): the torque lies under the larger of the two. A step whose
  // speed jumps (a landing, the play closing) may push against the start's direction, where the
  // line at the start speed alone leaves almost nothing.
  const double available = rows_.engaged ? std::max(available_torque(motor_, sign, start_speed_),
                                                    available_torque(motor_, sign, motor_speed_))
                                         : available_torque(motor_, sign, motor_speed_);
  // Near the no-load speed both vanish: torques under 5 % of stall (the read-back's residual
  // is a few hundredths of a N m) never count as full drive.
  return std::abs(motor_torque_nm_) / std::max(available, 0.05 * motor_.stall_nm);
}

double ServoDrive::current_a() const {
  // Drive fraction u of the motor's current tau / kt: what the H-bridge draws from the pack
  // (no regeneration into it).
  const double motor = torque_on_ ? rows_.u * motor_torque_nm_ / motor_.torque_per_amp : 0.0;
  return spec_.idle_current_a + std::max(0.0, motor);
}

std::vector<ServoDrive> make_servo_drives(const RobotModel& model, const ServoConfig& servo) {
  const std::size_t nj = model.joints.size();
  if (!servo.joints.empty() && servo.joints.size() != nj) {
    throw host::Error(model.source + ": " + std::to_string(servo.joints.size()) +
                      " servos given for " + std::to_string(nj) + " joints");
  }
  // The URDF's effort and velocity, when no servo file names the servos, at the pack's
  // nominal voltage (3.7 V a cell).
  const double nominal_v = 3.7 * servo.battery.cells;
  std::vector<ServoDrive> drives;
  for (std::size_t j = 0; j < nj; ++j) {
    const JointSpec& joint = model.joints[j];
    const host::ServoSpec spec =
        servo.joints.empty() ? generic_servo(joint.effort_nm, joint.velocity_radps, nominal_v)
                             : servo.joints[j];
    drives.emplace_back(
        spec, servo.strength_scale,
        servo.backlash_override_rad >= 0.0 ? servo.backlash_override_rad : spec.backlash_rad);
  }
  return drives;
}

void CommandLatch::reset(const std::vector<double>& q_rad) {
  setpoint_ = ramp_from_ = ramp_to_ = q_rad;
  ramp_start_s_ = ramp_time_s_ = 0.0;
  in_flight_.clear();
  next_command_s_ = 0.0;
}

void CommandLatch::command(const RobotModel& model, const std::vector<double>& target,
                           double move_time_s, double arrive_s) {
  // Entries the set does not name keep the setpoints the board holds when the set is sent.
  Sent sent{setpoint_, std::max(0.0, move_time_s), arrive_s};
  for (std::size_t j = 0; j < sent.target_rad.size() && j < target.size(); ++j) {
    const JointSpec& spec = model.joints[j];
    sent.target_rad[j] =
        spec.limited ? std::clamp(target[j], spec.lower_rad, spec.upper_rad) : target[j];
  }
  in_flight_.push_back(std::move(sent));
}

void CommandLatch::update(double t, double command_period_s) {
  const auto arrived = [t](const Sent& sent) { return sent.arrive_s <= t + 1e-12; };
  if (!in_flight_.empty() && arrived(in_flight_.front()) && t + 1e-12 >= next_command_s_) {
    while (in_flight_.size() > 1 && arrived(in_flight_[1])) in_flight_.pop_front();
    ramp_from_ = setpoint_;
    ramp_to_ = std::move(in_flight_.front().target_rad);
    ramp_start_s_ = t;
    ramp_time_s_ = in_flight_.front().move_time_s;
    in_flight_.pop_front();
    next_command_s_ = t + command_period_s;
  }
  const double k =
      ramp_time_s_ > 0.0 ? std::clamp((t - ramp_start_s_) / ramp_time_s_, 0.0, 1.0) : 1.0;
  for (std::size_t j = 0; j < setpoint_.size(); ++j) {
    setpoint_[j] = ramp_from_[j] + k * (ramp_to_[j] - ramp_from_[j]);
  }
}

void ServoPeaks::add(const JointSpec& spec, const ServoDrive& servo, double qj, double speed) {
  const bool at_stop = spec.limited && (qj < spec.lower_rad + 0.01 || qj > spec.upper_rad - 0.01);
  if (!at_stop) torque_ratio = std::max(torque_ratio, servo.torque_ratio());
  speed_ratio = std::max(speed_ratio, std::abs(speed) / servo.motor().no_load_rad_s);
  if (spec.limited) {
    limit_excess_rad = std::max({limit_excess_rad, spec.lower_rad - qj, qj - spec.upper_rad});
  }
}

}  // namespace stride::sim
