#include "stride/decision/marathon_decision.h"

#include <cmath>

namespace stride::decision {
namespace {

bool is_final(Mode mode) {
  return mode == Mode::kLost || mode == Mode::kFallen || mode == Mode::kFinished;
}

Decision stopped(Mode mode) {
  Decision d;
  d.mode = mode;
  d.intent = Intent::kStop;
  return d;
}

// Where the planner should aim: the point `lookahead` metres along the line's near part, facing
// along the line, turned by half the bend when the line curves (the arc's mean direction).
void set_goal_on_line(const MarathonParams& params, const LineCue& line, bool curving,
                      Decision& d) {
  const float along = params.lookahead_m;
  d.goal_x_m = along * std::cos(line.heading_rad);
  d.goal_y_m = line.offset_m + along * std::sin(line.heading_rad);
  d.goal_theta_rad = line.heading_rad + (curving ? 0.5f * line.curve_rad : 0.0f);
  d.plan = true;
}

Decision follow_line(const MarathonParams& params, MarathonState& state, const LineCue& line) {
  Decision d;
  const float off = std::fabs(line.offset_m);
  d.warning = off > params.warning_offset_m;
  d.violation = off > params.violation_offset_m;
  const bool misaligned = std::fabs(line.heading_rad) > params.heading_tolerance_rad;
  const bool curving = std::fabs(line.curve_rad) > params.curve_threshold_rad;
  // On a bend the line ahead already points the bend's way, so a heading error in the bend's
  // direction is the curve gait's to take, not a correction's.
  const bool bend_explains_heading =
      curving && (line.heading_rad > 0.0f) == (line.curve_rad > 0.0f);
  if (off > params.correction_offset_m || (misaligned && !bend_explains_heading)) {
    // Step 5: turn toward the line's direction when misaligned, else step sideways onto it.
    d.mode = Mode::kCorrect;
    if (misaligned) {
      d.intent = line.heading_rad > 0.0f ? Intent::kTurnLeft : Intent::kTurnRight;
    } else {
      d.intent = line.offset_m > 0.0f ? Intent::kSideLeft : Intent::kSideRight;
    }
  } else if (curving) {
    d.mode = Mode::kCurve;  // step 6
    d.intent = line.curve_rad > 0.0f ? Intent::kCurveLeft : Intent::kCurveRight;
  } else {
    d.mode = Mode::kFollow;  // step 7
    d.intent = Intent::kForward;
  }
  set_goal_on_line(params, line, curving, d);
  // Where the line leads: the local goal's side, which counts its heading and bend, not only
  // where it passed beside the robot.
  state.last_offset_m = d.goal_y_m;
  state.search_cycles = 0;
  state.blind_walked_m = 0.0f;
  // Line found again after a gap or a search: that marker is spent.
  if (state.mode == Mode::kCrossGap || state.mode == Mode::kSearch) {
    state.marker = MarkerDirection::kNone;
  }
  state.gap_cycles = 0;
  return d;
}

Decision without_line(const MarathonParams& params, MarathonState& state) {
  if (state.marker != MarkerDirection::kNone && state.gap_cycles < params.gap_cycles_max) {
    // An arrow marker said where the line goes on (FIRA: a corner of 0 or 90 deg at the marker,
    // then up to 2 m of gap): walk on to the marker, turn its way, then walk across until the
    // line is in view again.
    ++state.gap_cycles;
    Decision d;
    d.mode = Mode::kCrossGap;
    const bool turning = state.marker != MarkerDirection::kForward;
    if (state.marker_ahead_m > 0.0f || !turning || state.gap_turns >= params.gap_turn_cycles) {
      d.intent = Intent::kForward;
      state.marker_ahead_m -= params.forward_step_m;
    } else {
      d.intent = state.marker == MarkerDirection::kLeft ? Intent::kTurnLeft : Intent::kTurnRight;
      ++state.gap_turns;
    }
    return d;
  }
  // The line last led straight on: it ends (or breaks) just ahead of the camera's view, and
  // the feet have not got there yet. Walk on a little before searching.
  if (std::fabs(state.last_offset_m) < params.correction_offset_m &&
      state.blind_walked_m < params.blind_forward_m && state.search_cycles == 0) {
    state.blind_walked_m += params.forward_step_m;
    Decision d;
    d.mode = Mode::kSearch;
    d.intent = Intent::kForward;
    return d;
  }
  if (state.search_cycles >= params.search_cycles_max) return stopped(Mode::kLost);
  ++state.search_cycles;
  // Turn toward where the line was last seen (or where the marker pointed).
  bool left = state.last_offset_m >= 0.0f;
  if (state.marker == MarkerDirection::kLeft) left = true;
  if (state.marker == MarkerDirection::kRight) left = false;
  Decision d;
  d.mode = Mode::kSearch;
  d.intent = left ? Intent::kTurnLeft : Intent::kTurnRight;
  return d;
}

}  // namespace

Status validate(const MarathonParams& p) {
  const bool positive = p.correction_offset_m > 0.0f && p.heading_tolerance_rad > 0.0f &&
                        p.curve_threshold_rad > 0.0f && p.lookahead_m > 0.0f &&
                        p.fall_tilt_rad > 0.0f && p.search_cycles_max > 0 &&
                        p.forward_step_m > 0.0f;
  const bool ordered =
      p.correction_offset_m < p.warning_offset_m && p.warning_offset_m < p.violation_offset_m;
  if (!positive || !ordered) return report_error(Status::kInvalidArgument, "MarathonParams");
  return Status::kOk;
}

Decision decide(const MarathonParams& params, MarathonState& state, const LineCue& line,
                const MarkerCue& marker, const TiltCue& tilt, bool finish_crossed) {
  ++state.cycles;
  if (is_final(state.mode)) return stopped(state.mode);
  Decision d;
  if (finish_crossed) {
    d = stopped(Mode::kFinished);  // step 8
  } else if (std::fabs(tilt.roll_rad) > params.fall_tilt_rad ||
             std::fabs(tilt.pitch_rad) > params.fall_tilt_rad) {
    d = stopped(Mode::kFallen);
  } else {
    if (marker.found && marker.direction != MarkerDirection::kNone) {
      state.marker = marker.direction;
      state.marker_ahead_m = marker.distance_m;
      state.gap_turns = 0;
    }
    d = line.found ? follow_line(params, state, line) : without_line(params, state);
  }
  state.mode = d.mode;
  return d;
}

const char* to_string(Mode mode) {
  switch (mode) {
    case Mode::kFollow: return "follow";
    case Mode::kCorrect: return "correct";
    case Mode::kCurve: return "curve";
    case Mode::kSearch: return "search";
    case Mode::kCrossGap: return "cross_gap";
    case Mode::kLost: return "lost";
    case Mode::kFallen: return "fallen";
    case Mode::kFinished: return "finished";
  }
  return "unknown";
}

const char* to_string(Intent intent) {
  switch (intent) {
    case Intent::kForward: return "forward";
    case Intent::kTurnLeft: return "turn_left";
    case Intent::kTurnRight: return "turn_right";
    case Intent::kSideLeft: return "left";
    case Intent::kSideRight: return "right";
    case Intent::kCurveLeft: return "curve_left";
    case Intent::kCurveRight: return "curve_right";
    case Intent::kStop: return "stop";
  }
  return "unknown";
}

}  // namespace stride::decision
