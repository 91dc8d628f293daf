// The marathon decision of method.md §9 (paper §3.4, steps 1-8): from what vision saw of the
// line (and of an arrow marker at a gap) and from the tilt sensor, choose what the robot does
// next and where the local planner should aim. Pure logic: no devices, no heap.
//
// All cues are in the robot's ground frame at the decision instant: x forward, y left, angles
// counter-clockwise (left) positive.
#pragma once

#include <cstdint>

#include "stride/status.h"
#include "stride/vision/marker_detector.h"

namespace stride::decision {

/// What vision reports about the line this cycle.
struct LineCue {
  bool found = false;
  float offset_m = 0.0f;     // lateral position of the line's centre beside the robot (+: left)
  float heading_rad = 0.0f;  // direction of the line's near part relative to the robot's heading
  float curve_rad = 0.0f;    // alpha: far part's direction minus near part's (+: bends left)
  float curvature_per_m = 0.0f;   // the bend per metre along the line (+: left; 0: unknown)
  bool runs_out_of_view = false;  // its far end leaves the camera's view: it goes on beyond ...
  float end_m = 0.0f;             // ... else it ends in view this far ahead (0: unknown)
};

using vision::MarkerDirection;

/// An arrow marker at a gap, as vision reports it.
struct MarkerCue {
  bool found = false;
  MarkerDirection direction = MarkerDirection::kNone;
  float distance_m = 0.0f;  // how far ahead its centre lies on the floor (0: unknown, at feet)
};

/// Trunk tilt from the tilt sensor.
struct TiltCue {
  float roll_rad = 0.0f;
  float pitch_rad = 0.0f;
};

/// Constant parameters of the decision; every distance in metres, every angle in radians.
struct MarathonParams {
  float correction_offset_m = 0.05f;    // |offset| above this: correct toward the line (step 5)
  float heading_tolerance_rad = 0.17f;  // |heading| above this: turn to the line's direction
  float curve_threshold_rad = 0.20f;    // |alpha| above this: the curve gait (step 6)
  float warning_offset_m = 0.30f;       // the paper's yellow positions: warn in telemetry
  float violation_offset_m = 0.50f;     // the rule: leaving the track
  float lookahead_m = 0.20f;            // local goal this far along the line ...
  float lookahead_open_m = 0.0f;  // ... or this far when it runs on out of view (0: lookahead_m)
  float fall_tilt_rad = 0.70f;    // |roll| or |pitch| above this: fallen
  std::uint16_t search_cycles_max = 12;  // a lost line: turns searched toward where it was,
                                         // then twice as many back the other way, then stop
  std::uint16_t gap_cycles_max = 80;     // bounded walk across a gap (2 m at ~4 cm a step, turns)
  std::uint16_t gap_turn_cycles = 6;     // turn motions that make the 90 deg of a left/right marker
  float gap_max_m = 2.6f;        // a crossing that walks this far blind has missed the line: search
                                 // (the laws: gaps up to 2 m; the camera sees some 0.5 m ahead)
  float forward_step_m = 0.04f;  // one forward motion's advance, for dead reckoning
  float blind_forward_m = 0.30f;  // a line lost straight ahead (its end, as the camera sees from
                                  // ahead of the feet) is walked on this far before a search
  // Where an arrow marker's centre shows whole in the camera's view (0: off). A line that ends
  // in view may be a gap's start with its marker just past the end: the robot closes in until
  // the marker would be this far ahead, instead of striding past it unseen.
  float marker_sight_m = 0.0f;
};

/// Check of the parameters' consistency: kInvalidArgument when a band or bound is not positive
/// or the bands are out of order (correction < warning < violation).
Status validate(const MarathonParams& params);

/// What the decision is doing.
enum class Mode : std::uint8_t {
  kFollow,    // on the line, walking along it (steps 2, 7)
  kCorrect,   // off the line or misaligned: turning or side-stepping back (step 5)
  kCurve,     // the line ahead bends: curve gait (step 6)
  kSearch,    // line lost, no marker: bounded turning search
  kCrossGap,  // line lost after an arrow marker: walk to it, turn its way, walk across
  kLost,      // the search ran out: stopped
  kFallen,    // the tilt says the robot is down: stopped
  kFinished,  // the finish line was crossed (step 8): stopped
};

/// The basic motion the decision asks for when the planner is not used (or as its fallback).
enum class Intent : std::uint8_t {
  kForward,
  kTurnLeft,
  kTurnRight,
  kSideLeft,
  kSideRight,
  kCurveLeft,
  kCurveRight,
  kStop,
};

/// One cycle's decision.
struct Decision {
  Mode mode = Mode::kFollow;
  Intent intent = Intent::kStop;
  bool warning = false;    // |offset| beyond the warning band (telemetry)
  bool violation = false;  // |offset| beyond the violation band, as far as vision can tell
  bool plan = false;       // true: let the local planner reach the goal below
  float goal_x_m = 0.0f;   // local goal for the planner (robot frame)
  float goal_y_m = 0.0f;
  float goal_theta_rad = 0.0f;
};

/// Dead reckoning between decisions: the motion chosen last cycle, at its library displacement
/// (measured in the simulator where the library says so). Across a gap it is all the robot
/// has. Turns are not corrected by what the line shows: learnt from the line in view, the
/// turns on the spot came out short of what the robot turned (18 of 34 hurocup laps lost at
/// a gap), and learnt from all turning motions, the veers' gain spoilt the turns.
struct Odometry {
  bool pending = false;     // a motion was chosen last cycle and is not yet accounted for
  float dx_m = 0.0f;        // its nominal displacement in the robot frame (forward, ...
  float dy_m = 0.0f;        // ... and to the left)
  float dtheta_rad = 0.0f;  // its nominal turn (+: left)
  // Learnt: mean yaw a forward motion adds to its nominal turn. Measured, not applied: the
  // HIT-2's forward motion yaws some +-5 deg from one motion to the next with a mean that
  // changes sign along a run, and taking the mean off made the blind crossings worse.
  float forward_yaw_rad = 0.0f;
  std::uint16_t walk_samples = 0;  // observations behind forward_yaw_rad
  bool line_seen = false;          // the line was in view at the last decision ...
  float line_heading_rad = 0.0f;   // ... with this heading ...
  float line_curve_rad = 0.0f;     // ... and bend
};

/// Mutable state carried between cycles; start from a default-constructed one.
struct MarathonState {
  Mode mode = Mode::kFollow;
  float last_offset_m = 0.0f;  // side the line last led to (its local goal's y), to search there
  MarkerDirection marker = MarkerDirection::kNone;  // last marker seen, until the line returns
  float marker_ahead_m = 0.0f;  // dead-reckoned distance still to walk to the marker
  std::uint16_t search_cycles = 0;
  std::uint16_t gap_cycles = 0;
  std::uint16_t gap_turns = 0;  // turn motions made at the current marker
  float blind_walked_m = 0.0f;  // walked on since the line was lost straight ahead
  std::uint32_t cycles = 0;
  // Crossing a gap: the course's direction relative to the robot, dead-reckoned from the line's
  // last heading (turned by the marker's 90 deg at the corner), so the robot keeps to it blind.
  bool crossing = false;            // in a crossing since the marker (until the line is back)
  bool gap_turned = false;          // the marker's corner has been taken
  float course_heading_rad = 0.0f;  // where the course runs, relative to the robot's heading,
  float course_offset_m = 0.0f;     // and where it passes beside the robot (+: left), as LineCue
  std::uint8_t line_streak = 0;     // decisions in a row with the line in view
  float gap_walked_m = 0.0f;        // walked since the crossing began
  // The line's end last seen in view, dead-reckoned: where a gap may start. A step back can put
  // it just past the view's edge, where the line seems to run on.
  bool line_end_ahead = false;
  float line_end_ahead_m = 0.0f;
  Odometry odometry{};
};

/// One decision cycle. `finish_crossed` comes from outside (the referee, or the simulator's
/// track): the robot cannot see the finish itself. Stopped modes (kLost, kFallen, kFinished)
/// are final and keep answering kStop.
Decision decide(const MarathonParams& params, MarathonState& state, const LineCue& line,
                const MarkerCue& marker, const TiltCue& tilt, bool finish_crossed);

/// Tells the decision which motion the controller chose this cycle (its nominal displacement
/// in the robot frame at the motion's start, as in the motion library), for the dead reckoning
/// of the next cycle. Without it, the next cycle assumes the intent's motion: forward_step_m
/// ahead, or a turn of a quarter turn over gap_turn_cycles.
void note_motion(MarathonState& state, float dx_m, float dy_m, float dtheta_rad);

/// Short stable names for telemetry and JSON.
const char* to_string(Mode mode);
const char* to_string(Intent intent);

}  // namespace stride::decision
