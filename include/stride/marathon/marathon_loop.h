// The marathon's control loop (paper §3.4, Figure 10) over the HAL's devices, the one loop both
// the robot (V4L2 camera, C3024 servos) and the simulator (rendered camera, ODE servos) run:
// every control period the keyframe player's targets go to the servo bus; when the motion being
// played nears its end, the camera is read, the line perceived, the decision and the planner
// choose the next motion, and the player queues it so it follows without a stop; while it plays,
// the camera is also watched for gap markers. Every period the gyro, when there is one, is read
// and its heading integrated, the bias learnt while the robot stands. The loop reports what it saw
// and chose each tick; the application publishes that as telemetry.
// With a chained library (gait::Chain) walks follow walks at walking speed: walk_start leads
// into a walk chosen while the robot stands, walk_stop out of the walking before a standing
// motion or a stop. The decision plans from where the robot will be when the chosen motion
// begins: the line it saw is carried past what the playing motion still walks, and past the
// start or stop played first.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "stride/config.h"
#include "stride/decision/line_perception.h"
#include "stride/decision/marathon_controller.h"
#include "stride/gait/keyframe_player.h"
#include "stride/gait/motion.h"
#include "stride/gait/robot_model.h"
#include "stride/hal/camera.h"
#include "stride/hal/clock.h"
#include "stride/hal/gyro.h"
#include "stride/hal/servo_bus.h"
#include "stride/hal/tilt_sensor.h"
#include "stride/marathon/marathon_params.h"
#include "stride/planner/local_planner.h"
#include "stride/status.h"

namespace stride::marathon {

/// Constant configuration of the loop; every pointer outlives the loop.
struct MarathonLoopConfig {
  decision::ControllerConfig controller{};
  decision::PerceptionConfig perception{};
  /// The planner's view of the playable motions; entry k is played as motions[k].
  planner::MotionTable table{};
  std::array<const gait::Motion*, config::kMaxMotions> motions{};
  /// The chained library's start (gait::Chain::kStart) and stop (kStop), not in the table;
  /// required when a table motion begins or ends walking, null otherwise.
  const gait::Motion* walk_start = nullptr;
  const gait::Motion* walk_stop = nullptr;
  gait::PlayerParams player{};
  LoopParams loop{};  // when to look, and the tilt correction
  /// Loop time from reading a frame to its perception's result, s [0, 2]. 0 on the robot, where
  /// perceive_line's own run time passes inside the tick; a simulator, whose perception takes
  /// no simulated time, sets the board's figure. Meanwhile the robot plays on and no other
  /// frame is read (one perception at a time).
  float perception_delay_s = 0.0f;
  hal::HeadingParams heading{};  // the gyro's heading and bias
};

/// What one tick did. A look's or watch's frame is read perception_delay_s before the tick
/// its result arrives in (the same tick when 0).
struct LoopTick {
  bool looked = false;  // a look's perception arrived and a decision was made this tick
  /// When looked: whether the camera gave a frame (false: the decision ran on "no line", after
  /// kMaxGrabRetries refusals in a row).
  bool frame_ok = false;
  /// The camera refused a frame this tick: a look reads again the next tick, a watch is skipped.
  bool grab_failed = false;
  decision::Perception seen{};      // when looked or watched
  std::uint64_t perception_us = 0;  // when looked or watched: perceive_line's time (loop's clock)
  float frame_time_s = 0.0f;        // when looked or watched: the loop time the frame was read
  decision::ControllerStep step{};  // when looked
  std::uint64_t plan_us = 0;        // when looked: control_step's time, decision and plan
  /// When looked: the marker the decision was given, this frame's or, when it shows none, one
  /// watched for while the last motion played (distance carried to now; found: false if none).
  decision::MarkerCue marker{};
  bool watched = false;  // a watch's perception (a marker looked for while walking) arrived
  hal::Tilt tilt{};      // when looked: the tilt the decision was given
  /// When looked: the heading the decision was given (the gyro's at the frame).
  decision::HeadingCue heading{};
  /// With a gyro, every tick: its reading's status and rate, and the heading integrated so
  /// far and its bias (integrated_heading.valid: the read was fine and the bias is known).
  Status gyro_status = Status::kOk;
  float yaw_rate_rad_s = 0.0f;
  decision::HeadingCue integrated_heading{};
  float gyro_bias_rad_s = 0.0f;
  bool queued = false;  // when looked: step.motion was queued
  /// When looked: walk_start or walk_stop, queued before step.motion (or before standing still
  /// for good), else null.
  const gait::Motion* bridge = nullptr;
  bool stopped = false;             // the decision stands the robot still for good
  JointArray<float> targets_rad{};  // what went to the servo bus
  /// Status of the perception (kOk when looked and fine), the plan (a planner error falls
  /// back to the intent's motion), and the servo bus write.
  Status perception_status = Status::kOk;
  Status plan_status = Status::kOk;
  Status servo_status = Status::kOk;
};

/// The loop. No heap: the frame memory and the perception's work are the caller's.
class MarathonLoop {
 public:
  /// `clock` times the perception (a wall clock, also in the simulator). `gyro` may be null:
  /// the decision then dead-reckons with the motions' nominal turns; with one, the robot
  /// stands config.heading.start_stand_s at the start before its first look.
  MarathonLoop(const gait::RobotModel& model, const MarathonLoopConfig& config, hal::Camera& camera,
               hal::TiltSensor& tilt_sensor, hal::ServoBus& servos, const hal::Clock& clock,
               hal::FrameBuffer frame, decision::PerceptionWork& work, hal::Gyro* gyro = nullptr);

  /// Checks the configuration: controller against the table, perception, every table entry's
  /// motion set and valid for the player, walk_start and walk_stop set (valid, and of their
  /// chain state) when a motion begins or ends walking, the loop's and the heading's params.
  /// kInvalidArgument otherwise.
  Status validate() const;

