// The ODE world (see simulation.h).
#include "simulation.h"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <mutex>

#include "stride/host/error.h"

namespace stride::sim {
namespace {

// pi in double: the sums here are in double, and math::kPi is a float.
constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kMaxContacts = 512;
// The world's constraint softness: every row without its own CFM, the gear friction's among them.
constexpr double kWorldCfm = 1e-7;
// A folded joint's guess holds within this fraction of its bound (round-off, not physics).
constexpr double kCapTolerance = 1e-6;

// A number from the environment variable `name` (`fallback` when unset); bad text throws
// host::Error naming it.
double env_number(const char* name, double fallback) {
  const char* text = std::getenv(name);
  if (text == nullptr || *text == '\0') return fallback;
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (*end != '\0' || !std::isfinite(value)) {
    throw host::Error(std::string(name) + ": '" + text + "' is not a number");
  }
  return value;
}

// Debug options for measuring outcome distributions (docs/simulator.md "Debug options"):
// STRIDE_SIM_FOLD=0|1 overrides WorldConfig::fold_servo_rows, STRIDE_SIM_STALL_SCALE multiplies
// every stall torque (1.000000000001: a perturbation of the world at round-off).
WorldConfig with_debug_options(WorldConfig config) {
  const double fold = env_number("STRIDE_SIM_FOLD", config.fold_servo_rows ? 1.0 : 0.0);
  if (fold != 0.0 && fold != 1.0) throw host::Error("STRIDE_SIM_FOLD: must be 0 or 1");
  config.fold_servo_rows = fold == 1.0;
  const double stall_scale = env_number("STRIDE_SIM_STALL_SCALE", 1.0);
  if (!(stall_scale > 0.0)) throw host::Error("STRIDE_SIM_STALL_SCALE: must be above 0");
  config.servo.strength_scale *= stall_scale;
  return config;
}

void init_ode_once() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
}

Eigen::Isometry3d from_ode(const dReal* pos, const dReal* rot) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  Eigen::Matrix3d r;
  r << rot[0], rot[1], rot[2], rot[4], rot[5], rot[6], rot[8], rot[9], rot[10];
  t.linear() = r;
  return t;
}

void to_ode(const Eigen::Matrix3d& r, dMatrix3 out) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[4 * i + j] = r(i, j);
    out[4 * i + 3] = 0.0;
  }
}

}  // namespace

struct Simulation::Ode {
  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contact_group = nullptr;
  dGeomID floor = nullptr;
  std::vector<dBodyID> bodies;
  std::vector<dJointID> hinges;
  std::vector<dJointFeedback> hinge_feedback;
  // Per joint an angular motor about the hinge axis: row 0 the rotor's inertia, row 1 the gear
  // train's friction (the hinge's own motor row is the DC motor).
  std::vector<dJointID> gears;
  std::vector<dJointFeedback> gear_feedback;
  std::vector<dGeomID> geoms;
  std::vector<std::vector<char>> may_collide;  // body x body
  // Contacts of the current step, with feedback for the floor force.
  std::vector<dJointFeedback> contact_feedback;
  std::vector<int> contact_body;  // robot body of each floor contact (-1: robot-robot)
  const WorldConfig* config = nullptr;
  // The bodies' states before a step, to take it again.
  struct BodyState {
    dVector3 position, linear_vel, angular_vel;
    dQuaternion orientation;
  };
  std::vector<BodyState> saved;

