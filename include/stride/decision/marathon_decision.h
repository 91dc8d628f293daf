// The marathon decision of method.md §9 (paper §3.4, steps 1-8): from what vision saw of the
// line (and of an arrow marker at a gap) and from the tilt sensor, choose what the robot does
// next and where the local planner should aim. Pure logic: no devices, no heap.
//
// All cues are in the robot's ground frame at the decision instant: x forward, y left, angles
// counter-clockwise (left) positive.
#pragma once

#include <cstdint>

#include "stride/decision/param_ranges.h"
#include "stride/math/se2.h"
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
  float near_m = 0.0f;  // how far ahead the near part's fit lies, the cue carried back from there
  bool short_piece = false;  // its parts lie too near together to measure where it goes (not
                             // one that leaves through a side: a bend taken out of view)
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

/// The heading integrated from the yaw-rate gyro when the frame was taken (+: left), from any
/// fixed origin: what the robot turned between two decisions is the difference of theirs.
struct HeadingCue {
  bool valid = false;  // a working gyro, its bias learnt (else the motions' nominal turns count)
  float heading_rad = 0.0f;
};

/// What the decision reckons one motion of each kind does (dead reckoning before note_motion()
/// says, the blind walk's and the corner's distances, the search's and the gap turn's counts).
/// Not tuning: derived from the motion library in one place, host::make_marathon_controller(),
/// and not in data/marathon.yaml. The defaults are what the shipped HIT-2 library
/// (data/motions/hit2.yaml) gives.
struct MotionSteps {
  float forward_step_m = 0.4679756f;  // one forward motion's advance, m, > 0 [0.01, 2]
  float side_step_m = 0.04097639f;    // one side step's reach, m, > 0 (sign: its side) [0.005, 0.5]
  std::uint16_t gap_turn_cycles = 5;  // turn motions that make a quarter turn [1, 1000]
  std::uint16_t search_cycles_max = 4;  // turns searched toward where the line was, then twice
                                        // as many back the other way, then stop [1, 1000]
  float step_back_m = 0.0f;  // one step back's retreat, m (0: none, the decision never steps
                             // back) [0, 1]
};

template <class P, class F>
if_params_t<P, MotionSteps> visit_params(P& p, F&& f) {
  f("forward_step_m", p.forward_step_m, 0.01f, 2.0f);
  f("side_step_m", p.side_step_m, 0.005f, 0.5f);
  f("gap_turn_cycles", p.gap_turn_cycles, std::uint16_t{1}, std::uint16_t{1000});
  f("search_cycles_max", p.search_cycles_max, std::uint16_t{1}, std::uint16_t{1000});
  f("step_back_m", p.step_back_m, 0.0f, 1.0f);
}

