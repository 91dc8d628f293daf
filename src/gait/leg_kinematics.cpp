#include "stride/gait/leg_kinematics.h"

#include <cmath>

namespace stride::gait {

namespace {

Eigen::Matrix3f rot_x(float a) {
  const float c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3f r;
  r << 1.0f, 0.0f, 0.0f, 0.0f, c, -s, 0.0f, s, c;
  return r;
}

Eigen::Matrix3f rot_y(float a) {
  const float c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3f r;
  r << c, 0.0f, s, 0.0f, 1.0f, 0.0f, -s, 0.0f, c;
  return r;
}

Eigen::Matrix3f rot_z(float a) {
  const float c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3f r;
  r << c, -s, 0.0f, s, c, 0.0f, 0.0f, 0.0f, 1.0f;
  return r;
}

Eigen::Vector3f hip_point(const LegGeometry& leg, Side side) {
  const float y = side == Side::kLeft ? leg.hip_y_m : -leg.hip_y_m;
  return Eigen::Vector3f(leg.hip_x_m, y, leg.hip_z_m);
}

}  // namespace

Eigen::Matrix3f rotation_ypr(float yaw_rad, float pitch_rad, float roll_rad) {
  return rot_z(yaw_rad) * rot_y(pitch_rad) * rot_x(roll_rad);
}

FootPose leg_forward(const LegGeometry& leg, Side side, const LegAngles& q) {
  const Eigen::Matrix3f hip = rot_z(q[0]) * rot_x(q[1]) * rot_y(q[2]);
  const Eigen::Matrix3f shank = hip * rot_y(q[3]);
  const Eigen::Vector3f knee =
      hip_point(leg, side) + hip * Eigen::Vector3f(0, 0, -leg.thigh_length_m);
  const Eigen::Vector3f ankle = knee + shank * Eigen::Vector3f(0, 0, -leg.shank_length_m);
  FootPose pose;
  pose.rotation = shank * rot_y(q[4]) * rot_x(q[5]);
  pose.sole_m = ankle + pose.rotation * Eigen::Vector3f(0, 0, -leg.ankle_to_sole_m);
  return pose;
}

Status leg_inverse(const RobotModel& model, Side side, const FootPose& target, LegAngles& angles) {
  const LegGeometry& leg = model.leg;
  const float a = leg.thigh_length_m;
  const float b = leg.shank_length_m;
  const Eigen::Matrix3f& foot = target.rotation;
  const Eigen::Vector3f ankle = target.sole_m + foot * Eigen::Vector3f(0, 0, leg.ankle_to_sole_m);
  // The hip point seen from the ankle, in the foot frame: it fixes knee and ankle angles.
  const Eigen::Vector3f r = foot.transpose() * (hip_point(leg, side) - ankle);
  const float c = r.norm();
  const float vz = std::sqrt(r.y() * r.y() + r.z() * r.z());
  if (!(c <= a + b) || !(r.z() > 0.0f) || c < std::fabs(a - b) + 1e-6f) {
    return report_error(Status::kUnreachable, "gait::leg_inverse: foot out of reach");
  }
  // Knee from the half-angle form of the law of cosines (well conditioned near straight).
  const float half_sin = std::sqrt((a + b - c) * (a + b + c) / (4.0f * a * b));
  const float knee = 2.0f * std::asin(half_sin < 1.0f ? half_sin : 1.0f);
  const float ankle_roll = std::atan2(r.y(), r.z());
  const float k = a * std::cos(knee) + b;
  const float m = a * std::sin(knee);
  const float ankle_pitch = std::atan2(-r.x(), vz) - std::atan2(m, k);
  // What is left of the foot rotation belongs to the hip: Rz(yaw) Rx(roll) Ry(pitch).
  const Eigen::Matrix3f hip = foot * rot_x(-ankle_roll) * rot_y(-(knee + ankle_pitch));
  const float hip_yaw = std::atan2(-hip(0, 1), hip(1, 1));
  const float hip_roll = std::atan2(hip(2, 1), std::hypot(hip(0, 1), hip(1, 1)));
  const float hip_pitch = std::atan2(-hip(2, 0), hip(2, 2));
  const LegAngles q = {hip_yaw, hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll};
  const std::size_t first = first_leg_joint(side);
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (!(q[i] >= model.lower_rad[first + i] && q[i] <= model.upper_rad[first + i])) {
      return report_error(Status::kOutOfRange, "gait::leg_inverse: joint beyond its limit");
    }
  }
  angles = q;
  return Status::kOk;
}

}  // namespace stride::gait