  void save_bodies() {
    saved.resize(bodies.size());
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      BodyState& s = saved[b];
      std::copy_n(dBodyGetPosition(bodies[b]), 3, s.position);
      std::copy_n(dBodyGetQuaternion(bodies[b]), 4, s.orientation);
      std::copy_n(dBodyGetLinearVel(bodies[b]), 3, s.linear_vel);
      std::copy_n(dBodyGetAngularVel(bodies[b]), 3, s.angular_vel);
    }
  }

  void restore_bodies() {
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const BodyState& s = saved[b];
      dBodySetPosition(bodies[b], s.position[0], s.position[1], s.position[2]);
      dBodySetQuaternion(bodies[b], s.orientation);
      dBodySetLinearVel(bodies[b], s.linear_vel[0], s.linear_vel[1], s.linear_vel[2]);
      dBodySetAngularVel(bodies[b], s.angular_vel[0], s.angular_vel[1], s.angular_vel[2]);
    }
  }

  // The world, its space and the floor plane, with the solver settings of `cfg`.
  void create_world(const WorldConfig& cfg) {
    config = &cfg;
    world = dWorldCreate();
    dWorldSetGravity(world, 0.0, 0.0, -9.81);
    dWorldSetQuickStepNumIterations(world, cfg.quickstep_iterations);
    dWorldSetQuickStepW(world, cfg.quickstep_sor_w);
    dWorldSetCFM(world, kWorldCfm);
    dWorldSetERP(world, 0.2);
    dWorldSetContactSurfaceLayer(world, 0.0005);
    dWorldSetAutoDisableFlag(world, 0);
    space = dSimpleSpaceCreate(nullptr);
    contact_group = dJointGroupCreate(0);
    floor = dCreatePlane(space, 0.0, 0.0, 1.0, 0.0);
    dGeomSetData(floor, nullptr);
    contact_feedback.reserve(kMaxContacts);
  }

  // One rigid body per link at its COM, with its collision geoms (tagged with body index + 1).
  void add_bodies(const RobotModel& model) {
    for (std::size_t i = 0; i < model.bodies.size(); ++i) {
      const BodySpec& spec = model.bodies[i];
      const dBodyID body = dBodyCreate(world);
      dBodySetPosition(body, spec.com.x(), spec.com.y(), spec.com.z());
      dMass mass;
      const Eigen::Matrix3d& I = spec.inertia;
      dMassSetParameters(&mass, spec.mass_kg, 0, 0, 0, I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2),
                         I(1, 2));
      dBodySetMass(body, &mass);
      bodies.push_back(body);
      for (const GeomSpec& g : spec.geoms) add_geom(body, spec, g, i);
    }
  }

  void add_geom(dBodyID body, const BodySpec& spec, const GeomSpec& g, std::size_t index) {
    dGeomID geom = nullptr;
    switch (g.kind) {
      case GeomSpec::Kind::kBox:
        geom = dCreateBox(space, g.size.x(), g.size.y(), g.size.z());
        break;
      case GeomSpec::Kind::kCylinder: geom = dCreateCylinder(space, g.size.x(), g.size.y()); break;
      case GeomSpec::Kind::kSphere: geom = dCreateSphere(space, g.size.x()); break;
    }
    dGeomSetBody(geom, body);
    dGeomSetData(geom, reinterpret_cast<void*>(static_cast<std::intptr_t>(index) + 1));
    const Eigen::Vector3d offset = g.pose.translation() - spec.com;
    dGeomSetOffsetPosition(geom, offset.x(), offset.y(), offset.z());
    dMatrix3 r;
    to_ode(g.pose.linear(), r);
    dGeomSetOffsetRotation(geom, r);
    geoms.push_back(geom);
  }

  // One hinge per joint, with its limits as stops and feedback for its torque.
  void add_hinges(const RobotModel& model) {
    for (const JointSpec& spec : model.joints) {
      const dJointID hinge = dJointCreateHinge(world, nullptr);
      // Attached (child, parent): ODE's hinge angle is then +q of the URDF.
      dJointAttach(hinge, bodies[static_cast<std::size_t>(spec.child)],
                   bodies[static_cast<std::size_t>(spec.parent)]);
      dJointSetHingeAnchor(hinge, spec.anchor.x(), spec.anchor.y(), spec.anchor.z());
      dJointSetHingeAxis(hinge, spec.axis.x(), spec.axis.y(), spec.axis.z());
      if (spec.limited) {
        dJointSetHingeParam(hinge, dParamLoStop, std::max(spec.lower_rad, -kPi));
        dJointSetHingeParam(hinge, dParamHiStop, std::min(spec.upper_rad, kPi));
      }
      hinges.push_back(hinge);
    }
    hinge_feedback.resize(hinges.size());
    for (std::size_t j = 0; j < hinges.size(); ++j)
      dJointSetFeedback(hinges[j], &hinge_feedback[j]);
  }

  void add_gears(const RobotModel& model) {
    for (std::size_t j = 0; j < model.joints.size(); ++j) {
      const JointSpec& spec = model.joints[j];
      const dJointID gear = dJointCreateAMotor(world, nullptr);
      dJointAttach(gear, bodies[static_cast<std::size_t>(spec.child)],
                   bodies[static_cast<std::size_t>(spec.parent)]);
      dJointSetAMotorMode(gear, dAMotorUser);
      dJointSetAMotorNumAxes(gear, 2);
      for (int axis = 0; axis < 2; ++axis) {
        dJointSetAMotorAxis(gear, axis, 1, spec.axis.x(), spec.axis.y(), spec.axis.z());
      }
      gears.push_back(gear);
    }
    gear_feedback.resize(gears.size());
    for (std::size_t j = 0; j < gears.size(); ++j) dJointSetFeedback(gears[j], &gear_feedback[j]);
  }

  // Self-collision: bodies more than two joints apart in the tree (none without self_collision).
  void mark_collision_pairs(const RobotModel& model, bool self_collision) {
    const std::size_t nb = model.bodies.size();
    may_collide.assign(nb, std::vector<char>(nb, self_collision ? 1 : 0));
    for (std::size_t a = 0; a < nb; ++a) {
      for (std::size_t b = 0; b < nb; ++b) {
        if (!may_self_collide(model, static_cast<int>(a), static_cast<int>(b))) {
          may_collide[a][b] = 0;
        }
      }
    }
  }

  static void near_callback(void* data, dGeomID a, dGeomID b) {
    auto* self = static_cast<Ode*>(data);
    self->collide(a, b);
  }

  void collide(dGeomID a, dGeomID b) {
    // The robot's geom first, so body 1 of every floor contact is the robot's.
    if (dGeomGetData(a) == nullptr) std::swap(a, b);
    const auto ia = reinterpret_cast<std::intptr_t>(dGeomGetData(a)) - 1;  // -1: floor
    const auto ib = reinterpret_cast<std::intptr_t>(dGeomGetData(b)) - 1;
    if (ia < 0 && ib < 0) return;
    const bool self_pair = ia >= 0 && ib >= 0;
    if (self_pair) {
      if (ia == ib) return;
      if (!may_collide[static_cast<std::size_t>(ia)][static_cast<std::size_t>(ib)]) return;
    }
    dContact contact[kMaxContactsPerPair];
    const int max_points = std::clamp(config->max_contacts_per_pair, 1, kMaxContactsPerPair);
    const int n = dCollide(a, b, max_points, &contact[0].geom, sizeof(dContact));
    if (n <= 0) return;
    // The spring-damper of one pair spread over its n contact points.
    const double h = config->step_s;
    const double kp = config->contact_kp / n, kd = config->contact_kd / n;
    const double erp = h * kp / (h * kp + kd);
    const double cfm = 1.0 / (h * kp + kd);
    const dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
    for (int i = 0; i < n; ++i) {
      if (contact_feedback.size() >= kMaxContacts) return;
      dContact& c = contact[i];
      c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      c.surface.mu = self_pair ? config->self_friction : config->friction;
      c.surface.soft_erp = erp;
      c.surface.soft_cfm = cfm;
      const dJointID j = dJointCreateContact(world, contact_group, &c);
      dJointAttach(j, ba, bb);
      contact_feedback.emplace_back();
      dJointSetFeedback(j, &contact_feedback.back());
      // The robot body on side 1 of the joint, for the floor force.
      contact_body.push_back(self_pair ? -1 : static_cast<int>(ia));
    }
  }
};