/// Constant parameters of the decision: distances in metres, angles in radians (+: left), each
/// in its closed range [min, max]. The defaults are the tuning that runs (data/marathon.yaml
/// holds the same values under `decision:`).
struct DecisionParams {
  float correction_offset_m = 0.05f;      // |offset| above this: correct toward the line (step 5)
                                          // [0.005, 0.5]; below warning_offset_m
  float heading_tolerance_rad = 0.17f;    // |heading| above this: turn to the line's direction;
                                          // also the gap crossing's steering band [0.01, 1]
  float curve_threshold_rad = 0.20f;      // |alpha| above this: the curve gait (step 6) [0.01, 1.5]
  float curve_goal_turn_fraction = 0.5f;  // without a curvature, a curving goal faces along the
                                          // tangent turned by this part of alpha [0, 1]
  float warning_offset_m = 0.30f;    // the paper's yellow positions: warn in telemetry [0.01, 1];
                                     // between correction_offset_m and violation_offset_m
  float violation_offset_m = 0.50f;  // the rule: leaving the track [0.01, 2]
  // Aim at the far end of the line in view: the head camera sees the floor from about 0.11 to
  // 0.49 m ahead. Nearer (one forward motion) a curve gait that lags the bend is chosen cycle
  // after cycle and the robot drifts out of the circle.
  float lookahead_m = 0.5f;  // local goal this far along the line ... [0.05, 2]
  // ... or this far when it runs on out of view, where the long motions end (0.82 m straight,
  // 0.75 m on a 1 m radius), so the planner may take them (0: lookahead_m) [0, 3]
  float lookahead_open_m = 0.8f;
  // Where an arrow marker's centre shows whole in the camera's view, mid-view (0: off). A line
  // that ends in view may be a gap's start with its marker just past the end: the robot closes
  // in until the marker would be this far ahead, then goes on by goals no farther than this
  // until the end is passed, instead of striding past a marker unseen. [0, 2]
  float marker_sight_m = 0.30f;
  // The marker stands this far past the end of the painted line, where the course turns
  // (docs/formats.md: the marker stands at the gap's start; the simulator centres it 0.10 m
  // on). [0, 1]
  float marker_past_corner_m = 0.10f;
  float fall_tilt_rad = 0.70f;  // |roll| or |pitch| above this: fallen [0.1, 1.5]
  // A lost line is searched for over at most this much turning toward its side: more, and the
  // robot could find the line again facing back the way it came. With the turn motion's angle
  // it gives MotionSteps::search_cycles_max. [0.05, pi]
  float search_angle_rad = 1.30899692f;  // 75 deg
  float blind_forward_m = 0.30f;  // a line lost straight ahead (its end, as the camera sees from
                                  // ahead of the feet) is walked on this far before a search
                                  // [0, 2]
  std::uint16_t gap_cycles_max = 80;  // decisions of a bounded walk across a gap [1, 1000]
  float gap_max_m = 2.6f;  // a crossing that walks this far blind has missed the line: search
                           // (the laws: gaps up to 2 m; the camera sees some 0.5 m ahead)
                           // [0.1, 10]
  // Across a gap the robot steers for the course this far on: where the line resumes (gaps are
  // up to 2 m), not a point in the gap, which made it cut across at an angle and pass the
  // line's start beside it. [0.1, 10]
  float pursuit_m = 2.0f;
  // At a left/right marker the corner is taken once it is less than this many forward motions
  // ahead. [0, 2]
  float corner_lead_steps = 0.5f;
  // Past a gap's corner, a line more than this off the course's dead-reckoned direction is the
  // one the robot came along (its end, back in view as it turns), not the one it looks for ...
  float max_course_heading_error_rad = 0.785398185f;  // 45 deg [0.05, pi]
  // ... and so is a piece bent more than this: the laws' tightest bend (1 m radius) turns the
  // line by 0.4 rad over the camera's 0.4 m of floor. [0.05, pi]
  float max_course_bend_rad = 0.6f;
  // Before the corner or once a crossing has turned into a search, a line found more than this
  // off the course the marker announced runs back the way the robot came: at a 90 deg corner
  // the line it came along lies a quarter turn off the course ahead. [0.05, pi]
  float max_rejoin_heading_error_rad = 1.04719758f;  // 60 deg
  // Decisions in a row with the line in view after a gap before its marker is spent (a glimpse
  // of its tip at the edge of the view may vanish again as the robot turns to it). [1, 255]
  std::uint8_t line_streak_min = 3;
  MotionSteps steps{};  // from the motion library, not tuning (see MotionSteps)
};

/// The tuning of DecisionParams (not its `steps`): key, field and range, as data/marathon.yaml
/// names them under `decision:`.
template <class P, class F>
if_params_t<P, DecisionParams> visit_params(P& p, F&& f) {
  f("correction_offset_m", p.correction_offset_m, 0.005f, 0.5f);
  f("heading_tolerance_rad", p.heading_tolerance_rad, 0.01f, 1.0f);
  f("curve_threshold_rad", p.curve_threshold_rad, 0.01f, 1.5f);
  f("curve_goal_turn_fraction", p.curve_goal_turn_fraction, 0.0f, 1.0f);
  f("warning_offset_m", p.warning_offset_m, 0.01f, 1.0f);
  f("violation_offset_m", p.violation_offset_m, 0.01f, 2.0f);
  f("lookahead_m", p.lookahead_m, 0.05f, 2.0f);
  f("lookahead_open_m", p.lookahead_open_m, 0.0f, 3.0f);
  f("marker_sight_m", p.marker_sight_m, 0.0f, 2.0f);
  f("marker_past_corner_m", p.marker_past_corner_m, 0.0f, 1.0f);
  f("fall_tilt_rad", p.fall_tilt_rad, 0.1f, 1.5f);
  f("search_angle_rad", p.search_angle_rad, 0.05f, math::kPi);
  f("blind_forward_m", p.blind_forward_m, 0.0f, 2.0f);
  f("gap_cycles_max", p.gap_cycles_max, std::uint16_t{1}, std::uint16_t{1000});
  f("gap_max_m", p.gap_max_m, 0.1f, 10.0f);
  f("pursuit_m", p.pursuit_m, 0.1f, 10.0f);
  f("corner_lead_steps", p.corner_lead_steps, 0.0f, 2.0f);
  f("max_course_heading_error_rad", p.max_course_heading_error_rad, 0.05f, math::kPi);
  f("max_course_bend_rad", p.max_course_bend_rad, 0.05f, math::kPi);
  f("max_rejoin_heading_error_rad", p.max_rejoin_heading_error_rad, 0.05f, math::kPi);
  f("line_streak_min", p.line_streak_min, std::uint8_t{1}, std::uint8_t{255});
}

/// The bands in order: correction_offset_m < warning_offset_m < violation_offset_m.
inline bool bands_ordered(const DecisionParams& p) {
  return p.correction_offset_m < p.warning_offset_m && p.warning_offset_m < p.violation_offset_m;
}

