// The MuJoCo world (see mujoco_world.h).
#include "mujoco_world.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <sstream>

#include "stride/host/error.h"
#include "stride/math/se2.h"

namespace stride::sim {
namespace {

constexpr const char* kModelFile = "robot.xml";
// Contacts the robot may have at once (its boxes on the floor and on each other) and the
// constraint rows they take; far above what a walk uses.
constexpr int kMaxContacts = 200;
constexpr int kMaxConstraintRows = 1000;

// MuJoCo prints its warnings on stdout, where the JSON goes; the world reads them from its
// counters instead (MujocoWorld::step).
void quiet_warning(const char*) {}

std::string body_name(std::size_t b) { return "b" + std::to_string(b); }
std::string joint_name(std::size_t j) { return "j" + std::to_string(j); }

void put(std::ostream& out, const Eigen::Vector3d& v) {
  out << v.x() << ' ' << v.y() << ' ' << v.z();
}

// One body and, nested in it, its children: the frame at the body's COM (axes as the world's
// in the zero pose), so that positions are zero-pose world differences.
void write_body(std::ostream& out, const RobotModel& model, std::size_t b,
                const std::vector<std::vector<std::size_t>>& children,
                const Eigen::Vector3d& parent_com) {
  const BodySpec& body = model.bodies[b];
  out << "<body name=\"" << body_name(b) << "\" pos=\"";
  put(out, body.com - parent_com);
  out << "\">\n";
  if (body.joint < 0) {
    out << "<freejoint name=\"root\"/>\n";
  } else {
    const auto j = static_cast<std::size_t>(body.joint);
    const JointSpec& joint = model.joints[j];
    out << "<joint name=\"" << joint_name(j) << "\" type=\"hinge\" pos=\"";
    put(out, joint.anchor - body.com);
    out << "\" axis=\"";
    put(out, joint.axis);
    if (joint.limited) {
      out << "\" limited=\"true\" range=\"" << std::max(joint.lower_rad, -math::kPiDouble) << ' '
          << std::min(joint.upper_rad, math::kPiDouble);
    } else {
      out << "\" limited=\"false";
    }
    out << "\"/>\n";
  }
  const Eigen::Matrix3d& I = body.inertia;
  out << "<inertial pos=\"0 0 0\" mass=\"" << body.mass_kg << "\" fullinertia=\"" << I(0, 0) << ' '
      << I(1, 1) << ' ' << I(2, 2) << ' ' << I(0, 1) << ' ' << I(0, 2) << ' ' << I(1, 2)
      << "\"/>\n";
  for (const GeomSpec& g : body.geoms) {
    out << "<geom ";
    switch (g.kind) {
      case GeomSpec::Kind::kBox:
        out << "type=\"box\" size=\"";
        put(out, 0.5 * g.size);
        break;
      case GeomSpec::Kind::kCylinder:  // radius, length along z (as ODE's)
        out << "type=\"cylinder\" size=\"" << g.size.x() << ' ' << 0.5 * g.size.y();
        break;
      case GeomSpec::Kind::kSphere: out << "type=\"sphere\" size=\"" << g.size.x(); break;
    }
    const Eigen::Quaterniond q(g.pose.linear());
    out << "\" pos=\"";
    put(out, g.pose.translation() - body.com);
    out << "\" quat=\"" << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z() << "\"/>\n";
  }
  for (std::size_t c : children[b]) write_body(out, model, c, children, body.com);
  out << "</body>\n";
}

}  // namespace

std::string mujoco_mjcf(const RobotModel& model, const WorldConfig& config) {
  // ODE's contact is a spring-damper kp, kd per geom pair; MuJoCo's is a reference dynamics in
  // acceleration: the same natural frequency and damping ratio for the whole robot's mass on
  // one pair give its time constant sqrt(m / kp) and damping ratio kd / (2 sqrt(kp m)).
  const double mass = model.total_mass_kg();
  const double timeconst = std::sqrt(mass / config.contact_kp);
  const double dampratio = config.contact_kd / (2.0 * std::sqrt(config.contact_kp * mass));
  // Joint limits and gear friction as stiff as MuJoCo keeps stable: two steps.
  const double stiff = 2.0 * config.step_s;
  std::ostringstream out;
  out.precision(17);
  out << "<mujoco model=\"robot\">\n"
      << "<compiler angle=\"radian\" inertiafromgeom=\"false\" boundmass=\"0\" "
         "boundinertia=\"0\"/>\n"
      << "<option timestep=\"" << config.step_s
      << "\" integrator=\"implicit\" gravity=\"0 0 -9.81\" cone=\"pyramidal\" "
         "jacobian=\"dense\"/>\n"
      << "<size nconmax=\"" << kMaxContacts << "\" njmax=\"" << kMaxConstraintRows
      << "\"/>\n"
      // Robot-robot friction on every robot geom; the floor's larger one wins floor-robot
      // pairs (MuJoCo takes the larger of a pair's two). Without self-collision the robot's
      // geoms meet the floor only (contype 2 & conaffinity 1 is 0 between robot geoms).
      << "<default><geom condim=\"3\" friction=\"" << config.self_friction << " 0 0\" solref=\""
      << timeconst << ' ' << dampratio << "\" contype=\"" << (config.self_collision ? 1 : 2)
      << "\" conaffinity=\"1\"/><joint solreflimit=\"" << stiff << " 1\" solreffriction=\"" << stiff
      << " 1\"/></default>\n"
      << "<worldbody>\n"
      << "<geom name=\"floor\" type=\"plane\" size=\"0 0 1\" contype=\"1\" conaffinity=\"2\" "
         "friction=\""
      << config.friction << " 0 0\"/>\n";
  std::vector<std::vector<std::size_t>> children(model.bodies.size());
  for (std::size_t b = 1; b < model.bodies.size(); ++b) {
    children[static_cast<std::size_t>(model.bodies[b].parent)].push_back(b);
  }
  write_body(out, model, 0, children, Eigen::Vector3d::Zero());
  out << "</worldbody>\n<contact>\n";
  if (config.self_collision) {
    for (std::size_t a = 0; a < model.bodies.size(); ++a) {
      for (std::size_t b = a + 1; b < model.bodies.size(); ++b) {
        if (!may_self_collide(model, static_cast<int>(a), static_cast<int>(b))) {
          out << "<exclude body1=\"" << body_name(a) << "\" body2=\"" << body_name(b) << "\"/>\n";
        }
      }
    }
  }
  out << "</contact>\n</mujoco>\n";
  return out.str();
}

MujocoWorld::MujocoWorld(const RobotModel& model, const WorldConfig& config)
    : model_(model),
      config_(config),
      battery_(config.servo.battery, config.servo.initial_charge),
      rng_(config.seed) {
  mju_user_warning = quiet_warning;
  const std::string xml = mujoco_mjcf(model_, config_);
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kModelFile, static_cast<int>(xml.size())) != 0) {
    throw host::Error(model_.source + ": MuJoCo: cannot make its model file");
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), kModelFile)], xml.data(), xml.size());
  std::array<char, 1000> error{};
  m_ = mj_loadXML(kModelFile, vfs.get(), error.data(), static_cast<int>(error.size()));
  mj_deleteVFS(vfs.get());
  if (m_ == nullptr) throw host::Error(model_.source + ": MuJoCo: " + error.data());
  d_ = mj_makeData(m_);

  const std::size_t nb = model_.bodies.size(), nj = model_.joints.size();
  for (std::size_t b = 0; b < nb; ++b) {
    body_id_.push_back(mj_name2id(m_, mjOBJ_BODY, body_name(b).c_str()));
  }
  for (std::size_t j = 0; j < nj; ++j) {
    const int id = mj_name2id(m_, mjOBJ_JOINT, joint_name(j).c_str());
    qpos_adr_.push_back(m_->jnt_qposadr[id]);
    dof_adr_.push_back(m_->jnt_dofadr[id]);
  }
  geom_body_.assign(static_cast<std::size_t>(m_->ngeom), -1);
  for (int g = 0; g < m_->ngeom; ++g) {
    const auto b = std::find(body_id_.begin(), body_id_.end(), m_->geom_bodyid[g]);
    if (b != body_id_.end())
      geom_body_[static_cast<std::size_t>(g)] = static_cast<int>(b - body_id_.begin());
  }
  servos_ = make_servo_drives(model_, config_.servo);
  rows_.assign(nj, ServoRows{});
  damper_.assign(nj, 0);
  capped_torque_.assign(nj, 0.0);
  joint_torque_.assign(nj, 0.0);
  floor_force_.assign(nb, 0.0);
  imu_frame_ = model_.find_frame("imu_link");
  trunk_body_ = imu_frame_ >= 0 ? model_.frames[static_cast<std::size_t>(imu_frame_)].body : 0;
  place(std::vector<double>(nj, 0.0));
}