// One joint's servo rows of a step in two forms with the same exact solution.
// - Bounded: ODE's rows as the servo model states them: the hinge's motor row (the DC line,
//   capped), an angular motor's rotor row (unbounded) and friction row (capped).
// - Folded (off the stops): the DC line and the rotor in the hinge's motor row, unbounded (rows
//   on one axis add their forces: CFM 1 / the sum of the gains, the target the gain-weighted
//   mean), the friction row as it is.
// The exact solver factors the unbounded rows in one block and pivots on each capped row one at
// a time, so the folded form costs it less. It rests on the guess that the DC line stays under
// its cap, checked after the step at its end speed; a joint whose line exceeds it takes the
// bounded form and the step is taken again (rows only ever turn bounded: a few trials at most).
struct Simulation::JointRows {
  double motor_vel = 0.0, motor_fmax = 0.0, motor_cfm = 0.0;  // the hinge's motor row
  bool rotor = false;                                         // the rotor row is on
  double rotor_vel = 0.0, rotor_cfm = 0.0;
  double friction_nm = 0.0;  // the friction row's cap (0: off)
  // On a stop, the motor's torque that ODE applies (NaN: off the stops).
  double stop_motor_nm = std::numeric_limits<double>::quiet_NaN();
  bool fold = false;  // this step's trial folds the motor and rotor rows

