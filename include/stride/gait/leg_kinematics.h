// Analytic inverse and forward kinematics of a 6-DoF HIT-2 leg (hip yaw z, hip roll x,
// hip pitch y, knee y, ankle pitch y, ankle roll x; axes as in docs/method.md §10).
// Reachability and joint limits are reported as a Status, never silently clamped.
#pragma once

#include <array>

#include <Eigen/Core>

#include "stride/gait/robot_model.h"
#include "stride/status.h"

namespace stride::gait {

/// Which leg.
enum class Side : std::uint8_t { kRight = 0, kLeft = 1 };

/// The six angles of one leg, in joint order: hip yaw, hip roll, hip pitch, knee, ankle pitch,
/// ankle roll (rad).
using LegAngles = std::array<float, 6>;

/// A foot's pose in the pelvis frame: the centre of the sole and the foot's rotation.
struct FootPose {
  Eigen::Vector3f sole_m = Eigen::Vector3f::Zero();
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();
};

/// Rotation yaw (z) * pitch (y) * roll (x), the usual robot convention.
Eigen::Matrix3f rotation_ypr(float yaw_rad, float pitch_rad, float roll_rad);

/// Forward kinematics: the sole pose of leg `side` for `angles` (no limit check).
FootPose leg_forward(const LegGeometry& leg, Side side, const LegAngles& angles);

/// Inverse kinematics: the angles that put the sole at `target`. kUnreachable when the ankle is
/// beyond the leg's reach or not below the hip; kOutOfRange when the solution breaks a joint
/// limit of `model` (the first leg joint of `side` in model's joint arrays). `angles` is
/// written only on kOk.
Status leg_inverse(const RobotModel& model, Side side, const FootPose& target, LegAngles& angles);

/// First joint index (stride::Joint) of leg `side` in a JointArray.
constexpr std::size_t first_leg_joint(Side side) {
  return side == Side::kRight ? index(Joint::kRightHipYaw) : index(Joint::kLeftHipYaw);
}

}  // namespace stride::gait
