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

// Zero-pose pose of every link in the root (pelvis) frame; parents come before children.
std::vector<Eigen::Isometry3d> link_poses(const UrdfRobot& urdf) {
  std::vector<Eigen::Isometry3d> pose(urdf.links.size(), Eigen::Isometry3d::Identity());
  for (std::size_t l = 0; l < urdf.links.size(); ++l) {
    for (const int j : urdf.links[l].child_joints) {
      const UrdfJoint& joint = urdf.joints[static_cast<std::size_t>(j)];
      pose[static_cast<std::size_t>(joint.child_link)] = pose[l] * joint.origin;
    }
  }
  return pose;
}

// Every joint of stride/joints.h the robot has: its limits into `model`, the others out of
// `model.joints` (a leg joint must be there); returns the joints' frames in the pelvis frame.
std::array<Eigen::Isometry3d, kNumJoints> read_joints(const UrdfRobot& urdf,
                                                      gait::RobotModel& model) {
  const std::vector<Eigen::Isometry3d> link_pose = link_poses(urdf);
  std::array<Eigen::Isometry3d, kNumJoints> frame{};
  model.joints = 0;
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    const std::string name = kJointNames[j];
    const int index = urdf.find_joint(name);
    if (index < 0 && has_joint(kLegJoints, j)) fail(urdf, name, "missing");
    if (index < 0) continue;  // absent: limits 0, never driven
    const UrdfJoint& joint = urdf.joints[static_cast<std::size_t>(index)];
    if (joint.type != UrdfJoint::Type::kRevolute) fail(urdf, name, "not revolute");
    if (!joint.has_limits) fail(urdf, name, "no <limit>");
    if (!(joint.lower_rad < joint.upper_rad)) fail(urdf, name, "lower limit not below upper");
    if (!(joint.velocity_rad_s > 0.0) || !(joint.effort_nm > 0.0)) {
      fail(urdf, name, "velocity and effort limits must be > 0");
    }
    model.joints |= JointSet{1} << j;
    model.lower_rad[j] = static_cast<float>(joint.lower_rad);
    model.upper_rad[j] = static_cast<float>(joint.upper_rad);
    model.max_velocity_rad_s[j] = static_cast<float>(joint.velocity_rad_s);
    model.max_effort_nm[j] = static_cast<float>(joint.effort_nm);
    frame[j] = link_pose[static_cast<std::size_t>(joint.child_link)];
    if (j < kNumLegJoints && !(frame[j].linear() * joint.axis - kLegAxes[j % 6]).isZero(1e-9)) {
      fail(urdf, name, "axis differs from the HIT-2's");
    }
  }
  return frame;
}

bool same_leg(const gait::LegGeometry& a, const gait::LegGeometry& b) {
  return std::fabs(a.hip_x_m - b.hip_x_m) <= 1e-6f && std::fabs(a.hip_y_m - b.hip_y_m) <= 1e-6f &&
         std::fabs(a.hip_z_m - b.hip_z_m) <= 1e-6f &&
         std::fabs(a.thigh_length_m - b.thigh_length_m) <= 1e-6f &&
         std::fabs(a.shank_length_m - b.shank_length_m) <= 1e-6f;
}

// One leg's geometry from its six joints' zero-pose frames (right: side 0, left: side 1).
gait::LegGeometry leg_of(const UrdfRobot& urdf,
                         const std::array<Eigen::Isometry3d, kNumJoints>& frame, std::size_t side) {
  const std::size_t first = side * 6;
  // The hip point is where the roll and pitch axes meet; the (vertical) yaw axis passes
  // through it at any height.
  const Vector3d hip_at = frame[first + 1].translation();
  const Vector3d knee = frame[first + 3].translation(), ankle = frame[first + 4].translation();
  const auto below = [](const Vector3d& lower, const Vector3d& upper) {
    return std::fabs(lower.x() - upper.x()) <= 1e-9 && std::fabs(lower.y() - upper.y()) <= 1e-9 &&
           lower.z() <= upper.z();
  };
  if (!below(hip_at, frame[first].translation()) ||
      !(frame[first + 2].translation() - hip_at).isZero(1e-9) ||
      !(frame[first + 5].translation() - ankle).isZero(1e-9)) {
    fail(urdf, kJointNames[first],
         "hip roll/pitch (and ankle pitch/roll) axes must meet in one point, the hip yaw axis "
         "pass through the hip's");
  }
  if (!below(knee, hip_at) || !below(ankle, knee) || !(knee.z() < hip_at.z()) ||
      !(ankle.z() < knee.z())) {
    fail(urdf, kJointNames[first + 3], "knee and ankle must lie straight below the hip");
  }
  const float sign = side == 0 ? -1.0f : 1.0f;
  return gait::LegGeometry{static_cast<float>(hip_at.x()),
                           sign * static_cast<float>(hip_at.y()),
                           static_cast<float>(hip_at.z()),
                           static_cast<float>(hip_at.z() - knee.z()),
                           static_cast<float>(knee.z() - ankle.z()),
                           0.0f,
                           0.0f,
                           0.0f};
}

// The sole: bottom face of the foot link's collision box (a box written as one, not a mesh's),
// the foot level in the zero pose (`foot_frame` its frame in the pelvis frame).
void read_sole(const UrdfRobot& urdf, const Eigen::Isometry3d& foot_frame, gait::LegGeometry& leg) {
  if (!foot_frame.linear().isIdentity(1e-9)) {
    fail(urdf, "r_ankle_roll", "the foot must be level, its frame the pelvis's, in the zero pose");
  }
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
  const std::vector<Eigen::Isometry3d> pose = link_poses(urdf);
  double mass = 0.0;
  Vector3d moment = Vector3d::Zero();
  for (std::size_t l = 0; l < urdf.links.size(); ++l) {
    const UrdfLink& link = urdf.links[l];
    if (link.has_inertial) {
      mass += link.inertial.mass_kg;
      moment += link.inertial.mass_kg * (pose[l] * link.inertial.pose.translation());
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
  const std::array<Eigen::Isometry3d, kNumJoints> frame = read_joints(urdf, model);
  // Leg geometry from the right and left chains, which must mirror each other.
  model.leg = leg_of(urdf, frame, 0);
  if (!same_leg(leg_of(urdf, frame, 1), model.leg)) {
    fail(urdf, kJointNames[6], "the legs are not mirror images");
  }
  read_sole(urdf, frame[index(Joint::kRightAnkleRoll)], model.leg);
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
