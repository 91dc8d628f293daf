#include "stride/host/robot_model_urdf.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

#include "stride/host/error.h"

namespace stride::host {

namespace {

using Eigen::Vector3d;

Vector3d to_eigen(const urdf::Vector3& v) { return Vector3d(v.x, v.y, v.z); }

Eigen::Isometry3d to_eigen(const urdf::Pose& pose) {
  double x, y, z, w;
  pose.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(w, x, y, z).toRotationMatrix();
  t.translation() = to_eigen(pose.position);
  return t;
}

// Expected joint axes (docs/method.md §10), by leg joint: yaw z, roll x, pitch y x3, roll x.
const Vector3d kLegAxes[6] = {Vector3d::UnitZ(), Vector3d::UnitX(), Vector3d::UnitY(),
                              Vector3d::UnitY(), Vector3d::UnitY(), Vector3d::UnitX()};

}  // namespace

gait::RobotModel parse_robot_model_urdf(const std::string& xml, const std::string& source) {
  // urdfdom logs its own multi-line complaints; we report one line instead.
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDF(xml);
  if (!urdf_model) throw Error(source + ": not a valid URDF (urdfdom could not parse it)");
  gait::RobotModel model;
  const auto fail = [&](const std::string& joint, const std::string& what) {
    throw Error(source + ": joint '" + joint + "': " + what);
  };
  std::array<Eigen::Isometry3d, kNumJoints> origin{};
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    const std::string name = kJointNames[j];
    const urdf::JointConstSharedPtr joint = urdf_model->getJoint(name);
    if (!joint) fail(name, "missing");
    if (joint->type != urdf::Joint::REVOLUTE) fail(name, "not revolute");
    if (!joint->limits) fail(name, "no <limit>");
    const auto& limits = *joint->limits;
    if (!(limits.lower < limits.upper)) fail(name, "lower limit not below upper");
    if (!(limits.velocity > 0.0) || !(limits.effort > 0.0)) {
      fail(name, "velocity and effort limits must be > 0");
    }
    model.lower_rad[j] = static_cast<float>(limits.lower);
    model.upper_rad[j] = static_cast<float>(limits.upper);
    model.max_velocity_rad_s[j] = static_cast<float>(limits.velocity);
    model.max_effort_nm[j] = static_cast<float>(limits.effort);
    origin[j] = to_eigen(joint->parent_to_joint_origin_transform);
    if (j < kNumLegJoints) {
      const Vector3d axis = to_eigen(joint->axis);
      if (!(axis - kLegAxes[j % 6]).isZero(1e-9)) {
        fail(name, "axis differs from the HIT-2's");
      }
      if (!origin[j].linear().isIdentity(1e-9)) fail(name, "origin must not rotate the frame");
    }
  }
  // Leg geometry from the right and left chains, which must mirror each other.
  for (std::size_t side = 0; side < 2; ++side) {
    const std::size_t first = side * 6;
    const std::string hip = kJointNames[first];
    const Vector3d hip_at = origin[first].translation();
    const Vector3d zero_1 = origin[first + 1].translation(),
                   zero_2 = origin[first + 2].translation();
    const Vector3d knee = origin[first + 3].translation(), ankle = origin[first + 4].translation();
    const Vector3d zero_5 = origin[first + 5].translation();
    if (!zero_1.isZero(1e-9) || !zero_2.isZero(1e-9) || !zero_5.isZero(1e-9)) {
      fail(hip, "hip yaw/roll/pitch (and ankle pitch/roll) axes must meet in one point");
    }
    if (std::fabs(knee.x()) > 1e-9 || std::fabs(knee.y()) > 1e-9 || !(knee.z() < 0.0) ||
        std::fabs(ankle.x()) > 1e-9 || std::fabs(ankle.y()) > 1e-9 || !(ankle.z() < 0.0)) {
      fail(kJointNames[first + 3], "knee and ankle must lie straight below the hip");
    }
    const float sign = side == 0 ? -1.0f : 1.0f;
    const gait::LegGeometry leg{static_cast<float>(hip_at.x()),
                                sign * static_cast<float>(hip_at.y()),
                                static_cast<float>(hip_at.z()),
                                static_cast<float>(-knee.z()),
                                static_cast<float>(-ankle.z()),
                                0.0f,
                                0.0f,
                                0.0f};
    if (side == 0) {
      model.leg = leg;
    } else if (std::fabs(leg.hip_x_m - model.leg.hip_x_m) > 1e-6f ||
               std::fabs(leg.hip_y_m - model.leg.hip_y_m) > 1e-6f ||
               std::fabs(leg.hip_z_m - model.leg.hip_z_m) > 1e-6f ||
               std::fabs(leg.thigh_length_m - model.leg.thigh_length_m) > 1e-6f ||
               std::fabs(leg.shank_length_m - model.leg.shank_length_m) > 1e-6f) {
      fail(hip, "the legs are not mirror images");
    }
  }
  // The sole: bottom face of the foot link's collision box.
  const urdf::JointConstSharedPtr ankle_roll = urdf_model->getJoint("r_ankle_roll");
  const urdf::LinkConstSharedPtr foot = urdf_model->getLink(ankle_roll->child_link_name);
  bool found_box = false;
  if (foot) {
    for (const auto& collision : foot->collision_array) {
      if (!collision || !collision->geometry || collision->geometry->type != urdf::Geometry::BOX) {
        continue;
      }
      const auto* box = static_cast<const urdf::Box*>(collision->geometry.get());
      const Vector3d at = to_eigen(collision->origin.position);
      model.leg.ankle_to_sole_m = static_cast<float>(-(at.z() - 0.5 * box->dim.z));
      model.leg.foot_length_m = static_cast<float>(box->dim.x);
      model.leg.foot_width_m = static_cast<float>(box->dim.y);
      found_box = true;
      break;
    }
  }
  if (!found_box || !(model.leg.ankle_to_sole_m > 0.0f)) {
    fail("r_ankle_roll", "its child link needs a collision box below the ankle (the sole)");
  }
  // Mass and zero-pose centre of mass, in the root (pelvis) frame.
  const urdf::LinkConstSharedPtr root = urdf_model->getRoot();
  double mass = 0.0;
  Vector3d moment = Vector3d::Zero();
  std::function<void(const urdf::LinkConstSharedPtr&, const Eigen::Isometry3d&)> walk =
      [&](const urdf::LinkConstSharedPtr& link, const Eigen::Isometry3d& pose) {
        if (link->inertial) {
          const double m = link->inertial->mass;
          mass += m;
          moment += m * (pose * to_eigen(link->inertial->origin.position));
        }
        for (const auto& joint : link->child_joints) {
          const urdf::LinkConstSharedPtr child = urdf_model->getLink(joint->child_link_name);
          if (child) walk(child, pose * to_eigen(joint->parent_to_joint_origin_transform));
        }
      };
  walk(root, Eigen::Isometry3d::Identity());
  if (!(mass > 0.0)) throw Error(source + ": the links carry no mass");
  model.mass_kg = static_cast<float>(mass);
  model.com_x_m = static_cast<float>(moment.x() / mass);
  model.com_y_m = static_cast<float>(moment.y() / mass);
  model.com_z_m = static_cast<float>(moment.z() / mass);
  return model;
}

gait::RobotModel load_robot_model_urdf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open URDF");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_robot_model_urdf(text.str(), path);
}

}  // namespace stride::host
