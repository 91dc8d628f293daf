#include "multibody.h"

#include <Eigen/Geometry>
#include <cmath>

#include "stride/host/error.h"
#include "stride/host/urdf_reader.h"

namespace stride::host {

MassModel::MassModel(const std::string& urdf_path) {
  const UrdfRobot urdf = read_urdf(urdf_path);  // in the gait's joint names (its robot file)
  links_.resize(urdf.links.size());
  for (std::size_t l = 0; l < urdf.links.size(); ++l) {
    const UrdfLink& link = urdf.links[l];
    Link& entry = links_[l];
    if (link.has_inertial) {
      entry.centre = link.inertial.pose.translation();
      entry.mass = link.inertial.mass_kg;
    }
    for (const int j : link.child_joints) {
      const UrdfJoint& joint = urdf.joints[static_cast<std::size_t>(j)];
      Link& child = links_[static_cast<std::size_t>(joint.child_link)];
      child.parent = static_cast<int>(l);
      child.origin = joint.origin.matrix();
      child.axis = joint.axis;
      for (std::size_t g = 0; g < kNumJoints; ++g) {
        if (joint.type != UrdfJoint::Type::kFixed && joint.name == kJointNames[g]) {
          child.joint = static_cast<int>(g);
        }
      }
    }
  }
  for (std::size_t j = 0; j < kNumLegJoints; ++j) {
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
