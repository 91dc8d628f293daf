#include "stride/host/robot_model_urdf.h"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <vector>

#include "stride/host/error.h"
#include "stride/host/urdf_reader.h"

namespace stride::host {

namespace {

using Eigen::Vector3d;

// Expected joint axes by leg joint position (docs/method.md §10): yaw z, roll x, pitch y x3,
// roll x.
const Vector3d kLegAxes[6] = {Vector3d::UnitZ(), Vector3d::UnitX(), Vector3d::UnitY(),
                              Vector3d::UnitY(), Vector3d::UnitY(), Vector3d::UnitX()};

[[noreturn]] void fail(const UrdfRobot& urdf, const std::string& joint, const std::string& what) {
  throw Error(urdf.source + ": joint '" + joint + "': " + what);
}

// Every joint of stride/joints.h: its limits into `model`; returns the joints' origins.
std::array<Eigen::Isometry3d, kNumJoints> read_joints(const UrdfRobot& urdf,
                                                      gait::RobotModel& model) {
  std::array<Eigen::Isometry3d, kNumJoints> origin{};
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    const std::string name = kJointNames[j];
    const int index = urdf.find_joint(name);
    if (index < 0) fail(urdf, name, "missing");
    const UrdfJoint& joint = urdf.joints[static_cast<std::size_t>(index)];
    if (joint.type != UrdfJoint::Type::kRevolute) fail(urdf, name, "not revolute");
    if (!joint.has_limits) fail(urdf, name, "no <limit>");
    if (!(joint.lower_rad < joint.upper_rad)) fail(urdf, name, "lower limit not below upper");
    if (!(joint.velocity_rad_s > 0.0) || !(joint.effort_nm > 0.0)) {
      fail(urdf, name, "velocity and effort limits must be > 0");
    }
    model.lower_rad[j] = static_cast<float>(joint.lower_rad);
    model.upper_rad[j] = static_cast<float>(joint.upper_rad);
    model.max_velocity_rad_s[j] = static_cast<float>(joint.velocity_rad_s);
    model.max_effort_nm[j] = static_cast<float>(joint.effort_nm);
    origin[j] = joint.origin;
    if (j < kNumLegJoints) {
      if (!(joint.axis - kLegAxes[j % 6]).isZero(1e-9)) {
        fail(urdf, name, "axis differs from the HIT-2's");
      }
      if (!origin[j].linear().isIdentity(1e-9))
        fail(urdf, name, "origin must not rotate the frame");
    }
  }
  return origin;
}

bool same_leg(const gait::LegGeometry& a, const gait::LegGeometry& b) {
  return std::fabs(a.hip_x_m - b.hip_x_m) <= 1e-6f && std::fabs(a.hip_y_m - b.hip_y_m) <= 1e-6f &&
         std::fabs(a.hip_z_m - b.hip_z_m) <= 1e-6f &&
         std::fabs(a.thigh_length_m - b.thigh_length_m) <= 1e-6f &&
         std::fabs(a.shank_length_m - b.shank_length_m) <= 1e-6f;
}

// One leg's geometry from its six joint origins (right: side 0, left: side 1).
gait::LegGeometry leg_of(const UrdfRobot& urdf,
                         const std::array<Eigen::Isometry3d, kNumJoints>& origin,
                         std::size_t side) {
  const std::size_t first = side * 6;
  const Vector3d hip_at = origin[first].translation();
  const Vector3d zero_1 = origin[first + 1].translation(), zero_2 = origin[first + 2].translation();
  const Vector3d knee = origin[first + 3].translation(), ankle = origin[first + 4].translation();
  const Vector3d zero_5 = origin[first + 5].translation();
  if (!zero_1.isZero(1e-9) || !zero_2.isZero(1e-9) || !zero_5.isZero(1e-9)) {
    fail(urdf, kJointNames[first],
         "hip yaw/roll/pitch (and ankle pitch/roll) axes must meet in one point");
  }
  if (std::fabs(knee.x()) > 1e-9 || std::fabs(knee.y()) > 1e-9 || !(knee.z() < 0.0) ||
      std::fabs(ankle.x()) > 1e-9 || std::fabs(ankle.y()) > 1e-9 || !(ankle.z() < 0.0)) {
    fail(urdf, kJointNames[first + 3], "knee and ankle must lie straight below the hip");
  }
  const float sign = side == 0 ? -1.0f : 1.0f;
  return gait::LegGeometry{static_cast<float>(hip_at.x()),
                           sign * static_cast<float>(hip_at.y()),
                           static_cast<float>(hip_at.z()),
                           static_cast<float>(-knee.z()),
                           static_cast<float>(-ankle.z()),
                           0.0f,
                           0.0f,
                           0.0f};
}

// The sole: bottom face of the foot link's collision box (a box written as one, not a mesh's).
void read_sole(const UrdfRobot& urdf, gait::LegGeometry& leg) {
  const UrdfJoint& ankle_roll =
      urdf.joints[static_cast<std::size_t>(urdf.find_joint("r_ankle_roll"))];
  const UrdfLink& foot = urdf.links[static_cast<std::size_t>(ankle_roll.child_link)];
  for (const UrdfShape& shape : foot.collisions) {
    if (shape.kind != UrdfShape::Kind::kBox || shape.from_mesh) continue;
    leg.ankle_to_sole_m =
        static_cast<float>(-(shape.pose.translation().z() - 0.5 * shape.size.z()));
    leg.foot_length_m = static_cast<float>(shape.size.x());
    leg.foot_width_m = static_cast<float>(shape.size.y());
    if (leg.ankle_to_sole_m > 0.0f) return;
    break;
  }
  fail(urdf, "r_ankle_roll", "its child link needs a collision box below the ankle (the sole)");
}

// Mass and zero-pose centre of mass, in the root (pelvis) frame.
void read_mass(const UrdfRobot& urdf, gait::RobotModel& model) {
  std::vector<Eigen::Isometry3d> pose(urdf.links.size(), Eigen::Isometry3d::Identity());
  double mass = 0.0;
  Vector3d moment = Vector3d::Zero();
  for (std::size_t l = 0; l < urdf.links.size(); ++l) {  // parents come before children
    const UrdfLink& link = urdf.links[l];
    if (link.has_inertial) {
      mass += link.inertial.mass_kg;
      moment += link.inertial.mass_kg * (pose[l] * link.inertial.pose.translation());
    }
    for (const int j : link.child_joints) {
      const UrdfJoint& joint = urdf.joints[static_cast<std::size_t>(j)];
      pose[static_cast<std::size_t>(joint.child_link)] = pose[l] * joint.origin;
    }
  }
  if (!(mass > 0.0)) throw Error(urdf.source + ": the links carry no mass");
  model.mass_kg = static_cast<float>(mass);
  model.com_x_m = static_cast<float>(moment.x() / mass);
  model.com_y_m = static_cast<float>(moment.y() / mass);
  model.com_z_m = static_cast<float>(moment.z() / mass);
}

gait::RobotModel robot_model_of(const UrdfRobot& urdf) {
  gait::RobotModel model;
  const std::array<Eigen::Isometry3d, kNumJoints> origin = read_joints(urdf, model);
  // Leg geometry from the right and left chains, which must mirror each other.
  model.leg = leg_of(urdf, origin, 0);
  if (!same_leg(leg_of(urdf, origin, 1), model.leg)) {
    fail(urdf, kJointNames[6], "the legs are not mirror images");
  }
  read_sole(urdf, model.leg);
  read_mass(urdf, model);
  return model;
}

}  // namespace

gait::RobotModel parse_robot_model_urdf(const std::string& xml, const std::string& source) {
  return robot_model_of(parse_urdf(xml, source));
}

gait::RobotModel load_robot_model_urdf(const std::string& path) {
  return robot_model_of(read_urdf(path));
}

}  // namespace stride::host
