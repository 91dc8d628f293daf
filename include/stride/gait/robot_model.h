// What the gait needs to know about the robot: leg geometry, joint and servo limits, mass and
// centre of mass. Filled from the URDF on the host (stride/host/robot_model_urdf.h); the HIT-2
// numbers of docs/method.md §10 are also here as a constexpr fixture for unit tests.
#pragma once

#include <cstddef>

#include "stride/joints.h"

namespace stride::gait {

/// One leg's geometry (both legs mirror in y). Frames: pelvis origin, x forward, y left, z up.
struct LegGeometry {
  float hip_x_m = 0.0f;    // hip point (hip yaw, roll, pitch axes meet) from the pelvis
  float hip_y_m = 0.037f;  // left hip at +hip_y_m, right at -hip_y_m
  float hip_z_m = -0.035f;
  float thigh_length_m = 0.100f;   // hip point to knee axis
  float shank_length_m = 0.100f;   // knee axis to ankle point (ankle pitch and roll axes meet)
  float ankle_to_sole_m = 0.030f;  // ankle point to the sole, straight down in the foot frame
  float foot_length_m = 0.100f;    // sole rectangle, centred under the ankle point
  float foot_width_m = 0.064f;
};

/// The robot model of the gait: constant after loading.
struct RobotModel {
  LegGeometry leg = {};
  JointSet joints = kAllJoints;      // the joints it has; an absent one has limits 0 and holds 0
  JointArray<float> lower_rad = {};  // joint limits
  JointArray<float> upper_rad = {};
  JointArray<float> max_velocity_rad_s = {};  // servo speed limit
  JointArray<float> max_effort_nm = {};       // servo torque limit
  float mass_kg = 0.0f;
  float com_x_m = 0.0f;  // whole-robot centre of mass in the pelvis frame, zero pose
  float com_y_m = 0.0f;
  float com_z_m = 0.0f;
};

/// HSR-5990TG servo at 7.4 V, as commonly quoted (NOT datasheet-checked): 0.14 s per 60 deg.
inline constexpr float kHsr5990VelocityRadS = 7.48f;
/// HSR-5990TG servo at 7.4 V, as commonly quoted (NOT datasheet-checked): stall torque.
inline constexpr float kHsr5990EffortNm = 2.94f;

/// The HIT-2 of docs/method.md §10 (the URDF is the source of truth; this is the test fixture).
/// Centre of mass: as data/robots/hit2.urdf gives it in the zero pose (about 1 cm below the
/// pelvis origin); the URDF reader computes it from the links.
constexpr RobotModel hit2_fixture() {
  RobotModel model;
  const float lower[kNumLegJoints / 2] = {-1.0f, -0.8f, -1.57f, 0.0f, -1.2f, -0.8f};
  const float upper[kNumLegJoints / 2] = {1.0f, 0.8f, 1.57f, 2.3f, 1.2f, 0.8f};
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    model.max_velocity_rad_s[j] = kHsr5990VelocityRadS;
    model.max_effort_nm[j] = kHsr5990EffortNm;
    model.lower_rad[j] = -1.57f;  // arms and neck yaw
    model.upper_rad[j] = 1.57f;
  }
  for (std::size_t j = 0; j < kNumLegJoints; ++j) {
    model.lower_rad[j] = lower[j % 6];
    model.upper_rad[j] = upper[j % 6];
  }
  model.lower_rad[index(Joint::kWaistYaw)] = -1.0f;
  model.upper_rad[index(Joint::kWaistYaw)] = 1.0f;
  model.lower_rad[index(Joint::kWaistPitch)] = -0.4f;
  model.upper_rad[index(Joint::kWaistPitch)] = 0.8f;
  model.lower_rad[index(Joint::kNeckPitch)] = -0.4f;
  model.upper_rad[index(Joint::kNeckPitch)] = 1.3f;
  model.mass_kg = 3.53f;
  model.com_x_m = -0.0008f;
  model.com_z_m = -0.0108f;
  return model;
}

}  // namespace stride::gait