/// Every field (steps included) inside its range, and the bands in order: kOutOfRange naming
/// the first field outside, kInvalidArgument for bands out of order.
Status validate(const MotionSteps& steps);
Status validate(const DecisionParams& params);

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
  kStepBack,
  kStop,
};

/// One cycle's decision.
struct Decision {
  Mode mode = Mode::kFollow;
  Intent intent = Intent::kStop;
  bool warning = false;    // |offset| beyond the warning band (telemetry)
  bool violation = false;  // |offset| beyond the violation band, as far as vision can tell
  bool plan = false;       // true: let the local planner reach the goal below
  bool bend = false;       // the line ahead bends (|alpha| beyond curve_threshold_rad)
  float goal_x_m = 0.0f;   // local goal for the planner (robot frame)
  float goal_y_m = 0.0f;
  float goal_theta_rad = 0.0f;
};

/// Dead reckoning between decisions: the motion chosen last cycle, at its library displacement
/// (measured in the simulator where the library says so), turned by what the gyro measured
/// when there is one. Across a gap it is all the robot has. Without a gyro, turns are not
/// corrected by what the line shows: learnt from the line in view, the turns on the spot came
/// out short of what the robot turned (18 of 34 hurocup laps lost at a gap), and learnt from
/// all turning motions, the veers' gain spoilt the turns.
struct Odometry {
  bool pending = false;     // a motion was chosen last cycle and is not yet accounted for
  float dx_m = 0.0f;        // its nominal displacement in the robot frame (forward, ...
  float dy_m = 0.0f;        // ... and to the left)
  float dtheta_rad = 0.0f;  // its nominal turn (+: left)
};

/// Mutable state carried between cycles; start from a default-constructed one.
struct MarathonState {
  Mode mode = Mode::kFollow;
  float last_offset_m = 0.0f;  // side the line last led to (its local goal's y), to search there
  MarkerDirection marker = MarkerDirection::kNone;  // last marker seen, until the line returns
  float marker_ahead_m = 0.0f;  // dead-reckoned distance still to walk to the marker
  std::uint16_t search_cycles = 0;
  // With a gyro the search turns by angle, not by count: turned so far toward the side it
  // began on (+), and whether it has swung back the other way.
  float search_turned_rad = 0.0f;
  bool search_back = false;
  std::uint16_t gap_cycles = 0;
  std::uint16_t gap_turns = 0;  // turn motions made at the current marker
  float spot_turn_rad = 0.0f;   // what the last turn on the spot turned (+: left; 0: none yet),
  bool turned_on_spot = false;  // and whether it was the last motion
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
  // A line's end was seen and no marker since (until a line runs on out of view), how far the
  // robot stepped back from it to look for the marker standing, and whether a look from there
  // saw the end again.
  bool end_unmarked = false;
  float stepped_back_m = 0.0f;
  bool end_looked_back = false;
  Odometry odometry{};
  HeadingCue heading{};  // the gyro's heading at the last decision
  // The direction of travel, so that no line is followed back the way the robot came. Both
  // angles share one frame: the robot's heading, reckoned from the turns it made (the gyro's
  // where it measured, else the motions'), and the course's, taken from a line followed for
  // line_streak_min decisions in a row and turned by a marker's corner. Until a line has been
  // followed that long again, a line in view must continue this course.
  float reckoned_heading_rad = 0.0f;
  bool travel_known = false;
  float travel_heading_rad = 0.0f;
  bool travel_by_marker = false;  // the course is a marker's corner's, no line followed since
  bool travel_holds = false;      // taken from a line whose direction holds (out of view, or long)
  // The bend per metre of the line the direction was taken from: the course turns by it as the
  // robot walks on (on a 1 m circle, by a quarter turn every 1.6 m).
  float travel_bend_per_m = 0.0f;
  std::uint32_t gaps_crossed = 0;   // crossings that ended with the line followed again
  std::uint32_t lines_refused = 0;  // decisions that refused the line in view as off the course
};

/// One decision cycle. `finish_crossed` comes from outside (the referee, or the simulator's
/// track): the robot cannot see the finish itself. Stopped modes (kLost, kFallen, kFinished)
/// are final and keep answering kStop. With a valid `heading` in this cycle and the last, the
/// dead reckoning turns by the heading's change, and a search turns until it has swept its
/// angle.
Decision decide(const DecisionParams& params, MarathonState& state, const LineCue& line,
                const MarkerCue& marker, const TiltCue& tilt, bool finish_crossed,
                const HeadingCue& heading = {});

/// Tells the decision which motion the controller chose this cycle (its nominal displacement
/// in the robot frame at the motion's start, as in the motion library), for the dead reckoning
/// of the next cycle. Without it, the next cycle assumes the intent's motion at params.steps: a
/// forward or side step, or a quarter turn over gap_turn_cycles.
void note_motion(MarathonState& state, float dx_m, float dy_m, float dtheta_rad);

/// Short stable names for telemetry and JSON.
const char* to_string(Mode mode);
const char* to_string(Intent intent);

}  // namespace stride::decision