  // The angular motor has a row this step: without one ODE leaves its feedback as it was.
  bool gear_rows() const { return (rotor && !fold) || friction_nm > 0.0; }
  double motor_gain() const { return motor_fmax > 0.0 ? 1.0 / motor_cfm : 0.0; }
  double rotor_gain() const { return rotor ? 1.0 / rotor_cfm : 0.0; }
  // The folded rows' torques at the step's end speed `w`.
  double motor_torque(double w) const { return motor_gain() * (motor_vel - w); }
  double rotor_torque(double w) const { return rotor_gain() * (rotor_vel - w); }

  // After a folded trial ending at `w`: true (and the rows bounded) when the line broke its cap.
  bool revise(double w) {
    if (!(motor_fmax > 0.0) || std::abs(motor_torque(w)) <= motor_fmax * (1.0 + kCapTolerance)) {
      return false;
    }
    fold = false;
    return true;
  }
};

Simulation::Simulation(const RobotModel& model, const WorldConfig& config)
    : model_(model),
      config_(with_debug_options(config)),
      ode_(std::make_unique<Ode>()),
      battery_(config.servo.battery, config.servo.initial_charge),
      rng_(config.seed) {
  init_ode_once();
  Ode& o = *ode_;
  o.create_world(config_);
  o.add_bodies(model_);
  o.add_hinges(model_);
  o.add_gears(model_);
  o.mark_collision_pairs(model_, config_.self_collision);

  const std::size_t nb = model_.bodies.size();
  const std::size_t nj = model_.joints.size();
  floor_force_.assign(nb, 0.0);
  servos_ = make_servo_drives(model_, config_.servo);
  imu_frame_ = model_.find_frame("imu_link");
  trunk_body_ = imu_frame_ >= 0 ? model_.frames[static_cast<std::size_t>(imu_frame_)].body : 0;
  place(std::vector<double>(nj, 0.0));
}

Simulation::~Simulation() {
  if (!ode_) return;
  dJointGroupDestroy(ode_->contact_group);
  dSpaceDestroy(ode_->space);  // destroys its geoms
  dWorldDestroy(ode_->world);
}

