// The marathon decision (docs/method.md §9, paper steps 1-8) on hand-made cues.
#include "stride/decision/marathon_decision.h"
#include "stride/math/se2.h"

#include <gtest/gtest.h>

#include <cmath>

#include "allocation_guard.h"
#include "core_errors.h"

namespace stride::decision {
namespace {

class MarathonDecisionTest : public test::CoreTest {
 protected:
  Decision step(const LineCue& line, const MarkerCue& marker = {}, const TiltCue& tilt = {},
                bool finish = false) {
    return decide(params_, state_, line, marker, tilt, finish);
  }
  // A decision without the line, with the gyro's heading.
  Decision step_with(const HeadingCue& heading) {
    return decide(params_, state_, LineCue{}, MarkerCue{}, TiltCue{}, false, heading);
  }
  static LineCue on_line(float offset_m, float heading_rad = 0.0f, float curve_rad = 0.0f) {
    LineCue cue;
    cue.found = true;
    cue.offset_m = offset_m;
    cue.heading_rad = heading_rad;
    cue.curve_rad = curve_rad;
    return cue;
  }
  // A line whose end shows in view `end_m` ahead, and a marker seen `distance_m` ahead.
  static LineCue ending_line(float offset_m, float heading_rad, float end_m) {
    LineCue cue = on_line(offset_m, heading_rad);
    cue.end_m = end_m;
    return cue;
  }
  static MarkerCue marker_at(MarkerDirection direction, float distance_m) {
    MarkerCue marker;
    marker.found = true;
    marker.direction = direction;
    marker.distance_m = distance_m;
    return marker;
  }
  DecisionParams params_;  // the shipped tuning (data/marathon.yaml equals these defaults)
  MarathonState state_;
};

TEST_F(MarathonDecisionTest, CentredOnAStraightLineWalksForwardAlongIt) {
  const Decision d = step(on_line(0.01f));
  EXPECT_EQ(d.mode, Mode::kFollow);
  EXPECT_EQ(d.intent, Intent::kForward);
  EXPECT_TRUE(d.plan);
  EXPECT_NEAR(d.goal_x_m, params_.lookahead_m, 1e-6f);
  EXPECT_NEAR(d.goal_y_m, 0.01f, 1e-6f);
  EXPECT_FALSE(d.warning);
}

TEST_F(MarathonDecisionTest, OffsetBeyondTheCorrectionBandStepsTowardTheLine) {
  EXPECT_EQ(step(on_line(0.12f)).intent, Intent::kSideLeft);
  EXPECT_EQ(step(on_line(-0.12f)).intent, Intent::kSideRight);
  EXPECT_EQ(state_.mode, Mode::kCorrect);
}

TEST_F(MarathonDecisionTest, MisalignedHeadingTurnsToTheLinesDirection) {
  EXPECT_EQ(step(on_line(0.0f, 0.4f)).intent, Intent::kTurnLeft);
  EXPECT_EQ(step(on_line(0.0f, -0.4f)).intent, Intent::kTurnRight);
}

TEST_F(MarathonDecisionTest, ABendingLineUsesTheCurveGaitAndAimsAlongTheArc) {
  const Decision d = step(on_line(0.0f, 0.05f, 0.5f));
  EXPECT_EQ(d.mode, Mode::kCurve);
  EXPECT_EQ(d.intent, Intent::kCurveLeft);
  EXPECT_NEAR(d.goal_theta_rad, 0.05f + 0.25f, 1e-6f);
  EXPECT_EQ(step(on_line(0.0f, 0.0f, -0.5f)).intent, Intent::kCurveRight);
}

// With the curvature measured, the goal is the point `lookahead` along the arc itself: on a
// 1 m circle bending left, from a robot on it facing along it, (sin L, 1 - cos L) facing L.
TEST_F(MarathonDecisionTest, AMeasuredCurvaturePutsTheGoalOnTheArcNotItsTangent) {
  LineCue arc = on_line(0.0f, 0.0f, 0.3f);
  arc.curvature_per_m = 1.0f;
  const float l = params_.lookahead_m;
  const Decision d = step(arc);
  EXPECT_EQ(d.intent, Intent::kCurveLeft);
  EXPECT_NEAR(d.goal_x_m, std::sin(l), 1e-5f);
  EXPECT_NEAR(d.goal_y_m, 1.0f - std::cos(l), 1e-5f);
  EXPECT_NEAR(d.goal_theta_rad, l, 1e-5f);
  // Beside the line and turned from it: the same arc point, seen from the robot.
  arc = on_line(0.1f, 0.2f, 0.3f);
  arc.curvature_per_m = -2.0f;  // bending right
  arc.curve_rad = -0.3f;
  const Decision r = step(arc);
  const float ax = std::sin(-2.0f * l) / -2.0f, ay = (1.0f - std::cos(-2.0f * l)) / -2.0f;
  EXPECT_NEAR(r.goal_x_m, std::cos(0.2f) * ax - std::sin(0.2f) * ay, 1e-5f);
  EXPECT_NEAR(r.goal_y_m, 0.1f + std::sin(0.2f) * ax + std::cos(0.2f) * ay, 1e-5f);
  EXPECT_NEAR(r.goal_theta_rad, 0.2f - 2.0f * l, 1e-5f);
}

// A bend too slight for the curve gait still bends the goal: far along the line (the long
// lookahead below) the tangent would miss the arc by k L^2 / 2.
TEST_F(MarathonDecisionTest, ASlightMeasuredBendStillPutsTheGoalOnTheArc) {
  LineCue slight = on_line(0.0f, 0.0f, 0.5f * params_.curve_threshold_rad);
  slight.curvature_per_m = 0.5f;
  const float l = params_.lookahead_m;
  const Decision d = step(slight);
  EXPECT_EQ(d.mode, Mode::kFollow);
  EXPECT_NEAR(d.goal_y_m, (1.0f - std::cos(0.5f * l)) / 0.5f, 1e-5f);
  EXPECT_GT(d.goal_y_m, 1e-3f) << "not on the tangent";
}

TEST_F(MarathonDecisionTest, ALineRunningOutOfViewIsAimedAtFartherAlong) {
  ASSERT_GT(params_.lookahead_open_m, params_.lookahead_m);
  LineCue open = on_line(0.0f);
  open.runs_out_of_view = true;
  EXPECT_NEAR(step(open).goal_x_m, params_.lookahead_open_m, 1e-6f);
  LineCue ending = on_line(0.0f);
  ending.end_m = 0.7f;
  EXPECT_NEAR(step(ending).goal_x_m, params_.lookahead_m, 1e-6f) << "its end is in view";
  state_ = MarathonState{};
  params_.lookahead_open_m = 0.0f;
  EXPECT_NEAR(step(open).goal_x_m, params_.lookahead_m, 1e-6f) << "0: the one lookahead";
}

// A line ending in view may be a gap's start: the robot closes in until a marker 0.10 m past
// the end would be `marker_sight_m` ahead, then goes on in goals no farther than that (short
// motions, each followed by a look) until the end is passed.
TEST_F(MarathonDecisionTest, ALineEndingInViewIsApproachedUntilItsMarkerWouldShow) {
  ASSERT_FLOAT_EQ(params_.lookahead_m, 0.5f);
  ASSERT_FLOAT_EQ(params_.marker_sight_m, 0.3f);
  ASSERT_FLOAT_EQ(params_.marker_past_corner_m, 0.1f);
  LineCue ending = on_line(0.0f);
  ending.end_m = 0.6f;
  EXPECT_NEAR(step(ending).goal_x_m, 0.6f + 0.10f - 0.3f, 1e-5f);
  ending.end_m = 0.45f;
  EXPECT_NEAR(step(ending).goal_x_m, 0.3f, 1e-5f) << "never nearer than the sight";
  ending.end_m = 0.05f;
  EXPECT_NEAR(step(ending).goal_x_m, 0.3f, 1e-5f)
      << "the sight point passed and no marker seen: still a short goal, not the lookahead";
  ending.end_m = 0.45f;
  MarkerCue marker;
  marker.found = true;
  marker.direction = MarkerDirection::kForward;
  marker.distance_m = 0.55f;
  EXPECT_NEAR(step(ending, marker).goal_x_m, 0.5f, 1e-6f) << "the marker is seen: on to it";
  state_ = MarathonState{};
  params_.marker_sight_m = 0.0f;
  EXPECT_NEAR(step(ending).goal_x_m, 0.5f, 1e-6f) << "0: no approach";
}

// The end seen is remembered: stepped back from it, the line seems to run on past the view's
// edge, but no long stride is taken until the robot has walked past where it ended.
TEST_F(MarathonDecisionTest, ALineEndOnceSeenHoldsTheGoalShortUntilWalkedPast) {
  LineCue ending = on_line(0.0f);
  ending.end_m = 0.45f;
  step(ending);
  note_motion(state_, -0.24f, 0.0f, 0.0f);
  LineCue open = on_line(0.0f);
  open.runs_out_of_view = true;
  EXPECT_NEAR(step(open).goal_x_m, 0.69f + 0.1f - 0.3f, 1e-5f) << "the end is 0.69 m ahead";
  note_motion(state_, 0.6f, 0.0f, 0.0f);
  EXPECT_NEAR(step(open).goal_x_m, 0.3f, 1e-5f)
      << "0.09 m to the end, no marker seen: a short goal, a look after it";
  note_motion(state_, 0.2f, 0.0f, 0.0f);
  EXPECT_NEAR(step(open).goal_x_m, 0.8f, 1e-5f) << "past the end";
}

TEST_F(MarathonDecisionTest, OnABendAHeadingErrorTheBendsWayIsLeftToTheCurveGait) {
  EXPECT_EQ(step(on_line(0.0f, 0.4f, 0.5f)).intent, Intent::kCurveLeft);
  EXPECT_EQ(step(on_line(0.0f, -0.6f, 0.5f)).intent, Intent::kTurnRight)
      << "a heading error against the bend, beyond the goal's heading, is still corrected";
  EXPECT_EQ(step(on_line(0.0f, -0.4f, 0.5f)).intent, Intent::kCurveLeft)
      << "the bend brings the line round to the robot's heading by the goal: no turn right";
}

TEST_F(MarathonDecisionTest, WarningAndViolationBandsAreReported) {
  EXPECT_FALSE(step(on_line(0.29f)).warning);
  const Decision warned = step(on_line(0.31f));
  EXPECT_TRUE(warned.warning);
  EXPECT_FALSE(warned.violation);
  EXPECT_TRUE(step(on_line(-0.51f)).violation);
}

TEST_F(MarathonDecisionTest, ALostLineIsSearchedWhereItLedNotOnlyWhereItPassed) {
  step(on_line(-0.01f, 0.4f, 0.3f));  // just right of the robot, but running off to the left
  EXPECT_EQ(step(LineCue{}).intent, Intent::kTurnLeft);
}

TEST_F(MarathonDecisionTest, ALineLostStraightAheadIsWalkedOnBeforeTheSearch) {
  step(on_line(0.0f));
  const int blind =
      static_cast<int>(std::ceil(params_.blind_forward_m / params_.steps.forward_step_m));
  for (int n = 0; n < blind; ++n) ASSERT_EQ(step(LineCue{}).intent, Intent::kForward) << n;
  EXPECT_EQ(step(LineCue{}).intent, Intent::kTurnLeft);
  EXPECT_EQ(state_.mode, Mode::kSearch);
}

TEST_F(MarathonDecisionTest, LostLineSearchesTowardWhereItWasThenTheOtherWayThenStops) {
  step(on_line(-0.08f));
  LineCue none;
  for (int n = 0; n < params_.steps.search_cycles_max; ++n) {
    const Decision d = step(none);
    ASSERT_EQ(d.mode, Mode::kSearch);
    ASSERT_EQ(d.intent, Intent::kTurnRight);
  }
  for (int n = 0; n < 2 * params_.steps.search_cycles_max; ++n) {
    const Decision d = step(none);
    ASSERT_EQ(d.mode, Mode::kSearch);
    ASSERT_EQ(d.intent, Intent::kTurnLeft) << "back past the start";
  }
  EXPECT_EQ(step(none).mode, Mode::kLost);
  EXPECT_EQ(step(on_line(0.0f)).intent, Intent::kStop) << "stopping is final";
}

// The chained HIT-2 library's backward (data/motions/hit2.yaml, measured).
constexpr float kStepBackM = 0.110f;

// A line's end walked up to in short motions and no marker seen by any look (the left gap of
// the hurocup lap, under one light, walking): the end went out of view below and the search on
// the spot at the corner could not reach the new line 1 m beyond the gap. The robot steps back
// once and looks again standing; the marker then seen starts the crossing.
TEST_F(MarathonDecisionTest, ALineEndPassedWithoutAMarkerIsSteppedBackFromOnce) {
  params_.steps.step_back_m = kStepBackM;
  step(on_line(0.0f));
  step(ending_line(0.0f, 0.0f, 0.43f));
  step(ending_line(0.0f, 0.0f, 0.27f));
  const Decision back = step(LineCue{});
  EXPECT_EQ(back.mode, Mode::kSearch);
  ASSERT_EQ(back.intent, Intent::kStepBack);
  ASSERT_EQ(step(LineCue{}).intent, Intent::kStepBack) << "the end is not in view yet";
  // The standing look sees the end again, and the marker just past it.
  const float end_m = 0.27f - params_.steps.forward_step_m + 2.0f * params_.steps.step_back_m;
  step(ending_line(0.0f, 0.0f, end_m),
       marker_at(MarkerDirection::kLeft, end_m + params_.marker_past_corner_m));
  EXPECT_EQ(state_.marker, MarkerDirection::kLeft);
  EXPECT_NE(step(LineCue{}).intent, Intent::kStepBack);
}

TEST_F(MarathonDecisionTest, ALineEndStillWithoutAMarkerAfterTheStepBackIsSearched) {
  params_.steps.step_back_m = kStepBackM;
  step(on_line(0.0f));
  step(ending_line(-0.08f, 0.0f, 0.3f));
  ASSERT_EQ(step(LineCue{}).intent, Intent::kStepBack);
  step(ending_line(-0.08f, 0.0f, 0.25f));  // no marker there either
  const Decision d = step(LineCue{});
  EXPECT_EQ(d.mode, Mode::kSearch);
  EXPECT_EQ(d.intent, Intent::kTurnRight) << "toward where the line was";
  // A line running on out of view, then another end: that one may be stepped back from.
  LineCue running_on = on_line(0.0f);
  running_on.runs_out_of_view = true;
  step(running_on);
  step(ending_line(0.0f, 0.0f, 0.3f));
  EXPECT_EQ(step(LineCue{}).intent, Intent::kStepBack);
}

TEST_F(MarathonDecisionTest, ALineEndNeverBackInViewIsSteppedBackFromNoFartherThanTheSight) {
  params_.steps.step_back_m = kStepBackM;
  step(on_line(0.0f));
  step(ending_line(-0.08f, 0.0f, 0.3f));
  const int steps = static_cast<int>(std::ceil(params_.marker_sight_m / kStepBackM));
  for (int n = 0; n < steps; ++n) ASSERT_EQ(step(LineCue{}).intent, Intent::kStepBack) << n;
  EXPECT_EQ(step(LineCue{}).intent, Intent::kTurnRight);
}

TEST_F(MarathonDecisionTest, WithoutAStepBackInTheLibraryALineEndIsSearchedAsBefore) {
  step(on_line(0.0f));
  step(ending_line(-0.08f, 0.0f, 0.3f));
  EXPECT_EQ(step(LineCue{}).intent, Intent::kTurnRight);
}

TEST_F(MarathonDecisionTest, AMarkerBeforeAGapMakesTheRobotCrossItThenFollowAgain) {
  MarkerCue marker;
  marker.found = true;
  marker.direction = MarkerDirection::kForward;
  step(on_line(0.0f), marker);
  for (int n = 0; n < 5; ++n) {  // five forward motions: some 1.9 m, about a gap's 2 m
    const Decision d = step(LineCue{});
    ASSERT_EQ(d.mode, Mode::kCrossGap);
    ASSERT_EQ(d.intent, Intent::kForward);
  }
  EXPECT_EQ(step(on_line(-0.02f, -0.3f)).mode, Mode::kCorrect);
  EXPECT_EQ(state_.marker, MarkerDirection::kForward) << "one glimpse does not end a crossing";
  step(on_line(-0.02f, -0.1f));
  step(on_line(-0.02f, 0.0f));
  EXPECT_EQ(state_.marker, MarkerDirection::kNone) << "the marker is spent once the line is back";
  EXPECT_FALSE(state_.crossing);
  EXPECT_EQ(step(LineCue{}).mode, Mode::kSearch) << "a later gap without a marker is a search";
}

TEST_F(MarathonDecisionTest, AGlimpseOfTheNewLineThatVanishesAgainKeepsTheCrossingGoing) {
  MarkerCue marker;
  marker.found = true;
  marker.direction = MarkerDirection::kForward;
  step(on_line(0.0f), marker);
  for (int n = 0; n < 3; ++n) ASSERT_EQ(step(LineCue{}).mode, Mode::kCrossGap);
  step(on_line(0.0f, 0.05f));  // its tip at the top of the view
  const Decision d = step(LineCue{});
  EXPECT_EQ(d.mode, Mode::kCrossGap);
  EXPECT_EQ(d.intent, Intent::kForward);
}

TEST_F(MarathonDecisionTest, ALeftMarkerIsWalkedToThenTurnedAtThenCrossed) {
  MarkerCue marker;
  marker.found = true;
  marker.direction = MarkerDirection::kLeft;
  // The corner is marker_past_corner_m before the marker.
  marker.distance_m = 3.6f * params_.steps.forward_step_m + params_.marker_past_corner_m;
  step(on_line(0.0f), marker);
  // Forward while the corner is more than half a step ahead: 3.6 -> 2.6 -> 1.6 -> 0.6 steps.
  for (int n = 0; n < 3; ++n) ASSERT_EQ(step(LineCue{}).intent, Intent::kForward) << n;
  for (int n = 0; n < params_.steps.gap_turn_cycles; ++n) {
    ASSERT_EQ(step(LineCue{}).intent, Intent::kTurnLeft) << n;
  }
  // On across the gap: six forward motions in all, some 2.2 m (under gap_max_m).
  for (int n = 0; n < 3; ++n) ASSERT_EQ(step(LineCue{}).intent, Intent::kForward) << n;
  EXPECT_EQ(state_.mode, Mode::kCrossGap);
  EXPECT_TRUE(state_.gap_turned);
}

// The line's end in view 0.18 m ahead, its left marker 0.26 m: the corner lies under half a
// forward motion ahead, so it is taken now. Following the line's end toward a goal at the
// lookahead, a 0.46 m curve walked 0.3-0.4 m past the corner before the crossing turned, and
// the robot walked on beside the new line out of the camera's view.
TEST_F(MarathonDecisionTest, ALineEndingAtACornerWithinHalfAMotionTakesTheCornerNow) {
  params_.steps.forward_step_m = 0.47f;
  for (int n = 0; n < params_.line_streak_min; ++n) step(on_line(0.0f));  // followed a while
  LineCue end = ending_line(-0.02f, -0.16f, 0.18f);
  MarkerCue marker = marker_at(MarkerDirection::kLeft, 0.26f);
  const Decision d = step(end, marker);
  EXPECT_EQ(d.mode, Mode::kCrossGap);
  EXPECT_EQ(d.intent, Intent::kTurnLeft);
  EXPECT_TRUE(state_.gap_turned);
  // The new course starts at the corner 0.16 m ahead: it passes 0.16 m to the right once turned.
  EXPECT_NEAR(state_.course_heading_rad, -0.16f + 0.5f * math::kPi, 1e-4f);
  EXPECT_NEAR(state_.course_offset_m, -0.16f, 0.01f);
  // One turn on, the old line's end is still in view, 20 deg farther right: it is not
  // followed on past the corner, and the turn goes on.
  note_motion(state_, 0.0f, 0.0f, 0.35f);
  end.heading_rad = -0.16f - 0.35f;
  end.end_m = 0.15f;
  marker.distance_m = 0.23f;
  const Decision next = step(end, marker);
  EXPECT_EQ(next.mode, Mode::kCrossGap);
  EXPECT_EQ(next.intent, Intent::kTurnLeft);
  EXPECT_TRUE(state_.crossing);
  EXPECT_EQ(state_.marker, MarkerDirection::kLeft);
  // Two turns on, the old line's end, fitted as a stub near the course's direction: it ends in
  // view, so it is not the new line either, and the course is not taken from it.
  note_motion(state_, 0.0f, 0.0f, 0.35f);
  const float course_rad = state_.course_heading_rad - 0.35f;  // once turned
  const Decision stub = step(ending_line(0.1f, course_rad - 0.6f, 0.11f));
  EXPECT_EQ(stub.mode, Mode::kCrossGap);
  EXPECT_NEAR(state_.course_heading_rad, course_rad, 1e-6f);
}

// The same corner, its line's end a few centimetres of tape that read 11 deg off: after a line
// that ran out of view, the corner's new course is a quarter turn from the direction of travel,
// not from the piece.
TEST_F(MarathonDecisionTest, ACornersCourseTurnsFromTheDirectionOfTravelNotTheEndsPiece) {
  params_.steps.forward_step_m = 0.47f;
  LineCue whole = on_line(0.0f, -0.05f);
  whole.runs_out_of_view = true;
  for (int n = 0; n < params_.line_streak_min; ++n) step(whole);
  note_motion(state_, 0.0f, 0.0f, 0.0f);
  const Decision d =
      step(ending_line(-0.02f, 0.14f, 0.12f), marker_at(MarkerDirection::kLeft, 0.2f));
  EXPECT_EQ(d.intent, Intent::kTurnLeft);
  EXPECT_TRUE(state_.gap_turned);
  EXPECT_NEAR(state_.course_heading_rad, -0.05f + 0.5f * math::kPi, 1e-4f);
}

// Farther off, the line is followed to its corner, not past it.
TEST_F(MarathonDecisionTest, ALineEndingAtACornerIsFollowedNoFartherThanTheCorner) {
  params_.steps.forward_step_m = 0.47f;
  step(on_line(0.0f));
  const LineCue end = ending_line(0.0f, 0.0f, 0.29f);
  MarkerCue marker = marker_at(MarkerDirection::kRight, 0.37f);
  const Decision d = step(end, marker);
  EXPECT_NE(d.mode, Mode::kCrossGap);
  EXPECT_TRUE(d.plan);
  EXPECT_NEAR(d.goal_x_m, 0.27f, 1e-4f);
  // A forward marker's gap runs straight on: its goal stays at the lookahead.
  MarathonState forward;
  marker.direction = MarkerDirection::kForward;
  const Decision on = decide(params_, forward, end, marker, TiltCue{}, false);
  EXPECT_NEAR(on.goal_x_m, params_.lookahead_m, 1e-4f);
}

TEST_F(MarathonDecisionTest, ARightMarkerTurnsRightAtTheCornerTheControllerReports) {
  MarkerCue marker;
  marker.found = true;
  marker.direction = MarkerDirection::kRight;
  marker.distance_m = 0.50f;
  step(on_line(0.0f), marker);
  note_motion(state_, 0.30f, 0.0f, 0.0f);  // the planner chose a 0.3 m forward motion
  // The corner is now 0.1 m ahead: under half of a 0.3 m motion, so it turns here.
  params_.steps.forward_step_m = 0.30f;
  int turns = 0;
  for (int n = 0; n < 20; ++n) {
    const Decision d = step(LineCue{});
    ASSERT_EQ(d.mode, Mode::kCrossGap);
    if (d.intent == Intent::kForward) break;
    ASSERT_EQ(d.intent, Intent::kTurnRight) << n;
    note_motion(state_, 0.0f, 0.0f, -0.5f * math::kPi / 5.0f);  // 18 deg a turn
    ++turns;
  }
  EXPECT_EQ(turns, 5);  // 5 x 18 = 90 deg
  EXPECT_NEAR(state_.course_heading_rad, 0.0f, params_.heading_tolerance_rad);
}

TEST_F(MarathonDecisionTest, TheCrossingKeepsToTheLastDirectionOfTheLine) {
  MarkerCue marker;
  marker.found = true;
  marker.direction = MarkerDirection::kForward;
  step(on_line(0.0f, 0.4f), marker);      // the line ran off 23 deg to the left
  note_motion(state_, 0.3f, 0.0f, 0.0f);  // and the planner walked on (its end in view)
  EXPECT_EQ(step(LineCue{}).intent, Intent::kTurnLeft);
  // The course now passes sin(0.4) x 0.3 m to the left.
  EXPECT_NEAR(state_.course_offset_m, std::sin(0.4f) * 0.3f, 1e-5f);
  note_motion(state_, 0.0f, 0.0f, 0.35f);
  EXPECT_EQ(step(LineCue{}).intent, Intent::kForward);
  EXPECT_NEAR(state_.course_heading_rad, 0.05f, 1e-5f);
}

// The line's end close ahead is a short piece whose direction is noise (here 17 deg off): past a
// forward marker the crossing keeps the direction the line ran while it ran on out of view.
TEST_F(MarathonDecisionTest, AForwardCrossingKeepsTheDirectionOfTravelNotTheEndsPiece) {
  LineCue whole = on_line(0.0f);
  whole.runs_out_of_view = true;
  for (int n = 0; n < params_.line_streak_min + 1; ++n) step(whole);
  // The planner walks on straight, whatever correction the decision asked for.
  step(ending_line(0.0f, 0.3f, 0.35f), marker_at(MarkerDirection::kForward, 0.45f));
  note_motion(state_, 0.2f, 0.0f, 0.0f);
  step(ending_line(0.0f, 0.3f, 0.15f));
  note_motion(state_, 0.2f, 0.0f, 0.0f);
  const Decision d = step(LineCue{});
  EXPECT_EQ(d.mode, Mode::kCrossGap);
  EXPECT_EQ(d.intent, Intent::kForward);
  EXPECT_NEAR(state_.course_heading_rad, 0.0f, 0.02f);
}

TEST_F(MarathonDecisionTest, TurnsAreReckonedAtTheirLibraryAngleWhateverTheLineShows) {
  // Each reported 20 deg turn moves the straight line in view by only 16 deg; once the line is
  // out of view, the next turn still counts its 20 deg.
  const float nominal = 20.0f * math::kPi / 180.0f, real = 16.0f * math::kPi / 180.0f;
  float heading = 0.5f;
  step(on_line(0.0f, heading));
  for (int n = 0; n < 4; ++n) {
    note_motion(state_, 0.0f, 0.0f, nominal);
    heading -= real;
    step(on_line(0.0f, heading));
  }
  note_motion(state_, 0.0f, 0.0f, nominal);
  step(LineCue{});
  EXPECT_NEAR(state_.course_heading_rad, heading - nominal, 1e-5f);
}

// A right-marker corner where each turn motion turns only 12 deg though the library says 18.
// Returns the turns made before the crossing walks on; `gyro`: the decision gets the heading.
int right_corner_turns(DecisionParams params, MarathonState& state, bool gyro, float& turned) {
  const float nominal = -0.5f * math::kPi / 5.0f, real = -12.0f * math::kPi / 180.0f;
  MarkerCue marker;
  marker.found = true;
  marker.direction = MarkerDirection::kRight;
  HeadingCue heading;
  heading.valid = gyro;
  heading.heading_rad = 1.0f;  // any origin
  LineCue line;
  line.found = true;
  (void)decide(params, state, line, marker, TiltCue{}, false, heading);
  note_motion(state, 0.0f, 0.0f, 0.0f);  // at the corner already
  turned = 0.0f;
  int turns = 0;
  for (int n = 0; n < 20; ++n) {
    const Decision d = decide(params, state, LineCue{}, MarkerCue{}, TiltCue{}, false, heading);
    if (d.mode != Mode::kCrossGap || d.intent == Intent::kForward) break;
    if (d.intent != Intent::kTurnRight) return -1;
    note_motion(state, 0.0f, 0.0f, nominal);
    heading.heading_rad = math::wrap_angle(heading.heading_rad + real);
    turned += real;
    ++turns;
  }
  return turns;
}

TEST_F(MarathonDecisionTest, WithAGyroTheGapTurnGoesOnUntilTheHeadingSaysItIsDone) {
  float turned = 0.0f;
  MarathonState blind;
  EXPECT_EQ(right_corner_turns(params_, blind, false, turned), 5) << "the library's count";
  EXPECT_NEAR(turned, -60.0f * math::kPi / 180.0f, 1e-4f) << "30 deg short of the corner";
  MarathonState with_gyro;
  EXPECT_EQ(right_corner_turns(params_, with_gyro, true, turned), 7);
  // 7 x 12 = 84 deg: within the heading tolerance of the quarter turn.
  EXPECT_NEAR(turned, -0.5f * math::kPi, params_.heading_tolerance_rad);
  EXPECT_NEAR(with_gyro.course_heading_rad, -0.5f * math::kPi - turned, 1e-4f);
}

TEST_F(MarathonDecisionTest, WithAGyroAGapTurnEndsWithinHalfATurnNotTurningBackAndForth) {
  // Each turn motion turns 20.4 deg by the gyro (the library says 20), and the line ran 2.1 deg
  // to the left: five left turns leave the course 9.9 deg to the right, past the heading
  // tolerance but within half a turn, and a sixth turn (right) would leave it 10.5 deg left.
  const float deg = math::kPi / 180.0f, measured = 20.4f * deg;
  MarkerCue marker;
  marker.found = true;
  marker.direction = MarkerDirection::kLeft;
  marker.distance_m = params_.marker_past_corner_m;  // at the corner already
  HeadingCue heading;
  heading.valid = true;
  (void)decide(params_, state_, on_line(0.0f, 2.1f * deg), marker, TiltCue{}, false, heading);
  note_motion(state_, 0.0f, 0.0f, 0.0f);
  int left_turns = 0, right_turns = 0;
  for (int n = 0; n < 20; ++n) {
    const Decision d = decide(params_, state_, LineCue{}, MarkerCue{}, TiltCue{}, false, heading);
    ASSERT_EQ(d.mode, Mode::kCrossGap);
    if (d.intent == Intent::kForward) break;
    const float sign = d.intent == Intent::kTurnLeft ? 1.0f : -1.0f;
    ++(sign > 0.0f ? left_turns : right_turns);
    note_motion(state_, 0.0f, 0.0f, sign * 20.0f * deg);
    heading.heading_rad = math::wrap_angle(heading.heading_rad + sign * measured);
  }
  EXPECT_EQ(left_turns, 5);
  EXPECT_EQ(right_turns, 0);
  EXPECT_NEAR(state_.course_heading_rad, -9.9f * deg, 1e-4f);
}

TEST_F(MarathonDecisionTest, AGapTurnIsNotUndoneByATurnStraightBack) {
  // Four left turns of 20.4 deg by the gyro leave the course 10.4 deg to the left of a line
  // that ran 2 deg left, past half a turn; the fifth turns 21 deg and leaves it 10.6 deg right,
  // past half of that turn too. A turn back would land where the fifth began, which needed it:
  // the robot walks on instead, and turns again after that step if it must.
  const float deg = math::kPi / 180.0f;
  MarkerCue marker;
  marker.found = true;
  marker.direction = MarkerDirection::kLeft;
  marker.distance_m = params_.marker_past_corner_m;
  HeadingCue heading;
  heading.valid = true;
  (void)decide(params_, state_, on_line(0.0f, 2.0f * deg), marker, TiltCue{}, false, heading);
  note_motion(state_, 0.0f, 0.0f, 0.0f);
  for (int n = 0; n < 5; ++n) {
    ASSERT_EQ(step_with(heading).intent, Intent::kTurnLeft) << n;
    note_motion(state_, 0.0f, 0.0f, 20.0f * deg);
    heading.heading_rad += (n < 4 ? 20.4f : 21.0f) * deg;
  }
  EXPECT_EQ(step_with(heading).intent, Intent::kForward);
  EXPECT_NEAR(state_.course_heading_rad, -10.6f * deg, 1e-4f);
  // One forward step on, the course lies farther right still (12.7 deg, with the pursuit): a
  // turn right is no longer one straight back.
  EXPECT_EQ(step_with(heading).intent, Intent::kTurnRight);
}

TEST_F(MarathonDecisionTest, WithAGyroTheSearchSweepsItsAngleNotItsCount) {
  // Each search turn turns only 10 deg (the library says 18): 75 deg takes 7 of them, less
  // half a turn's 9 deg: 7 x 10 = 70 >= 66.
  const float real = 10.0f * math::kPi / 180.0f;
  HeadingCue heading;
  heading.valid = true;
  LineCue line = on_line(0.08f);  // the line was to the left
  (void)decide(params_, state_, line, MarkerCue{}, TiltCue{}, false, heading);
  int left = 0, right = 0;
  Decision d;
  for (int n = 0; n < 100; ++n) {
    d = decide(params_, state_, LineCue{}, MarkerCue{}, TiltCue{}, false, heading);
    if (d.mode != Mode::kSearch) break;
    if (d.intent == Intent::kTurnLeft) {
      ASSERT_EQ(right, 0) << "left first, then right";
      ++left;
      heading.heading_rad += real;
    } else {
      ASSERT_EQ(d.intent, Intent::kTurnRight);
      ++right;
      heading.heading_rad -= real;
    }
  }
  EXPECT_EQ(d.mode, Mode::kLost);
  EXPECT_EQ(left, 7);
  EXPECT_EQ(right, 14) << "back past the start as far";
}

TEST_F(MarathonDecisionTest, WithAGyroTurnsThatDoNotTurnStillEndTheSearch) {
  HeadingCue heading;
  heading.valid = true;
  (void)decide(params_, state_, on_line(0.08f), MarkerCue{}, TiltCue{}, false, heading);
  int turns = 0;
  while (decide(params_, state_, LineCue{}, MarkerCue{}, TiltCue{}, false, heading).mode ==
             Mode::kSearch &&
         turns < 1000) {
    ++turns;
  }
  EXPECT_EQ(state_.mode, Mode::kLost);
  EXPECT_EQ(turns, 2 * 3 * params_.steps.search_cycles_max);
}

TEST_F(MarathonDecisionTest, TheOldLineBackInViewPastTheCornerIsNotFollowed) {
  MarkerCue marker;
  marker.found = true;
  marker.direction = MarkerDirection::kLeft;
  step(on_line(0.0f), marker);
  ASSERT_EQ(step(LineCue{}).intent, Intent::kTurnLeft);  // at the corner already
  // Turned a quarter turn over the gap turns (18 deg): the line it came along now runs 18 deg
  // to its right; the course, 72 deg left.
  const Decision d = step(on_line(0.0f, -0.26f));
  EXPECT_EQ(d.mode, Mode::kCrossGap);
  EXPECT_EQ(d.intent, Intent::kTurnLeft);
  // A stub of it at the view's edge, in the course's direction but bent as no course bends.
  EXPECT_EQ(step(on_line(0.0f, 1.2f, -1.0f)).mode, Mode::kCrossGap);
  // The new line, near where the dead reckoning puts the course, is taken.
  EXPECT_NE(step(on_line(0.0f, 1.2f)).mode, Mode::kCrossGap);
}

TEST_F(MarathonDecisionTest, AMarkerSeenAgainWhileCrossingDoesNotRestartTheCrossing) {
  MarkerCue marker;
  marker.found = true;
  marker.direction = MarkerDirection::kLeft;
  step(on_line(0.0f), marker);
  step(LineCue{});  // turns at the corner
  ASSERT_TRUE(state_.gap_turned);
  marker.direction = MarkerDirection::kRight;
  marker.distance_m = 0.3f;
  step(LineCue{}, marker);
  EXPECT_EQ(state_.marker, MarkerDirection::kLeft);
  EXPECT_TRUE(state_.gap_turned);
}

TEST_F(MarathonDecisionTest, AGapLongerThanTheBoundTurnsIntoASearchTowardTheMarker) {
  MarkerCue marker;
  marker.found = true;
  marker.direction = MarkerDirection::kForward;
  params_.gap_max_m = 100.0f;  // the bound on cycles comes first
  step(on_line(-0.08f), marker);
  for (int n = 0; n < params_.gap_cycles_max; ++n) ASSERT_EQ(step(LineCue{}).mode, Mode::kCrossGap);
  const Decision d = step(LineCue{});
  EXPECT_EQ(d.mode, Mode::kSearch);
  EXPECT_EQ(d.intent, Intent::kTurnRight) << "a forward marker leaves the side to the last offset";
}

TEST_F(MarathonDecisionTest, ACrossingThatWalksFartherThanAGapCanBeSearchesTheMarkersSide) {
  MarkerCue marker;
  marker.found = true;
  marker.direction = MarkerDirection::kLeft;
  step(on_line(0.0f), marker);
  int forwards = 0;
  Decision d;
  for (int n = 0; n < 40; ++n) {
    d = step(LineCue{});
    if (d.mode != Mode::kCrossGap) break;
    if (d.intent == Intent::kForward) {
      note_motion(state_, 0.3f, 0.0f, 0.0f);
      ++forwards;
    }
  }
  EXPECT_EQ(d.mode, Mode::kSearch);
  EXPECT_EQ(d.intent, Intent::kTurnLeft);
  EXPECT_EQ(forwards, static_cast<int>(std::ceil(params_.gap_max_m / 0.3f)));
}

// The right-turn gap of the laws, with a gyro: the crossing turns right at the corner, walks
// past where the new line should be and searches toward the marker's side. The line the robot
// came along (east to the corner) comes into view pointing west, a quarter turn off the course
// (south): refused, and the search turns on; the new line, pointing south, is taken.
TEST_F(MarathonDecisionTest, AfterARightGapTheLineItCameAlongIsRefusedAndTheNewOneTaken) {
  const float turn_rad = -0.5f * math::kPi / static_cast<float>(params_.steps.gap_turn_cycles);
  HeadingCue heading;
  heading.valid = true;
  const auto turned = [&](float dtheta_rad) {
    note_motion(state_, 0.0f, 0.0f, dtheta_rad);
    heading.heading_rad = math::wrap_angle(heading.heading_rad + dtheta_rad);
  };
  MarkerCue marker;
  marker.found = true;
  marker.direction = MarkerDirection::kRight;
  marker.distance_m = params_.marker_past_corner_m;  // the corner at the feet
  for (int n = 0; n < params_.line_streak_min; ++n) {
    (void)decide(params_, state_, on_line(0.0f), marker, TiltCue{}, false, heading);
  }
  ASSERT_TRUE(state_.travel_known);
  Decision d;
  for (int n = 0; n < 40; ++n) {
    d = decide(params_, state_, LineCue{}, MarkerCue{}, TiltCue{}, false, heading);
    if (d.mode != Mode::kCrossGap) break;
    if (d.intent == Intent::kTurnRight) turned(turn_rad);
    if (d.intent == Intent::kTurnLeft) turned(-turn_rad);
    if (d.intent == Intent::kForward) note_motion(state_, 0.3f, 0.0f, 0.0f);
  }
  ASSERT_EQ(d.mode, Mode::kSearch);
  ASSERT_EQ(d.intent, Intent::kTurnRight);
  turned(turn_rad);
  ASSERT_LT(heading.heading_rad, -0.5f * math::kPi) << "turned past the course";
  const float west_rad = math::wrap_angle(math::kPi - heading.heading_rad);
  d = decide(params_, state_, on_line(0.1f, west_rad), MarkerCue{}, TiltCue{}, false, heading);
  EXPECT_EQ(d.mode, Mode::kSearch);
  EXPECT_EQ(d.intent, Intent::kTurnRight) << "the search goes on";
  EXPECT_EQ(state_.lines_refused, 1u);
  turned(turn_rad);
  const float south_rad = math::wrap_angle(-0.5f * math::kPi - heading.heading_rad);
  d = decide(params_, state_, on_line(-0.1f, south_rad), MarkerCue{}, TiltCue{}, false, heading);
  EXPECT_EQ(d.mode, Mode::kCorrect);
  EXPECT_EQ(d.intent, Intent::kTurnLeft) << "to the new line";
  EXPECT_EQ(state_.lines_refused, 1u);
}

// Across a right gap, the new line's start comes into view at the view's far edge: a short
// piece whose direction is noise (here 14 deg right of the course). It runs the corner's course,
// turned about where it was seen; followed as measured, the robot would turn away from the line
// and the crossing would keep to the piece's course, not the gap's.
TEST_F(MarathonDecisionTest, AShortPieceOfTheNewLineAcrossAGapRunsTheCornersCourse) {
  const float turn_rad = -0.5f * math::kPi / static_cast<float>(params_.steps.gap_turn_cycles);
  HeadingCue heading;
  heading.valid = true;
  MarkerCue marker = marker_at(MarkerDirection::kRight, params_.marker_past_corner_m);
  for (int n = 0; n < params_.line_streak_min; ++n) {
    (void)decide(params_, state_, on_line(0.0f), marker, TiltCue{}, false, heading);
  }
  Decision d;
  for (int n = 0; n < 10; ++n) {
    d = decide(params_, state_, LineCue{}, MarkerCue{}, TiltCue{}, false, heading);
    if (d.intent != Intent::kTurnRight) break;
    note_motion(state_, 0.0f, 0.0f, turn_rad);
    heading.heading_rad += turn_rad;
  }
  ASSERT_EQ(d.mode, Mode::kCrossGap);
  ASSERT_EQ(d.intent, Intent::kForward) << "turned at the corner";
  note_motion(state_, 0.3f, 0.0f, 0.0f);
  const float course_rad = state_.course_heading_rad;
  LineCue start = on_line(0.205f, -0.244f);
  start.runs_out_of_view = true;
  start.near_m = 0.46f;
  start.short_piece = true;
  MarathonState measured = state_;
  LineCue long_line = start;
  long_line.short_piece = false;
  EXPECT_EQ(decide(params_, measured, long_line, MarkerCue{}, TiltCue{}, false, heading).intent,
            Intent::kTurnRight)
      << "a line long in view is followed as measured";
  d = decide(params_, state_, start, MarkerCue{}, TiltCue{}, false, heading);
  EXPECT_NE(d.intent, Intent::kTurnRight);
  EXPECT_NEAR(state_.course_heading_rad, course_rad, 1e-4f);
  const float seen_y_m = 0.205f + 0.46f * std::tan(-0.244f);
  EXPECT_NEAR(state_.course_offset_m, seen_y_m - 0.46f * std::tan(course_rad), 1e-4f);
}

// Lost, and spun right round (the gyro says so): the line it came along is straight ahead,
// pointing back. It is refused until the robot faces the course again.
TEST_F(MarathonDecisionTest, ALinePointingBackIsRefusedUntilTheRobotFacesTheCourse) {
  HeadingCue heading;
  heading.valid = true;
  for (int n = 0; n < params_.line_streak_min; ++n) {
    (void)decide(params_, state_, on_line(0.08f), MarkerCue{}, TiltCue{}, false, heading);
  }
  ASSERT_EQ(decide(params_, state_, LineCue{}, MarkerCue{}, TiltCue{}, false, heading).mode,
            Mode::kSearch);
  heading.heading_rad = math::kPi - 0.1f;
  for (int n = 0; n < 3; ++n) {
    const Decision d =
        decide(params_, state_, on_line(0.0f, 0.05f), MarkerCue{}, TiltCue{}, false, heading);
    ASSERT_EQ(d.mode, Mode::kSearch) << n;
    ASSERT_NE(d.intent, Intent::kStop) << n;
  }
  EXPECT_EQ(state_.lines_refused, 3u);
  heading.heading_rad = 0.2f;
  EXPECT_EQ(
      decide(params_, state_, on_line(0.0f, -0.2f), MarkerCue{}, TiltCue{}, false, heading).mode,
      Mode::kCorrect);
  EXPECT_EQ(state_.lines_refused, 3u);
}

// Without a gyro the direction of travel is reckoned from the motions' turns. A line found
// after a plain loss is taken within a quarter turn of it (a bend), not beyond.
TEST_F(MarathonDecisionTest, ALineFoundAfterAPlainLossIsTakenWithinAQuarterTurn) {
  const auto walked = [this](const LineCue& line) {
    const Decision d = step(line);
    note_motion(state_, 0.3f, 0.0f, 0.0f);  // the controller walked straight on
    return d;
  };
  for (int n = 0; n < params_.line_streak_min; ++n) walked(on_line(0.0f));
  ASSERT_EQ(walked(LineCue{}).intent, Intent::kForward);  // on blind
  const float tolerance = 0.5f * math::kPi;
  EXPECT_EQ(walked(on_line(0.0f, tolerance + 0.1f)).mode, Mode::kSearch);
  EXPECT_EQ(state_.lines_refused, 1u);
  EXPECT_EQ(walked(on_line(0.0f, tolerance - 0.1f)).intent, Intent::kTurnLeft);
  EXPECT_EQ(state_.lines_refused, 1u);
  // Followed again, the line is the course however it turns: the bend is the course's.
  for (int n = 1; n < params_.line_streak_min; ++n) walked(on_line(0.0f, tolerance - 0.1f));
  EXPECT_EQ(walked(on_line(0.0f, 2.0f * tolerance)).mode, Mode::kCorrect);
  EXPECT_EQ(state_.lines_refused, 1u);
}

// On a 1 m circle the course turns as the robot walks: lost and walked on 1.7 m without
// turning, the robot turns on the spot a quarter turn and finds the circle 0.3 rad further left,
// 1.87 rad from where it ran when last followed but 0.17 rad from where it runs now.
TEST_F(MarathonDecisionTest, TheDirectionOfTravelTurnsWithTheBendWhileTheLineIsLost) {
  HeadingCue heading;
  heading.valid = true;
  LineCue circle = on_line(0.0f, 0.0f, 0.3f);
  circle.curvature_per_m = 1.0f;
  for (int n = 0; n < params_.line_streak_min; ++n) {
    (void)decide(params_, state_, circle, MarkerCue{}, TiltCue{}, false, heading);
    note_motion(state_, 0.0f, 0.0f, 0.0f);
  }
  note_motion(state_, 1.7f, 0.0f, 0.0f);
  ASSERT_EQ(decide(params_, state_, LineCue{}, MarkerCue{}, TiltCue{}, false, heading).mode,
            Mode::kSearch);
  note_motion(state_, 0.0f, 0.0f, 0.5f * math::kPi);
  heading.heading_rad = 0.5f * math::kPi;
  LineCue found = on_line(0.1f, 0.3f);
  found.curvature_per_m = 1.0f;
  EXPECT_NE(decide(params_, state_, found, MarkerCue{}, TiltCue{}, false, heading).mode,
            Mode::kSearch);
  EXPECT_EQ(state_.lines_refused, 0u);
}

TEST_F(MarathonDecisionTest, AGapIsCountedCrossedOnceItsNewLineIsFollowed) {
  MarkerCue marker;
  marker.found = true;
  marker.direction = MarkerDirection::kForward;
  for (int n = 0; n < params_.line_streak_min; ++n) step(on_line(0.0f), marker);
  for (int n = 0; n < 4; ++n) ASSERT_EQ(step(LineCue{}).mode, Mode::kCrossGap);
  for (int n = 0; n + 1 < params_.line_streak_min; ++n) step(on_line(0.02f, 0.1f));
  EXPECT_EQ(state_.gaps_crossed, 0u) << "not yet followed";
  step(on_line(0.02f, 0.1f));
  EXPECT_EQ(state_.gaps_crossed, 1u);
  EXPECT_EQ(state_.lines_refused, 0u);
}

TEST_F(MarathonDecisionTest, ATiltBeyondTheThresholdIsAFallAndFinal) {
  TiltCue tilt;
  tilt.pitch_rad = 0.9f;
  EXPECT_EQ(step(on_line(0.0f), {}, tilt).mode, Mode::kFallen);
  EXPECT_EQ(step(on_line(0.0f)).mode, Mode::kFallen);
  tilt.pitch_rad = 0.0f;
  tilt.roll_rad = -0.8f;
  MarathonState fresh;
  EXPECT_EQ(decide(params_, fresh, on_line(0.0f), {}, tilt, false).mode, Mode::kFallen);
}

TEST_F(MarathonDecisionTest, CrossingTheFinishStops) {
  const Decision d = step(on_line(0.0f), {}, {}, true);
  EXPECT_EQ(d.mode, Mode::kFinished);
  EXPECT_EQ(d.intent, Intent::kStop);
  EXPECT_FALSE(d.plan);
}

TEST_F(MarathonDecisionTest, ContradictoryBandsAreRejected) {
  EXPECT_EQ(validate(params_), Status::kOk);
  DecisionParams bad = params_;
  bad.warning_offset_m = 0.6f;  // beyond the violation band
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(validate(bad), Status::kInvalidArgument);
}

TEST_F(MarathonDecisionTest, ADecisionCycleDoesNotAllocate) {
  STRIDE_EXPECT_NO_ALLOCATION(step(on_line(0.2f, 0.1f, 0.3f)));
  STRIDE_EXPECT_NO_ALLOCATION(step(LineCue{}));
  STRIDE_EXPECT_NO_ALLOCATION(note_motion(state_, 0.3f, 0.0f, 0.1f));
}

TEST(AllocationGuard, SeesAnAllocation) {
  const test::AllocationScope scope;
  auto* p = new int(3);
  EXPECT_GE(scope.allocations(), 1u);
  delete p;
}

TEST(MarathonDecisionNames, AreStable) {
  EXPECT_STREQ(to_string(Mode::kCrossGap), "cross_gap");
  EXPECT_STREQ(to_string(Intent::kSideLeft), "left");
}

}  // namespace
}  // namespace stride::decision