  /// Starts from standing at `pose_rad` (the servos' present positions).
  void reset(const JointArray<float>& pose_rad);

  /// One control period at `time_s` (monotonic, seconds). `finish_crossed`: the finish line
  /// has been seen crossed (the decision's step 8). Writes the player's targets to the servo
  /// bus even after the decision has stopped (holding the last pose).
  void tick(float time_s, bool finish_crossed, LoopTick& out);

  const decision::MarathonState& state() const { return state_; }
  const gait::KeyframePlayer& player() const { return player_; }
  const hal::HeadingEstimator& heading() const { return heading_; }
  /// The decision stands the robot still for good (finished, fallen or lost).
  bool stopped() const { return stopped_; }
  /// Cycles (looks) so far.
  std::uint32_t cycles() const { return cycles_; }
  /// Frames the camera refused so far.
  std::uint32_t grab_failures() const { return grab_failures_; }

  /// Refusals in a row after which a look decides on "no line": a camera that fails once (a
  /// V4L2 timeout, a dropped frame) costs a tick, not a search; a dead one still stops the robot.
  static constexpr std::uint32_t kMaxGrabRetries = 10;

 private:
  // A frame's perception, from the frame's reading to its result's arrival.
  struct Sight {
    bool for_look = false;  // else a watch
    float frame_time_s = 0.0f;
    float arrives_s = 0.0f;
    bool frame_ok = false;  // the camera gave a usable frame
    decision::Perception seen{};
    decision::HeadingCue heading{};  // the gyro's heading at the frame
    Status status = Status::kOk;
    std::uint64_t perception_us = 0;
    // What the playing motion still had to walk then, as the planner sees the motion: it
    // carries the line, and the markers seen, to where the next motion starts.
    gait::Displacement ahead{};
    // How far forward the robot had walked then since the reset, as the planner sees the
    // motions (walked_m_ and the playing motion's part played).
    float walked_m = 0.0f;
  };

  bool time_to_look(float time_s);
  bool time_to_watch(float time_s);
  // Reads a frame and perceives it into sight_, whose result arrives perception_delay_s later.
  // False when the camera refused it and the read is to be tried again.
  bool read_frame(float time_s, bool for_look);
  // The sight's result: a look's decision, or a watch's marker kept for the next decision.
  void arrive(bool finish_crossed, LoopTick& out);
  void decide(bool finish_crossed, LoopTick& out);
  // The decision and plan for the line, marker and heading as they will be once the robot
  // has walked `ahead` (into out.step and out.plan_status; `state` advances).
  void plan_from(const gait::Displacement& ahead, decision::MarathonState& state,
                 const decision::TiltCue& tilt, bool finish_crossed, LoopTick& out) const;
  // The table motion `step` chose, or nullptr.
  const gait::Motion* chosen(const decision::ControllerStep& step) const;
  // walk_start or walk_stop when `next` (nullptr: standing still) cannot follow the last
  // motion queued as it ends, else nullptr.
  const gait::Motion* bridge_before(const gait::Motion* next) const;
  // Queues the bridge (when one) and `next`, and notes where the robot will be.
  void queue(const gait::Motion* bridge, const gait::Motion* next, LoopTick& out);
  // The part of the playing motion's time still to come (0 when none plays).
  float time_left_fraction() const;
  // Reads the gyro and integrates its sample (standing: idle for heading.still_after_s).
  void read_gyro(float time_s, LoopTick& out);

  const gait::RobotModel& model_;
  const MarathonLoopConfig& config_;
  hal::Camera& camera_;
  hal::TiltSensor& tilt_sensor_;
  hal::ServoBus& servos_;
  const hal::Clock& clock_;
  hal::FrameBuffer frame_;
  decision::PerceptionWork& work_;
  hal::Gyro* gyro_;
  hal::HeadingEstimator heading_;
  decision::HeadingCue heading_now_{};  // the last tick's heading, for the next frame
  float stood_since_s_ = -1.0f;         // no motion playing since (-1: one plays)
  gait::KeyframePlayer player_;
  decision::MarathonState state_{};
  // player_.motions_completed() while the last motion chosen plays: the look for its successor
  // is due then, not while a bridge before it plays.
  std::size_t look_during_ = kNotLooked;
  static constexpr std::size_t kNotLooked = ~std::size_t{0};
  // The robot walks (in the handover) when the last motion queued ends.
  bool walking_ = false;
  // The motion chosen behind a bridge queued while another motion played: the player holds one
  // motion waiting, so it is queued once `pending_after_` (the bridge) plays.
  const gait::Motion* pending_ = nullptr;
  const gait::Motion* pending_after_ = nullptr;
  float idle_since_s_ = -1.0f;
  float watched_at_s_ = -1.0f;             // last watch's time (-1: none in this motion) ...
  std::size_t watch_motion_ = kNotLooked;  // ... and its motion (motions_completed())
  // The last marker watched for since the last look, its distance at the frame it was seen
  // in, and how far the robot had walked then (Sight::walked_m).
  decision::MarkerCue watched_marker_{};
  float watched_walked_m_ = 0.0f;
  // The forward part of the motions played to their end since the reset, as the planner sees
  // them (bridges included): a marker watched for in one motion is carried by every motion
  // played after it until the look, not by the look's motion alone.
  float walked_m_ = 0.0f;
  Sight sight_{};
  bool in_flight_ = false;  // sight_ awaits its arrival
  bool stopped_ = false;
  std::uint32_t cycles_ = 0;
  std::uint32_t grab_failures_ = 0;
  std::uint32_t refusals_in_a_row_ = 0;
};

}  // namespace stride::marathon