void Simulation::place(const std::vector<double>& q_in, double x, double y, double yaw,
                       double clearance) {
  Ode& o = *ode_;
  const std::size_t nb = model_.bodies.size();
  std::vector<double> q(model_.joints.size(), 0.0);
  for (std::size_t j = 0; j < q.size() && j < q_in.size(); ++j) q[j] = q_in[j];
  // Forward kinematics of the zero-pose -> current motion of each body (parents come first).
  std::vector<Eigen::Isometry3d> motion(nb, Eigen::Isometry3d::Identity());
  motion[0] = Eigen::Translation3d(x, y, 0.0) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  for (std::size_t b = 1; b < nb; ++b) {
    const BodySpec& spec = model_.bodies[b];
    const JointSpec& joint = model_.joints[static_cast<std::size_t>(spec.joint)];
    motion[b] = motion[static_cast<std::size_t>(spec.parent)] * Eigen::Translation3d(joint.anchor) *
                Eigen::AngleAxisd(q[static_cast<std::size_t>(spec.joint)], joint.axis) *
                Eigen::Translation3d(-joint.anchor);
  }
  for (std::size_t b = 0; b < nb; ++b) {
    const Eigen::Vector3d p = motion[b] * model_.bodies[b].com;
    dBodySetPosition(o.bodies[b], p.x(), p.y(), p.z());
    dMatrix3 r;
    to_ode(motion[b].linear(), r);
    dBodySetRotation(o.bodies[b], r);
    dBodySetLinearVel(o.bodies[b], 0, 0, 0);
    dBodySetAngularVel(o.bodies[b], 0, 0, 0);
  }
  // Lift so the lowest point is 0.5 mm above the floor.
  double lowest = 1e300;
  for (dGeomID g : o.geoms) {
    dReal aabb[6];
    dGeomGetAABB(g, aabb);
    lowest = std::min(lowest, static_cast<double>(aabb[4]));
  }
  if (o.geoms.empty()) lowest = 0.0;
  const double lift = clearance - lowest;
  for (dBodyID body : o.bodies) {
    const dReal* p = dBodyGetPosition(body);
    dBodySetPosition(body, p[0], p[1], p[2] + lift);
  }
  latch_.reset(q);
  for (std::size_t j = 0; j < q.size(); ++j) servos_[j].reset(q[j]);
  battery_ = Battery(config_.servo.battery, config_.servo.initial_charge);
  steps_ = solves_ = 0;
  rows_.assign(q.size(), JointRows{});
  output_torque_nm_.assign(q.size(), 0.0);
  peaks_ = ServoPeaks{};
  start_com_z_ = com().z();
  ode_rand_ = static_cast<unsigned long>(config_.seed);
  rng_.seed(config_.seed);
  const TiltReading truth = true_tilt();
  tilt_state_ = tilt_reading_ = truth;
  next_tilt_s_ = 0.0;
}

void Simulation::command(const std::vector<double>& target, double move_time_s) {
  latch_.command(model_, target, move_time_s, time_s() + config_.servo.command_latency_s);
}

void Simulation::set_torque(bool on) { torque_on_ = on; }

double Simulation::joint_angle(std::size_t j) const { return dJointGetHingeAngle(ode_->hinges[j]); }

double Simulation::joint_velocity(std::size_t j) const {
  return dJointGetHingeAngleRate(ode_->hinges[j]);
}

double Simulation::joint_torque(std::size_t j) const { return output_torque_nm_[j]; }

double Simulation::hinge_torque(std::size_t j) const {
  // The hinge's motor/limit row acts about the axis; the other rows have no axial torque.
  // Torque on the child (body 1) about the hinge anchor: t1 + (com - anchor) x f1.
  const Ode& o = *ode_;
  const dJointFeedback& f = o.hinge_feedback[j];
  const dBodyID child = o.bodies[static_cast<std::size_t>(model_.joints[j].child)];
  dVector3 anchor, axis;
  dJointGetHingeAnchor(o.hinges[j], anchor);
  dJointGetHingeAxis(o.hinges[j], axis);
  const dReal* c = dBodyGetPosition(child);
  const Eigen::Vector3d r(c[0] - anchor[0], c[1] - anchor[1], c[2] - anchor[2]);
  const Eigen::Vector3d force(f.f1[0], f.f1[1], f.f1[2]);
  const Eigen::Vector3d torque = Eigen::Vector3d(f.t1[0], f.t1[1], f.t1[2]) + r.cross(force);
  return torque.dot(Eigen::Vector3d(axis[0], axis[1], axis[2]));
}

double Simulation::gear_torque(std::size_t j) const {
  // The angular motor's rows (rotor, friction) are pure torques about the axis; none inside the
  // gear play.
  if (!rows_[j].gear_rows()) return 0.0;
  const dJointFeedback& f = ode_->gear_feedback[j];
  dVector3 axis;
  dJointGetHingeAxis(ode_->hinges[j], axis);
  return f.t1[0] * axis[0] + f.t1[1] * axis[1] + f.t1[2] * axis[2];
}

