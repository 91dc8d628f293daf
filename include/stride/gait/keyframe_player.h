// Plays motions at the control rate (100 Hz): joint targets for all 24 joints, keyframes and
// successive motions joined by docs/method.md §6's raised cosine (continuous angle, zero speed at
// the joins), every tick's change held within the servos' speed limits (and counted when the
// limiter acts, never silently). The paper's literal eq. 6 is selectable only to show it fails.
#pragma once

#include <cstddef>
#include <cstdint>

#include "stride/gait/motion.h"
#include "stride/gait/robot_model.h"
#include "stride/joints.h"
#include "stride/status.h"

namespace stride::gait {

/// The transition between two joint angles.
enum class Connector : std::uint8_t {
  kRaisedCosine,  // docs/method.md §6: theta_i + (theta_j - theta_i) (1 - cos(pi tau)) / 2
  kPaperEq6,      // paper eq. 6 as printed: theta_i + (theta_j - theta_i) / 2 sin(pi tau) (wrong)
};

/// Angle of the transition from `from_rad` to `to_rad` at phase tau in [0, 1] (clamped).
float connector_angle(Connector connector, float from_rad, float to_rad, float tau);

/// Its time derivative, for a transition lasting `duration_s`, at phase tau in [0, 1].
float connector_velocity(Connector connector, float from_rad, float to_rad, float duration_s,
                         float tau);

/// Player settings.
struct PlayerParams {
  float control_period_s = 0.01f;
  float min_join_s = 0.10f;          // shortest transition into a motion from other targets
  float join_speed_fraction = 0.5f;  // a join's peak speed, as a fraction of the servo's
  Connector connector = Connector::kRaisedCosine;
};

/// The keyframe player. Holds pointers to motions (the library outlives the player); no heap.
class KeyframePlayer {
 public:
  /// `model` supplies the servo speed limits. Starts idle, holding all-zero targets.
  KeyframePlayer(const RobotModel& model, const PlayerParams& params);

  /// Holds `angle_rad` (e.g. the servos' present positions) and forgets any motion.
  void reset(const JointArray<float>& angle_rad);

  /// Plays `motion` when the current one ends (now, if idle). One slot: kCapacityExceeded if a
  /// motion is already waiting; kInvalidArgument if `motion` fails validate().
  Status enqueue(const Motion& motion);

  /// Drops the current and waiting motions and joins into `motion` from the present targets.
  Status play_now(const Motion& motion);

  /// Advances one control period and writes the 24 joint targets.
  void tick(JointArray<float>& targets_rad);

  /// True while joining into or playing a motion, or while one is waiting.
  bool busy() const;

  /// The motion being joined into or played, or nullptr when idle.
  const Motion* current() const { return current_; }

  /// Time into the current motion (0 while joining into it), s.
  float motion_time_s() const;

  /// Ticks in which the speed limiter had to hold back at least one joint.
  std::size_t speed_limited_ticks() const { return speed_limited_ticks_; }

  /// Motions played to their end since construction or reset().
  std::size_t motions_completed() const { return motions_completed_; }

 private:
  void start(const Motion& motion);
  void desired(JointArray<float>& out) const;

  JointArray<float> max_step_rad_ = {};
  PlayerParams params_;
  JointArray<float> output_ = {};
  JointArray<float> join_from_ = {};
  const Motion* current_ = nullptr;
  const Motion* queued_ = nullptr;
  std::uint32_t join_ticks_ = 0;
  std::uint32_t tick_ = 0;  // ticks since the current motion's join began
  std::size_t segment_ = 0;
  std::size_t speed_limited_ticks_ = 0;
  std::size_t motions_completed_ = 0;
};

/// The bounded on-line adjustment from the tilt sensor: leaning forward (pitch > 0, radians
/// about y) raises both ankle pitches by gain_pitch * pitch (toes press down), tipping about x
/// (roll) adds gain_roll * roll to both ankle rolls; each correction is at most
/// max_correction_rad.
struct TiltCorrection {
  float gain_pitch = 0.3f;
  float gain_roll = 0.3f;
  float max_correction_rad = 0.08f;
};

/// Applies `correction` for the tilt (pitch_rad, roll_rad) to `targets_rad`, keeping every
/// corrected joint inside the model's limits (a correction that would cross a limit stops at
/// it; `limited` counts those joints). kInvalidArgument on non-finite tilt or negative bounds:
/// targets untouched.
Status apply_tilt_correction(const RobotModel& model, const TiltCorrection& correction,
                             float pitch_rad, float roll_rad, JointArray<float>& targets_rad,
                             std::size_t& limited);

}  // namespace stride::gait
