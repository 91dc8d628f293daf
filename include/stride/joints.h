// The HIT-2's 24 joints (docs/method.md §10), in the order every joint array of Stride uses:
// servo commands, keyframes, telemetry and the URDF's joint names.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "stride/config.h"

namespace stride {

enum class Joint : std::uint8_t {
  kRightHipYaw = 0,
  kRightHipRoll,
  kRightHipPitch,
  kRightKnee,
  kRightAnklePitch,
  kRightAnkleRoll,
  kLeftHipYaw,
  kLeftHipRoll,
  kLeftHipPitch,
  kLeftKnee,
  kLeftAnklePitch,
  kLeftAnkleRoll,
  kRightShoulderPitch,
  kRightShoulderRoll,
  kRightUpperArmYaw,
  kRightElbow,
  kLeftShoulderPitch,
  kLeftShoulderRoll,
  kLeftUpperArmYaw,
  kLeftElbow,
  kWaistYaw,
  kWaistPitch,
  kNeckYaw,
  kNeckPitch,
};

inline constexpr std::size_t kNumJoints = config::kNumJoints;
static_assert(static_cast<std::size_t>(Joint::kNeckPitch) + 1 == kNumJoints);

/// Joint names as they appear in the URDF and in motion-library files.
inline constexpr std::array<const char*, kNumJoints> kJointNames = {
    "r_hip_yaw",        "r_hip_roll",        "r_hip_pitch",      "r_knee",
    "r_ankle_pitch",    "r_ankle_roll",      "l_hip_yaw",        "l_hip_roll",
    "l_hip_pitch",      "l_knee",            "l_ankle_pitch",    "l_ankle_roll",
    "r_shoulder_pitch", "r_shoulder_roll",   "r_upper_arm_yaw",  "r_elbow",
    "l_shoulder_pitch", "l_shoulder_roll",   "l_upper_arm_yaw",  "l_elbow",
    "waist_yaw",        "waist_pitch",       "neck_yaw",         "neck_pitch",
};

constexpr std::size_t index(Joint joint) { return static_cast<std::size_t>(joint); }

/// A value per joint, indexed by Joint (angles in rad, torques in N m, ... as the name says).
template <typename T>
using JointArray = std::array<T, kNumJoints>;

/// The 12 leg joints, right leg first, as the energy measures of docs/method.md §7 sum them.
inline constexpr std::size_t kNumLegJoints = config::kNumLegJoints;
constexpr bool is_leg_joint(Joint joint) { return index(joint) < kNumLegJoints; }

/// A set of joints, bit `index(joint)` per joint: the joints a robot has, or those a motion
/// library drives. The capacity is kNumJoints; how many a robot uses is known at run time.
using JointSet = std::uint32_t;
static_assert(kNumJoints <= 32, "a JointSet holds 32 joints");

/// Every joint: the HIT-2's set.
inline constexpr JointSet kAllJoints = (JointSet{1} << kNumJoints) - 1u;

/// The 12 leg joints, which every robot the gait walks has.
inline constexpr JointSet kLegJoints = (JointSet{1} << kNumLegJoints) - 1u;

constexpr bool has_joint(JointSet set, std::size_t joint) { return ((set >> joint) & 1u) != 0u; }

/// How many joints `set` holds.
constexpr std::size_t joint_count(JointSet set) {
  std::size_t n = 0;
  for (; set != 0u; set &= set - 1u) ++n;
  return n;
}

}  // namespace stride