void Simulation::control() {
  latch_.update(time_s(), config_.servo.command_period_s);
  const std::vector<double>& setpoint = latch_.setpoints();
  const double volts = battery_.voltage_v();
  const bool fold = config_.fold_servo_rows && config_.solver == WorldConfig::Solver::kExact;
  for (std::size_t j = 0; j < rows_.size(); ++j) {
    const JointSpec& spec = model_.joints[j];
    const double q = joint_angle(j), w = joint_velocity(j);
    const ServoRows rows = servos_[j].plan(setpoint[j], q, w, volts, torque_on_, config_.step_s);
    // The DC motor as the hinge's motor row: a damper of stall / no-load speed (CFM = its
    // inverse) pulling towards u * no-load speed, capped at stall; off while the gears are apart.
    // Its cap is the torque available at the step's start speed in the direction it pushes,
    // so that a not quite converged solver cannot take more from the motor than its line.
    const MotorAt& motor = servos_[j].motor();
    double vel = rows.motor_vel;
    double fmax =
        rows.engaged ? std::min(rows.motor_fmax, available_torque(motor, vel - w, w)) : 0.0;
    // On a stop ODE applies the motor's cap explicitly in the sign of its target speed: give
    // it the DC line's torque there.
    const bool on_stop =
        spec.limited && (q <= std::max(spec.lower_rad, -kPi) || q >= std::min(spec.upper_rad, kPi));
    JointRows& r = rows_[j];
    r.stop_motor_nm = std::numeric_limits<double>::quiet_NaN();
    if (on_stop && fmax > 0.0) {
      const double torque = dc_motor_torque(motor, rows.u, w);
      r.stop_motor_nm = torque;
      vel = torque >= 0.0 ? 1e-9 : -1e-9;
      fmax = std::abs(torque);
    }
    r.motor_vel = vel;
    r.motor_fmax = fmax;
    r.motor_cfm = rows.motor_cfm;
    // The rotor: an unbounded row holding the joint to the rotor's speed with CFM = h / J,
    // i.e. the force J (rotor speed - new speed) / h of an inertia J. The friction: a row
    // holding the joint still, capped at the friction torque.
    r.rotor = rows.engaged && rows.rotor_cfm > 0.0;
    r.rotor_vel = rows.rotor_vel;
    r.rotor_cfm = rows.rotor_cfm;
    r.friction_nm = rows.engaged ? rows.friction_nm : 0.0;
    r.fold = fold && !on_stop;
  }
}

void Simulation::apply_rows() {
  Ode& o = *ode_;
  for (std::size_t j = 0; j < rows_.size(); ++j) {
    const JointRows& r = rows_[j];
    const dJointID hinge = o.hinges[j], gear = o.gears[j];
    if (r.fold) {
      const double gain = r.motor_gain() + r.rotor_gain();
      const double pull = r.motor_gain() * r.motor_vel + r.rotor_gain() * r.rotor_vel;
      dJointSetHingeParam(hinge, dParamVel, gain > 0.0 ? pull / gain : 0.0);
      dJointSetHingeParam(hinge, dParamFMax, gain > 0.0 ? dInfinity : 0.0);
      dJointSetHingeParam(hinge, dParamCFM, gain > 0.0 ? 1.0 / gain : r.motor_cfm);
      dJointSetAMotorParam(gear, dParamFMax, 0.0);
      dJointSetAMotorParam(gear, dParamVel2, 0.0);
      dJointSetAMotorParam(gear, dParamFMax2, r.friction_nm);
      continue;
    }
    dJointSetHingeParam(hinge, dParamVel, r.motor_vel);
    dJointSetHingeParam(hinge, dParamFMax, r.motor_fmax);
    dJointSetHingeParam(hinge, dParamCFM, r.motor_cfm);
    dJointSetAMotorParam(gear, dParamVel, r.rotor_vel);
    dJointSetAMotorParam(gear, dParamFMax, r.rotor ? dInfinity : 0.0);
    dJointSetAMotorParam(gear, dParamCFM, r.rotor ? r.rotor_cfm : 0.0);
    dJointSetAMotorParam(gear, dParamVel2, 0.0);
    dJointSetAMotorParam(gear, dParamFMax2, r.friction_nm);
  }
}

void Simulation::solve() {
  Ode& o = *ode_;
  apply_rows();
  if (trunk_push_n_ != Eigen::Vector3d::Zero()) {
    dBodyAddForce(o.bodies[static_cast<std::size_t>(trunk_body_)], trunk_push_n_.x(),
                  trunk_push_n_.y(), trunk_push_n_.z());
  }
  // QuickStep reorders constraints with ODE's global random generator: give it this world's
  // own state, so a run depends only on its seed, not on other worlds in the process.
  dRandSetSeed(ode_rand_);
  if (config_.solver == WorldConfig::Solver::kExact) {
    dWorldStep(o.world, config_.step_s);
  } else {
    dWorldQuickStep(o.world, config_.step_s);
  }
  ++solves_;
}