MujocoWorld::~MujocoWorld() {
  mj_deleteData(d_);
  mj_deleteModel(m_);
}

void MujocoWorld::place(const std::vector<double>& q_in, double x, double y, double yaw,
                        double clearance) {
  mj_resetData(m_, d_);
  std::vector<double> q(model_.joints.size(), 0.0);
  for (std::size_t j = 0; j < q.size() && j < q_in.size(); ++j) q[j] = q_in[j];
  for (std::size_t j = 0; j < q.size(); ++j) d_->qpos[qpos_adr_[j]] = q[j];
  // The root: its zero-pose frame turned by yaw about the origin's z and moved to (x, y).
  const Eigen::AngleAxisd turn(yaw, Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d root = Eigen::Translation3d(x, y, 0.0) * turn * model_.bodies[0].com;
  const Eigen::Quaterniond quat(turn);
  const int root_adr = m_->jnt_qposadr[m_->body_jntadr[body_id_[0]]];
  mjtNum* root_q = d_->qpos + root_adr;
  root_q[0] = root.x();
  root_q[1] = root.y();
  root_q[2] = root.z();
  root_q[3] = quat.w();
  root_q[4] = quat.x();
  root_q[5] = quat.y();
  root_q[6] = quat.z();
  mj_kinematics(m_, d_);
  // Lift so the lowest point of the robot's geoms is `clearance` above the floor.
  double lowest = std::numeric_limits<double>::infinity();
  for (int g = 0; g < m_->ngeom; ++g) {
    if (geom_body_[static_cast<std::size_t>(g)] < 0) continue;
    const mjtNum* r = d_->geom_xmat + 9 * g;  // row-major: r[6..8] is the world z row
    const mjtNum* s = m_->geom_size + 3 * g;
    double reach = 0.0;
    switch (m_->geom_type[g]) {
      case mjGEOM_BOX:
        reach = std::abs(r[6]) * s[0] + std::abs(r[7]) * s[1] + std::abs(r[8]) * s[2];
        break;
      case mjGEOM_CYLINDER:
        reach = std::abs(r[8]) * s[1] + s[0] * std::sqrt(std::max(0.0, 1.0 - r[8] * r[8]));
        break;
      default: reach = s[0]; break;
    }
    lowest = std::min(lowest, d_->geom_xpos[3 * g + 2] - reach);
  }
  if (!std::isfinite(lowest)) lowest = 0.0;
  root_q[2] += clearance - lowest;
  mj_forward(m_, d_);

  latch_.reset(q);
  for (std::size_t j = 0; j < q.size(); ++j) servos_[j].reset(q[j]);
  battery_ = Battery(config_.servo.battery, config_.servo.initial_charge);
  std::fill(joint_torque_.begin(), joint_torque_.end(), 0.0);
  std::fill(floor_force_.begin(), floor_force_.end(), 0.0);
  steps_ = 0;
  peaks_ = ServoPeaks{};
  start_com_z_ = com().z();
  rng_.seed(config_.seed);
  tilt_state_ = tilt_reading_ = true_tilt();
  next_tilt_s_ = 0.0;
}

void MujocoWorld::command(const std::vector<double>& target, double move_time_s) {
  latch_.command(model_, target, move_time_s, time_s() + config_.servo.command_latency_s);
}

double MujocoWorld::joint_angle(std::size_t j) const { return d_->qpos[qpos_adr_[j]]; }

double MujocoWorld::joint_velocity(std::size_t j) const { return d_->qvel[dof_adr_[j]]; }

void MujocoWorld::control() {
  latch_.update(time_s(), config_.servo.command_period_s);
  const std::vector<double>& setpoint = latch_.setpoints();
  const double volts = battery_.voltage_v();
  const double h = config_.step_s;
  for (std::size_t j = 0; j < servos_.size(); ++j) {
    const int dof = dof_adr_[j];
    const double w = joint_velocity(j);
    const ServoRows rows = servos_[j].plan(setpoint[j], joint_angle(j), w, volts, true, h);
    rows_[j] = rows;
    // The DC motor: the damper kd = stall / no-load speed (MuJoCo's joint damping, implicit in
    // the new speed) pulling towards u x no-load speed, i.e. the drive kd u no-load speed as an
    // applied torque. Where the line at the step's start speed is beyond the torque available
    // in its direction the motor gives just that, as a torque of its own (the damper off).
    const MotorAt& motor = servos_[j].motor();
    const double kd = 1.0 / rows.motor_cfm;
    const double line = kd * (rows.motor_vel - w);
    const double cap =
        rows.engaged ? std::min(rows.motor_fmax, available_torque(motor, line, w)) : 0.0;
    damper_[j] = rows.engaged && std::abs(line) <= cap;
    m_->dof_damping[dof] = damper_[j] ? kd : 0.0;
    capped_torque_[j] = damper_[j] ? 0.0 : std::copysign(cap, line);
    double applied = damper_[j] ? kd * rows.motor_vel : capped_torque_[j];
    // The rotor: armature J while the gears mesh, plus J (rotor speed - speed) / h, so that the
    // step's torque is J (rotor speed - new speed) / h, an inertia J turning at the rotor's speed.
    const bool rotor = rows.engaged && rows.rotor_cfm > 0.0;
    const double inertia = rotor ? h / rows.rotor_cfm : 0.0;
    m_->dof_armature[dof] = inertia;
    applied += inertia * (rows.rotor_vel - w) / h;
    // The gear train's Coulomb friction.
    m_->dof_frictionloss[dof] = rows.engaged ? rows.friction_nm : 0.0;
    d_->qfrc_applied[dof] = applied;
  }
}

void MujocoWorld::step() {
  control();
  mj_step(m_, d_);
  // MuJoCo notes a full contact buffer, or an unstable step (which it answers by resetting the
  // robot to its zero pose), in its warning counters: either ends the run.
  for (int w = 0; w < mjNWARNING; ++w) {
    if (d_->warning[w].number > 0) {
      throw host::Error(model_.source + ": MuJoCo at " + std::to_string(time_s()) +
                        " s: " + mju_warningText(w, d_->warning[w].lastinfo));
    }
  }
  // mj_step leaves the poses of the step's start: bring them to its end (the contacts and
  // constraint forces stay the step's).
  mj_kinematics(m_, d_);
  ++steps_;
  measure();
}

void MujocoWorld::measure() {
  const double h = config_.step_s;
  const int nv = m_->nv;
  // The constraint torques of the step on each joint: its friction and limit rows.
  std::vector<double> gear_friction(servos_.size(), 0.0), stop(servos_.size(), 0.0);
  for (int row = 0; row < d_->nefc; ++row) {
    const int type = d_->efc_type[row];
    if (type != mjCNSTR_FRICTION_DOF && type != mjCNSTR_LIMIT_JOINT) continue;
    for (std::size_t j = 0; j < servos_.size(); ++j) {
      const int dof = dof_adr_[j];
      const double torque = d_->efc_J[row * nv + dof] * d_->efc_force[row];
      if (type == mjCNSTR_FRICTION_DOF && d_->efc_id[row] == dof) gear_friction[j] += torque;
      if (type == mjCNSTR_LIMIT_JOINT && m_->jnt_dofadr[d_->efc_id[row]] == dof) stop[j] += torque;
    }
  }
  double current_a = 0.0;
  for (std::size_t j = 0; j < servos_.size(); ++j) {
    const ServoRows& rows = rows_[j];
    const int dof = dof_adr_[j];
    const double w = joint_velocity(j);
    // What the motor gave over the step: the damper at the new speed, or its capped torque.
    const double motor = damper_[j] ? (rows.motor_vel - w) / rows.motor_cfm : capped_torque_[j];
    const double rotor = m_->dof_armature[dof] * (rows.rotor_vel - w) / h;
    const double gear = motor + rotor + gear_friction[j];
    joint_torque_[j] = gear + stop[j];
    ServoDrive& servo = servos_[j];
    const double qj = joint_angle(j);
    servo.finish(qj, w, motor, gear, h);
    current_a += servo.current_a();
    peaks_.add(model_.joints[j], servo, qj, w);
  }
  battery_.draw(current_a, h);
  // Vertical floor force on each body: the contact forces between it and the floor.
  std::fill(floor_force_.begin(), floor_force_.end(), 0.0);
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    const int b1 = geom_body_[static_cast<std::size_t>(c.geom1)];
    const int b2 = geom_body_[static_cast<std::size_t>(c.geom2)];
    if ((b1 < 0) == (b2 < 0)) continue;  // robot-robot (or floor-floor)
    mjtNum f[6];
    mj_contactForce(m_, d_, i, f);
    // The force in the contact frame (rows: normal, two tangents) acts on geom2 along the normal
    // from geom1 to geom2; its world z on the robot's geom.
    const double z = c.frame[2] * f[0] + c.frame[5] * f[1] + c.frame[8] * f[2];
    if (b2 >= 0) {
      floor_force_[static_cast<std::size_t>(b2)] += z;
    } else {
      floor_force_[static_cast<std::size_t>(b1)] -= z;
    }
  }
  update_tilt_sensor(config_.tilt, h, time_s(), true_tilt(), tilt_state_, tilt_reading_,
                     next_tilt_s_, rng_);
}

Eigen::Vector3d MujocoWorld::com() const {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double m = 0.0;
  for (std::size_t b = 0; b < body_id_.size(); ++b) {
    const mjtNum* p = d_->xipos + 3 * body_id_[b];
    c += model_.bodies[b].mass_kg * Eigen::Vector3d(p[0], p[1], p[2]);
    m += model_.bodies[b].mass_kg;
  }
  return c / m;
}

Eigen::Isometry3d MujocoWorld::body_pose(std::size_t b) const {
  const int id = body_id_[b];
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(d_->xpos[3 * id], d_->xpos[3 * id + 1], d_->xpos[3 * id + 2]);
  const mjtNum* r = d_->xmat + 9 * id;
  Eigen::Matrix3d rot;
  rot << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
  t.linear() = rot;
  return t;
}

TiltReading MujocoWorld::true_tilt() const {
  return tilt_of(frame_pose_of(*this, model_, imu_frame_ >= 0 ? imu_frame_ : 0).linear());
}

bool MujocoWorld::fallen() const {
  return fallen_rule(body_pose(static_cast<std::size_t>(trunk_body_)).linear(), com().z(),
                     start_com_z_);
}

}  // namespace stride::sim
