// A basic motion of the motion library (docs/method.md §8): joint keyframes for all 24 joints over
// time, the displacement it makes, its duration and its energy (docs/method.md §7, measured later).
// Data only, fixed capacity, no heap: the host reads and writes it (host/motion_library),
// the core plays it (stride/gait/keyframe_player.h) and plans with it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "stride/config.h"
#include "stride/joints.h"
#include "stride/status.h"

namespace stride::gait {

/// Longest motion or robot name, in characters (the stored array adds a terminating NUL).
inline constexpr std::size_t kMaxNameLength = config::kMaxNameLength;

/// A fixed-capacity, NUL-terminated name.
using Name = std::array<char, kMaxNameLength + 1>;

/// Joint targets at one instant of a motion.
struct Keyframe {
  float time_s = 0.0f;               // from the motion's start, in [0, duration_s]
  JointArray<float> angle_rad = {};  // indexed by stride::Joint
};

/// Relative pose the robot ends at, in the robot's frame at the motion's start (x forward,
/// y left, counter-clockwise positive), so a sequence composes as SE(2) transforms.
struct Displacement {
  float dx_m = 0.0f;
  float dy_m = 0.0f;
  float dtheta_rad = 0.0f;
};

/// The state a motion begins and ends in: standing still, or the chained walks' handover (a
/// double support at walking speed, gait::walking_handover), in which a walk follows a walk
/// without stopping. A standing motion needs the robot standing, a walk needs it walking.
enum class Chain : std::uint8_t {
  kStand,  // begins and ends standing
  kStart,  // begins standing, ends in the handover (walk_start)
  kWalk,   // begins and ends in the handover
  kStop,   // begins in the handover, ends standing (walk_stop)
};

inline constexpr bool begins_walking(Chain chain) {
  return chain == Chain::kWalk || chain == Chain::kStop;
}
inline constexpr bool ends_walking(Chain chain) {
  return chain == Chain::kStart || chain == Chain::kWalk;
}
/// The chain state of a motion that begins and ends as given.
inline constexpr Chain chain_of(bool begins_walking, bool ends_walking) {
  if (begins_walking) return ends_walking ? Chain::kWalk : Chain::kStop;
  return ends_walking ? Chain::kStart : Chain::kStand;
}

/// One basic motion M(k, t, d, theta, e). Keyframes are in strictly increasing time, the first
/// at 0 s and the last at duration_s; the player joins them with docs/method.md §6's raised cosine.
struct Motion {
  Name name = {};
  Chain chain = Chain::kStand;
  float duration_s = 0.0f;
  Displacement displacement = {};
  bool has_energy = false;  // false: energy not yet measured (written as `energy: null`)
  float energy = 0.0f;  // E = P_av + D_av + P_L of docs/method.md §7; meaningful iff has_energy
  // What the motion really moves the robot, measured by `stride-sim motion --update` (the
  // gait slips and yaws: the nominal displacement is the pattern's). Meaningful iff
  // has_measured; the planner plans with it when set.
  bool has_measured = false;
  Displacement measured = {};
  std::array<Keyframe, config::kMaxKeyframes> keyframes = {};
  std::size_t keyframe_count = 0;
};

/// The motions a robot can play, at most config::kMaxMotions, names unique.
struct MotionLibrary {
  Name robot = {};
  JointSet joints = kAllJoints;  // the joints its keyframes drive; the others hold 0
  std::array<Motion, config::kMaxMotions> motions = {};
  std::size_t count = 0;
};

/// Copies `text` into `name`. kInvalidArgument if empty or null, kCapacityExceeded if longer
/// than kMaxNameLength; `name` is then untouched.
Status set_name(Name& name, const char* text);

/// True when `name` holds exactly `text`.
bool name_equals(const Name& name, const char* text);

/// Appends a keyframe. kCapacityExceeded when full, kInvalidArgument when its time is not
/// finite, negative, or not after the previous keyframe's.
Status add_keyframe(Motion& motion, const Keyframe& keyframe);

/// Checks a motion's invariants: a name, duration_s > 0 and finite, at least one keyframe,
/// times strictly increasing from 0 to duration_s (within 1e-4 s), finite angles and
/// displacement, finite energy when has_energy. kInvalidArgument otherwise.
Status validate(const Motion& motion);

/// Appends a copy of `motion` (validated; kInvalidArgument if invalid or its name is taken,
/// kCapacityExceeded when the library is full).
Status add_motion(MotionLibrary& library, const Motion& motion);

/// The motion called `name`, or nullptr (a lookup that may miss: nothing is reported).
const Motion* find_motion(const MotionLibrary& library, const char* name);

/// Index of the motion called `name` in library.motions; kOutOfRange when absent.
Status find_motion_index(const MotionLibrary& library, const char* name, std::size_t& index);

}  // namespace stride::gait
