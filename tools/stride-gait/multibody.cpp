#include "multibody.h"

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

Eigen::Matrix4d to_matrix(const urdf::Pose& pose) {
  double x, y, z, w;
  pose.rotation.getQuaternion(x, y, z, w);
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.block<3, 3>(0, 0) = Eigen::Quaterniond(w, x, y, z).toRotationMatrix();
  t.block<3, 1>(0, 3) = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

}  // namespace

MassModel::MassModel(const std::string& urdf_path) {
  std::ifstream in(urdf_path, std::ios::binary);
  if (!in) throw Error(urdf_path + ": cannot open URDF");
  std::ostringstream text;
  text << in.rdbuf();
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text.str());
  if (!model) throw Error(urdf_path + ": not a valid URDF (urdfdom could not parse it)");
  std::function<void(const urdf::LinkConstSharedPtr&, int, const urdf::JointConstSharedPtr&)> add =
      [&](const urdf::LinkConstSharedPtr& link, int parent,
          const urdf::JointConstSharedPtr& joint) {
        Link entry;
        entry.parent = parent;
        entry.origin = Eigen::Matrix4d::Identity();
        entry.axis = Eigen::Vector3d::UnitZ();
        entry.centre = Eigen::Vector3d::Zero();
        if (joint) {
          entry.origin = to_matrix(joint->parent_to_joint_origin_transform);
          entry.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z);
          for (std::size_t j = 0; j < kNumJoints; ++j) {
            if (joint->name == kJointNames[j]) entry.joint = static_cast<int>(j);
          }
        }
        if (link->inertial) {
          entry.mass = link->inertial->mass;
          const auto& p = link->inertial->origin.position;
          entry.centre = Eigen::Vector3d(p.x, p.y, p.z);
        }
        links_.push_back(entry);
        const int self = static_cast<int>(links_.size()) - 1;
        for (const auto& child_joint : link->child_joints) {
          const urdf::LinkConstSharedPtr child = model->getLink(child_joint->child_link_name);
          if (child) add(child, self, child_joint);
        }
      };
  add(model->getRoot(), -1, nullptr);
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    bool found = false;
    for (const Link& link : links_) found = found || link.joint == static_cast<int>(j);
    if (!found) throw Error(urdf_path + ": joint '" + kJointNames[j] + "': missing");
  }
  for (const Link& link : links_) masses_.push_back(link.mass);
}

std::vector<Eigen::Vector3d> MassModel::link_centres(const JointArray<float>& q) const {
  std::vector<Eigen::Matrix4d> pose(links_.size());
  std::vector<Eigen::Vector3d> centres(links_.size());
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const Link& link = links_[i];
    Eigen::Matrix4d local = link.origin;
    if (link.joint >= 0) {
      Eigen::Matrix4d rotation = Eigen::Matrix4d::Identity();
      rotation.block<3, 3>(0, 0) =
          Eigen::AngleAxisd(static_cast<double>(q[static_cast<std::size_t>(link.joint)]),
                            link.axis.normalized())
              .toRotationMatrix();
      local = local * rotation;
    }
    pose[i] = link.parent < 0 ? local : pose[static_cast<std::size_t>(link.parent)] * local;
    centres[i] = (pose[i] * link.centre.homogeneous()).head<3>();
  }
  return centres;
}

double multibody_zmp_margin(const MassModel& mass, const gait::RobotModel& model,
                            const gait::WalkingPattern& pattern, const gait::GaitParams& params,
                            const gait::Motion& motion) {
  const std::size_t ratio =
      static_cast<std::size_t>(std::lround(params.keyframe_period_s / params.control_period_s));
  const double dt = params.keyframe_period_s;
  const std::size_t n = motion.keyframe_count;
  // World positions of every link centre at every keyframe.
  std::vector<std::vector<Eigen::Vector3d>> world(n);
  for (std::size_t k = 0; k < n; ++k) {
    const gait::PatternSample& s = pattern.samples[k * ratio];
    const Eigen::Matrix3d yaw =
        Eigen::AngleAxisd(static_cast<double>(s.pelvis_yaw_rad), Eigen::Vector3d::UnitZ())
            .toRotationMatrix();
    const Eigen::Vector3d at(s.pelvis_x_m, s.pelvis_y_m, params.pelvis_height_m);
    for (const Eigen::Vector3d& c : mass.link_centres(motion.keyframes[k].angle_rad)) {
      world[k].push_back(at + yaw * c);
    }
  }
  const double g = 9.81;
  double worst = 1e9;
  for (std::size_t k = 1; k + 1 < n; ++k) {
    double num_x = 0.0, num_y = 0.0, den = 0.0;
    for (std::size_t i = 0; i < world[k].size(); ++i) {
      const double m = mass.masses()[i];
      if (m <= 0.0) continue;
      const Eigen::Vector3d acc =
          (world[k + 1][i] - 2.0 * world[k][i] + world[k - 1][i]) / (dt * dt);
      const Eigen::Vector3d& p = world[k][i];
      num_x += m * (p.x() * (acc.z() + g) - p.z() * acc.x());
      num_y += m * (p.y() * (acc.z() + g) - p.z() * acc.y());
      den += m * (acc.z() + g);
    }
    float margin = 0.0f;
    if (!ok(gait::support_margin(model, pattern.samples[k * ratio], static_cast<float>(num_x / den),
                                 static_cast<float>(num_y / den), margin))) {
      continue;
    }
    worst = std::min(worst, static_cast<double>(margin));
  }
  return worst;
}

}  // namespace stride::host
