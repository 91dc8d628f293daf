#include "stride/decision/marathon_decision.h"

#include <cmath>

#include "stride/math/se2.h"

namespace stride::decision {
namespace {

// The marker's corner turns the course by a quarter turn (the laws: a corner of 0 or 90 deg at
// the marker), and the gap turn's motions make it up.
constexpr float kQuarterTurnRad = 0.5f * math::kPi;
// A bend below this along the goal's distance is taken as straight: the arc's formulas divide
// by the curvature.
constexpr float kMinArcBendRad = 1e-3f;
// A line more than a quarter turn off the direction of travel runs, in part, back the way the
// robot came.
constexpr float kBackwardRad = kQuarterTurnRad;
// A lost line is searched for toward its side, then back past where the search began as far
// the other way: three sweeps of search_cycles_max turns, then the search has run out.
constexpr int kSearchSweeps = 3;
// With a gyro the search ends when it has swept its angle; turns that do not turn (a robot
// stuck on something) still end it after this many times the turns of the sweeps.
constexpr int kSearchTurnSlack = 2;

// A motion that shifts the robot less than this in its library displacement turns on the spot.
constexpr float kSpotTurnMaxShiftM = 0.005f;

// The nominal turn of one turning motion, as far as the parameters tell.
float turn_step_rad(const MotionSteps& steps) {
  return kQuarterTurnRad /
         static_cast<float>(steps.gap_turn_cycles > 0 ? steps.gap_turn_cycles : 1);
}

// Accounts for last cycle's motion: carries the course heading and the marker's distance
// along with the robot. The turn is the gyro's where it measured both decisions, else the
// motion's.
void dead_reckon(MarathonState& state, const HeadingCue& heading) {
  Odometry& o = state.odometry;
  if (o.pending) {
    const float turn = heading.valid && state.heading.valid
                           ? math::wrap_angle(heading.heading_rad - state.heading.heading_rad)
                           : o.dtheta_rad;
    // The course (a line n . p = offset in the robot frame, n = (-sin h, cos h)) seen from
    // where the motion took the robot: moved by (dx, dy), then turned.
    const float h = state.course_heading_rad;
    state.course_offset_m += std::sin(h) * o.dx_m - std::cos(h) * o.dy_m;
    state.course_heading_rad = math::wrap_angle(h - turn);
    state.reckoned_heading_rad = math::wrap_angle(state.reckoned_heading_rad + turn);
    state.travel_heading_rad =
        math::wrap_angle(state.travel_heading_rad + state.travel_bend_per_m * o.dx_m);
    state.turned_on_spot = o.dtheta_rad != 0.0f && std::fabs(o.dx_m) < kSpotTurnMaxShiftM &&
                           std::fabs(o.dy_m) < kSpotTurnMaxShiftM;
    if (state.turned_on_spot) state.spot_turn_rad = std::copysign(std::fabs(turn), o.dtheta_rad);
    if (state.search_cycles > 0) state.search_turned_rad += turn;
    state.marker_ahead_m -= o.dx_m;
    state.line_end_ahead_m -= o.dx_m;
    if (state.line_end_ahead_m < 0.0f) state.line_end_ahead = false;  // walked past it
    if (state.crossing) state.gap_walked_m += o.dx_m;
    o.pending = false;
  }
  state.heading = heading;
}

// Until a line has been followed line_streak_min decisions in a row (after the start, a gap or
// a loss), a line in view must continue the direction of travel. Past a gap's corner, a line far
// off it is the one the robot came along (its end, back in view as the robot turns), not the one
// it is looking for; so is a piece bent more than the course can bend in view (a stub at the
// view's edge). While the course is still the one a marker announced (a crossing that missed
// the line and searches), the tolerance is wider; after a plain loss (a bend, a glimpse lost)
// only a line pointing back is refused, as the bend may have turned the course far.
bool is_course_line(const DecisionParams& params, const MarathonState& state, const LineCue& line) {
  if (!line.found) return false;
  if (!state.travel_known || state.line_streak >= params.line_streak_min) return true;
  const bool past_corner = state.crossing && state.gap_turned;
  if (past_corner && std::fabs(line.curve_rad) > params.max_course_bend_rad) return false;
  // Past the corner the new line runs on from the gap's far side; a line that ends in view is
  // the old one's end, seen as the robot turns beside it.
  if (past_corner && !line.runs_out_of_view && line.end_m > 0.0f) return false;
  const float travel = math::wrap_angle(state.travel_heading_rad - state.reckoned_heading_rad);
  const float tolerance = past_corner              ? params.max_course_heading_error_rad
                          : state.travel_by_marker ? params.max_rejoin_heading_error_rad
                                                   : kBackwardRad;
  return std::fabs(math::wrap_angle(line.heading_rad - travel)) <= tolerance;
}

// Whether the line's direction in view can be trusted: it runs on out of view, or is long enough
// in view for its bend to be measured. A line's end close ahead, or its start at the view's far
// edge, leaves a short piece whose direction is the noisiest the camera gives (a few rows, some
// of them the tape's end).
bool direction_holds(const LineCue& line) {
  return !line.short_piece && (line.runs_out_of_view || line.curvature_per_m != 0.0f);
}

// The line seen as running `heading_rad`: turned about its near part, where it was seen.
void turn_line(LineCue& line, float heading_rad) {
  line.offset_m += line.near_m * (std::tan(line.heading_rad) - std::tan(heading_rad));
  line.heading_rad = heading_rad;
}

// Takes this cycle's line as the reference of the dead reckoning, and once it has been followed
// line_streak_min decisions in a row, as the direction of travel. A direction of travel taken
// from a line whose direction holds is renewed only by another such line.
void see_line(const DecisionParams& params, MarathonState& state, const LineCue& line) {
  if (line.found) {
    state.course_heading_rad = line.heading_rad;
    state.course_offset_m = line.offset_m;
    if (!line.runs_out_of_view && line.end_m > 0.0f) {
      state.line_end_ahead = true;
      state.line_end_ahead_m = line.end_m;
      state.end_unmarked = state.marker == MarkerDirection::kNone;
      state.end_looked_back = state.stepped_back_m > 0.0f;
    } else if (line.runs_out_of_view) {
      state.end_unmarked = false;
      state.stepped_back_m = 0.0f;
      state.end_looked_back = false;
    }
  }
  state.line_streak =
      line.found ? static_cast<std::uint8_t>(state.line_streak < 255 ? state.line_streak + 1 : 255)
                 : 0;
  const bool holds = direction_holds(line);
  if (state.line_streak >= params.line_streak_min && (holds || !state.travel_holds)) {
    state.travel_known = true;
    state.travel_by_marker = false;
    state.travel_holds = holds;
    state.travel_heading_rad = math::wrap_angle(state.reckoned_heading_rad + line.heading_rad);
    if (line.curvature_per_m != 0.0f) state.travel_bend_per_m = line.curvature_per_m;  // 0: unknown
  }
}

// What the intent's motion would do, until note_motion() says what was really chosen.
void expect_motion(const MotionSteps& steps, MarathonState& state, Intent intent) {
  Odometry& o = state.odometry;
  o.pending = intent != Intent::kStop;
  o.dx_m = 0.0f;
  o.dy_m = 0.0f;
  o.dtheta_rad = 0.0f;
  switch (intent) {
    case Intent::kForward: o.dx_m = steps.forward_step_m; break;
    case Intent::kSideLeft: o.dy_m = steps.side_step_m; break;
    case Intent::kSideRight: o.dy_m = -steps.side_step_m; break;
    case Intent::kTurnLeft: o.dtheta_rad = turn_step_rad(steps); break;
    case Intent::kTurnRight: o.dtheta_rad = -turn_step_rad(steps); break;
    case Intent::kCurveLeft:
      o.dx_m = steps.forward_step_m;
      o.dtheta_rad = turn_step_rad(steps);
      break;
    case Intent::kCurveRight:
      o.dx_m = steps.forward_step_m;
      o.dtheta_rad = -turn_step_rad(steps);
      break;
    case Intent::kStepBack: o.dx_m = -steps.step_back_m; break;
    default: break;
  }
}

bool is_final(Mode mode) {
  return mode == Mode::kLost || mode == Mode::kFallen || mode == Mode::kFinished;
}

Decision stopped(Mode mode) {
  Decision d;
  d.mode = mode;
  d.intent = Intent::kStop;
  return d;
}

// How far ahead the corner of a left or right marker lies, dead-reckoned: just before the
// marker, where the course turns.
float corner_ahead_m(const DecisionParams& params, const MarathonState& state) {
  return state.marker_ahead_m - params.marker_past_corner_m;
}

// A line in view that ends just before a left or right marker's corner, before its crossing:
// the course turns there, a quarter turn to the marker's side.
bool ends_at_corner(const MarathonState& state, const LineCue& line) {
  const bool cornering =
      state.marker == MarkerDirection::kLeft || state.marker == MarkerDirection::kRight;
  return cornering && !state.crossing && line.found && !line.runs_out_of_view && line.end_m > 0.0f;
}

// The corner is less than corner_lead_steps forward motions ahead: it is taken now. The line's
// end in view leads no farther, and a motion toward a goal along it would walk past the corner
// (the robot then turns that far beyond it, and the crossing keeps as far beside the new line).
bool corner_due(const DecisionParams& params, const MarathonState& state, const LineCue& line) {
  return ends_at_corner(state, line) &&
         corner_ahead_m(params, state) <= params.corner_lead_steps * params.steps.forward_step_m;
}

// How far along the line the planner should aim: the lookahead, or farther when the line runs
// on out of view (a goal past the view lets the planner take the long motions). Where its end
// has been seen a gap may follow, its marker just past the end: until a marker is seen the goal
// stops where that marker would come whole into view, and no nearer than marker_sight_m, so the
// robot does not stride past it; a left or right marker's goal stops at its corner.
float goal_distance_m(const DecisionParams& params, const MarathonState& state,
                      const LineCue& line) {
  if (ends_at_corner(state, line)) {
    return std::fmin(params.lookahead_m, corner_ahead_m(params, state));
  }
  const bool no_marker = state.marker == MarkerDirection::kNone;
  if (line.runs_out_of_view && !state.line_end_ahead && no_marker) {
    return params.lookahead_open_m > 0.0f ? params.lookahead_open_m : params.lookahead_m;
  }
  const float to_sight =
      state.line_end_ahead_m + params.marker_past_corner_m - params.marker_sight_m;
  if (params.marker_sight_m > 0.0f && state.line_end_ahead && no_marker) {
    // Never nearer than the sight: a sight point reached only by the look's prediction of where
    // the next motion starts has not been looked from, and a goal under the plan's tolerance
    // would give no plan. A goal this near is walked in short motions, each followed by a look.
    return std::fmin(params.lookahead_m, std::fmax(to_sight, params.marker_sight_m));
  }
  return params.lookahead_m;
}

// Where the planner should aim: the point `along` metres along the line, facing along it.
// Where vision measured a curvature the point lies on that arc (a straight tangent would put it
// outside the bend, and the robot would drift out and side-step back); without one, on the
// tangent, turned by half the bend when curving.
void set_goal_on_line(const DecisionParams& params, const LineCue& line, bool curving, float along,
                      Decision& d) {
  const float bend = line.curvature_per_m * along;
  if (std::fabs(bend) > kMinArcBendRad) {
    // The arc in the line's own frame, turned by the line's heading, from the line's point
    // beside the robot.
    const float ax = std::sin(bend) / line.curvature_per_m;
    const float ay = (1.0f - std::cos(bend)) / line.curvature_per_m;
    const float c = std::cos(line.heading_rad), s = std::sin(line.heading_rad);
    d.goal_x_m = c * ax - s * ay;
    d.goal_y_m = line.offset_m + s * ax + c * ay;
    d.goal_theta_rad = line.heading_rad + bend;
  } else {
    d.goal_x_m = along * std::cos(line.heading_rad);
    d.goal_y_m = line.offset_m + along * std::sin(line.heading_rad);
    d.goal_theta_rad =
        line.heading_rad + (curving ? params.curve_goal_turn_fraction * line.curve_rad : 0.0f);
  }
  d.plan = true;
}

// How far the robot's heading is from the line's directions between the near part and the
// goal (+: the line runs to the left of it): 0 while the robot heads where the line runs
// somewhere up to the goal, else the nearer end. The correction turns by this and the planner
// aims at the goal, so the two agree on where the robot should head.
float heading_error_rad(float near_heading_rad, float goal_heading_rad) {
  const float low = std::fmin(near_heading_rad, goal_heading_rad);
  const float high = std::fmax(near_heading_rad, goal_heading_rad);
  return low > 0.0f ? low : high < 0.0f ? high : 0.0f;
}

Decision follow_line(const DecisionParams& params, MarathonState& state, const LineCue& line,
                     bool marker_fresh) {
  Decision d;
  const float off = std::fabs(line.offset_m);
  d.warning = off > params.warning_offset_m;
  d.violation = off > params.violation_offset_m;
  const bool curving = std::fabs(line.curve_rad) > params.curve_threshold_rad;
  d.bend = curving;
  set_goal_on_line(params, line, curving, goal_distance_m(params, state, line), d);
  const float heading_error = heading_error_rad(line.heading_rad, d.goal_theta_rad);
  const bool misaligned = std::fabs(heading_error) > params.heading_tolerance_rad;
  // On a bend the line ahead already points the bend's way, so a heading error in the bend's
  // direction is the curve gait's to take, not a correction's.
  const bool bend_explains_heading =
      curving && (line.heading_rad > 0.0f) == (line.curve_rad > 0.0f);
  if (off > params.correction_offset_m || (misaligned && !bend_explains_heading)) {
    // Step 5: turn toward the line's direction when misaligned, else step sideways onto it.
    d.mode = Mode::kCorrect;
    if (misaligned) {
      d.intent = heading_error > 0.0f ? Intent::kTurnLeft : Intent::kTurnRight;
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
  // Where the line leads: the local goal's side, which counts its heading and bend, not only
  // where it passed beside the robot.
  state.last_offset_m = d.goal_y_m;
  state.search_cycles = 0;
  state.blind_walked_m = 0.0f;
  // Line found again after a search, or seen line_streak_min times in a row after a gap: that
  // marker is spent (not one seen in this very look, before its gap).
  if ((state.mode == Mode::kSearch && !marker_fresh) ||
      (state.crossing && state.line_streak >= params.line_streak_min)) {
    // A crossing is over the gap once the new line is seen: past the corner, or past a forward
    // marker (before a corner, the line in view is the old one's end).
    if (state.crossing && (state.gap_turned || state.marker == MarkerDirection::kForward)) {
      ++state.gaps_crossed;
    }
    state.marker = MarkerDirection::kNone;
    state.crossing = false;
    state.gap_turned = false;
    state.gap_cycles = 0;
  }
  if (!state.crossing) state.gap_cycles = 0;
  return d;
}

Decision without_line(const DecisionParams& params, MarathonState& state, bool by_heading) {
  if (state.marker != MarkerDirection::kNone && state.crossing &&
      (state.gap_cycles >= params.gap_cycles_max || state.gap_walked_m > params.gap_max_m)) {
    // Walked farther than a gap can be (the laws: 2 m) without the line: the crossing missed
    // it. Search from here, toward the marker's side.
    state.crossing = false;
    state.gap_turned = false;
    state.search_cycles = 0;
    state.blind_walked_m = params.blind_forward_m;
    const MarkerDirection side = state.marker;
    state.marker = MarkerDirection::kNone;
    state.last_offset_m = side == MarkerDirection::kRight  ? -1.0f
                          : side == MarkerDirection::kLeft ? 1.0f
                                                           : state.last_offset_m;
  }
  if (state.marker != MarkerDirection::kNone && state.gap_cycles < params.gap_cycles_max) {
    // An arrow marker said where the line goes on (FIRA: a corner of 0 or 90 deg at the marker,
    // then up to 2 m of gap): walk on to the marker, turn its way, then walk across until the
    // line is in view again.
    ++state.gap_cycles;
    if (!state.crossing) state.gap_walked_m = 0.0f;
    state.crossing = true;
    Decision d;
    d.mode = Mode::kCrossGap;
    d.intent = Intent::kForward;
    const bool cornering = state.marker != MarkerDirection::kForward;
    if (cornering && !state.gap_turned) {
      // Walk on while the corner (just before the marker) is more than half a motion ahead,
      // then take it: the course now runs a quarter turn to the marker's side.
      const float ahead = corner_ahead_m(params, state);
      if (ahead > params.corner_lead_steps * params.steps.forward_step_m) return d;
      // The new course runs from the corner, on the old line, a quarter turn to the side.
      const float h = state.course_heading_rad;
      const float cx = ahead, cy = state.course_offset_m / std::cos(h) + ahead * std::tan(h);
      const float h2 = math::wrap_angle(
          h + (state.marker == MarkerDirection::kLeft ? kQuarterTurnRad : -kQuarterTurnRad));
      state.gap_turned = true;
      state.course_heading_rad = h2;
      state.travel_known = true;
      state.travel_by_marker = true;
      state.travel_holds = false;
      state.travel_heading_rad = math::wrap_angle(state.reckoned_heading_rad + h2);
      state.travel_bend_per_m = 0.0f;  // a gap runs straight
      state.course_offset_m = -std::sin(h2) * cx + std::cos(h2) * cy;
    }
    // Keep to the course: steer for a point on it pursuit_m on (pure pursuit), turning when that
    // is off by more than the heading tolerance, else walking on. A turn on the spot moves the
    // aim by a whole turn (the last one's, as measured): within half a turn of the aim it would
    // leave the robot as far off the other way, and the next decision would turn it back, over
    // and over. A turn straight back lands where the last turn began, which needed that turn:
    // it is taken only when the last turn overshot by more than a whole turn.
    const float aim =
        state.course_heading_rad +
        std::atan2(state.course_offset_m * std::cos(state.course_heading_rad), params.pursuit_m);
    const float turn_rad =
        state.spot_turn_rad != 0.0f ? std::fabs(state.spot_turn_rad) : turn_step_rad(params.steps);
    const bool turn_back = state.turned_on_spot && (aim > 0.0f) != (state.spot_turn_rad > 0.0f);
    const float turn_beyond_rad =
        turn_back ? turn_rad : std::fmax(params.heading_tolerance_rad, 0.5f * turn_rad);
    if (std::fabs(aim) > turn_beyond_rad) {
      d.intent = aim > 0.0f ? Intent::kTurnLeft : Intent::kTurnRight;
      ++state.gap_turns;
    }
    return d;
  }
  // The line's end went out of view below without a marker: the looks while walking missed it,
  // or the gap has none. A gap's corner lies just past the end, beyond the reach of a search on
  // the spot there, so the robot steps back and looks standing until the end is in view again
  // (the stop before a step back carries it on a little), at most marker_sight_m back.
  if (state.end_unmarked && !state.end_looked_back &&
      state.stepped_back_m < params.marker_sight_m && state.marker == MarkerDirection::kNone &&
      !state.crossing && state.search_cycles == 0 && params.steps.step_back_m > 0.0f) {
    state.stepped_back_m += params.steps.step_back_m;
    Decision d;
    d.mode = Mode::kSearch;
    d.intent = Intent::kStepBack;
    return d;
  }
  // The line last led straight on: it ends (or breaks) just ahead of the camera's view, and
  // the feet have not got there yet. Walk on a little before searching.
  if (std::fabs(state.last_offset_m) < params.correction_offset_m &&
      state.blind_walked_m < params.blind_forward_m && state.search_cycles == 0) {
    state.blind_walked_m += params.steps.forward_step_m;
    Decision d;
    d.mode = Mode::kSearch;
    d.intent = Intent::kForward;
    return d;
  }
  // Turn toward where the line was last seen (or where the marker pointed); not there, back
  // the other way as far past where the search began (a bend taken too far, or a line that
  // straightens past the view, leaves it on the other side).
  bool first_left = state.last_offset_m >= 0.0f;
  if (state.marker == MarkerDirection::kLeft) first_left = true;
  if (state.marker == MarkerDirection::kRight) first_left = false;
  if (state.search_cycles == 0) {
    state.search_turned_rad = 0.0f;
    state.search_back = false;
  }
  const int sweep_cycles = kSearchSweeps * params.steps.search_cycles_max;
  bool left = first_left;
  if (by_heading) {
    // Each sweep ends where the gyro says it has turned the search angle, to within half a
    // turn motion (the nearest a turn can stop to it).
    const float reach = params.search_angle_rad - 0.5f * turn_step_rad(params.steps);
    const float toward = first_left ? state.search_turned_rad : -state.search_turned_rad;
    if (toward >= reach) state.search_back = true;
    if ((state.search_back && -toward >= reach) ||
        state.search_cycles >= kSearchTurnSlack * sweep_cycles) {
      return stopped(Mode::kLost);
    }
    if (state.search_back) left = !first_left;
  } else {
    if (state.search_cycles >= sweep_cycles) return stopped(Mode::kLost);
    if (state.search_cycles >= params.steps.search_cycles_max) left = !first_left;
  }
  ++state.search_cycles;
  Decision d;
  d.mode = Mode::kSearch;
  d.intent = left ? Intent::kTurnLeft : Intent::kTurnRight;
  return d;
}

}  // namespace

Status validate(const MotionSteps& steps) {
  if (const char* key = first_out_of_range(steps)) return report_error(Status::kOutOfRange, key);
  return Status::kOk;
}

Status validate(const DecisionParams& params) {
  if (const char* key = first_out_of_range(params)) return report_error(Status::kOutOfRange, key);
  if (!bands_ordered(params)) {
    return report_error(Status::kInvalidArgument, "DecisionParams: bands out of order");
  }
  return validate(params.steps);
}

Decision decide(const DecisionParams& params, MarathonState& state, const LineCue& line,
                const MarkerCue& marker, const TiltCue& tilt, bool finish_crossed,
                const HeadingCue& heading) {
  ++state.cycles;
  if (is_final(state.mode)) return stopped(state.mode);
  Decision d;
  if (finish_crossed) {
    d = stopped(Mode::kFinished);  // step 8
  } else if (std::fabs(tilt.roll_rad) > params.fall_tilt_rad ||
             std::fabs(tilt.pitch_rad) > params.fall_tilt_rad) {
    d = stopped(Mode::kFallen);
  } else {
    dead_reckon(state, heading);
    LineCue seen = line;
    seen.found = is_course_line(params, state, line);
    if (line.found && !seen.found) ++state.lines_refused;
    // A short piece of the line (its end close ahead, or the new line's start across a gap)
    // tells where the line is, not where it goes: it runs the way of travel, as a holding line
    // or a marker's corner turned by the gyro set it. The decision, the plan's goal and the
    // course a gap's crossing or corner keeps to then take that direction, not the piece's noise.
    const bool travel_trusted = state.travel_holds || (state.travel_by_marker && heading.valid);
    if (seen.found && !direction_holds(seen) && travel_trusted) {
      turn_line(seen, math::wrap_angle(state.travel_heading_rad - state.reckoned_heading_rad));
    }
    see_line(params, state, seen);
    // A marker seen before its gap (not the one being crossed, if it shows again).
    const bool marker_fresh =
        marker.found && marker.direction != MarkerDirection::kNone && !state.crossing;
    if (marker_fresh) {
      state.marker = marker.direction;
      state.marker_ahead_m = marker.distance_m;
      state.gap_turns = 0;
      state.end_unmarked = false;
    }
    // Taking the corner spends the line in view: the course turns there, and the line's end,
    // still in view as the robot turns, is not followed on.
    const bool corner_now = corner_due(params, state, seen);
    if (corner_now) state.line_streak = 0;
    d = seen.found && !corner_now ? follow_line(params, state, seen, marker_fresh)
                                  : without_line(params, state, heading.valid);
  }
  state.mode = d.mode;
  expect_motion(params.steps, state, d.intent);
  return d;
}

void note_motion(MarathonState& state, float dx_m, float dy_m, float dtheta_rad) {
  state.odometry.pending = true;
  state.odometry.dy_m = dy_m;
  state.odometry.dx_m = dx_m;
  state.odometry.dtheta_rad = dtheta_rad;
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
    case Intent::kStepBack: return "step_back";
    case Intent::kStop: return "stop";
  }
  return "unknown";
}

}  // namespace stride::decision
