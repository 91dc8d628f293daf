// A host-side second opinion on balance: the ZMP of the whole multi-body robot (every URDF
// link's mass at its own centre, link rotational inertia neglected) along a planned motion,
// against the pattern's support polygons. The core's check uses the cart-table (one point mass).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "stride/gait/motion.h"
#include "stride/gait/walking_pattern.h"

namespace stride::host {

/// The links' masses and where their centres sit, as a function of the 24 joint angles.
class MassModel {
 public:
  /// Reads `urdf_path` (host::read_urdf, so in the gait's joint names); throws Error when it
  /// cannot be read or a leg joint of joints.h is missing.
  explicit MassModel(const std::string& urdf_path);

  /// Centres of mass of the massive links in the pelvis frame, for joint angles `q`.
  std::vector<Eigen::Vector3d> link_centres(const JointArray<float>& q) const;

  /// Their masses, kg (same order).
  const std::vector<double>& masses() const { return masses_; }

 private:
  struct Link {
    int parent = -1;  // index into links_, -1 for the root
    int joint = -1;   // stride::Joint index of the joint to the parent, -1 fixed
    Eigen::Matrix4d origin = Eigen::Matrix4d::Identity();  // joint origin in the parent's frame
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();       // joint axis
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();      // centre of mass in the link frame
    double mass = 0.0;
  };
  std::vector<Link> links_;  // parents before children
  std::vector<double> masses_;
};

/// Least signed distance (m, positive inside) of the multi-body ZMP to the support polygon over
/// the motion's keyframes (`pattern` is the walking pattern the motion was made from).
double multibody_zmp_margin(const MassModel& mass, const gait::RobotModel& model,
                            const gait::WalkingPattern& pattern, const gait::GaitParams& params,
                            const gait::Motion& motion);

}  // namespace stride::host