void Simulation::step() {
  Ode& o = *ode_;
  control();
  o.contact_feedback.clear();
  o.contact_body.clear();
  dSpaceCollide(o.space, &o, &Ode::near_callback);
  // The folded rows' guesses (JointRows) are checked after each trial; a failed one turns its
  // rows bounded and the step is taken again.
  const bool any_fold =
      std::any_of(rows_.begin(), rows_.end(), [](const JointRows& r) { return r.fold; });
  if (any_fold) o.save_bodies();
  for (;;) {
    solve();
    if (!any_fold) break;
    bool revised = false;
    for (std::size_t j = 0; j < rows_.size(); ++j) {
      if (rows_[j].fold) revised = rows_[j].revise(joint_velocity(j)) || revised;
    }
    if (!revised) break;
    o.restore_bodies();
  }
  ode_rand_ = dRandGetSeed();
  std::fill(floor_force_.begin(), floor_force_.end(), 0.0);
  for (std::size_t i = 0; i < o.contact_feedback.size(); ++i) {
    const int code = o.contact_body[i];
    if (code >= 0) floor_force_[static_cast<std::size_t>(code)] += o.contact_feedback[i].f1[2];
  }
  dJointGroupEmpty(o.contact_group);
  ++steps_;
  double current_a = 0.0;
  for (std::size_t j = 0; j < o.hinges.size(); ++j) {
    const JointSpec& spec = model_.joints[j];
    const JointRows& r = rows_[j];
    const double qj = joint_angle(j), w = joint_velocity(j);
    // The torques read back as the bounded rows give them: a folded row's feedback is the
    // motor's and the rotor's, the rotor's share its law at the end speed.
    const double hinge = hinge_torque(j), rotor = r.fold ? r.rotor_torque(w) : 0.0;
    const double motor = std::isnan(r.stop_motor_nm) ? hinge - rotor : r.stop_motor_nm;
    const double gear = rotor + gear_torque(j);
    output_torque_nm_[j] = hinge + gear_torque(j);
    ServoDrive& servo = servos_[j];
    servo.finish(qj, w, motor, motor + gear, config_.step_s);
    current_a += servo.current_a();
    peaks_.add(spec, servo, qj, w);
  }
  battery_.draw(current_a, config_.step_s);
  update_tilt();
}

Eigen::Vector3d Simulation::com() const {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double m = 0.0;
  for (std::size_t b = 0; b < ode_->bodies.size(); ++b) {
    const dReal* p = dBodyGetPosition(ode_->bodies[b]);
    c += model_.bodies[b].mass_kg * Eigen::Vector3d(p[0], p[1], p[2]);
    m += model_.bodies[b].mass_kg;
  }
  return c / m;
}

Eigen::Isometry3d Simulation::body_pose(std::size_t b) const {
  return from_ode(dBodyGetPosition(ode_->bodies[b]), dBodyGetRotation(ode_->bodies[b]));
}

Eigen::Vector3d Simulation::body_velocity(std::size_t b) const {
  const dReal* v = dBodyGetLinearVel(ode_->bodies[b]);
  return {v[0], v[1], v[2]};
}

Eigen::Isometry3d Simulation::frame_pose(int frame) const {
  return frame_pose_of(*this, model_, frame);
}

TiltReading Simulation::true_tilt() const {
  return tilt_of(frame_pose(imu_frame_ >= 0 ? imu_frame_ : 0).linear());
}

void Simulation::update_tilt() {
  update_tilt_sensor(config_.tilt, config_.step_s, time_s(), true_tilt(), tilt_state_,
                     tilt_reading_, next_tilt_s_, rng_);
}

bool Simulation::fallen() const {
  return fallen_rule(body_pose(static_cast<std::size_t>(trunk_body_)).linear(), com().z(),
                     start_com_z_);
}

}  // namespace stride::sim
