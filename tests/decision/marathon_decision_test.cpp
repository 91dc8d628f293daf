// The marathon decision (method.md §9, paper steps 1-8) on hand-made cues.
#include "stride/decision/marathon_decision.h"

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
  static LineCue on_line(float offset_m, float heading_rad = 0.0f, float curve_rad = 0.0f) {
    LineCue cue;
    cue.found = true;
    cue.offset_m = offset_m;
    cue.heading_rad = heading_rad;
    cue.curve_rad = curve_rad;
    return cue;
  }
  MarathonParams params_;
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

TEST_F(MarathonDecisionTest, OnABendAHeadingErrorTheBendsWayIsLeftToTheCurveGait) {
  EXPECT_EQ(step(on_line(0.0f, 0.4f, 0.5f)).intent, Intent::kCurveLeft);
  EXPECT_EQ(step(on_line(0.0f, -0.4f, 0.5f)).intent, Intent::kTurnRight)
      << "a heading error against the bend is still corrected";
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
  const int blind = static_cast<int>(std::ceil(params_.blind_forward_m / params_.forward_step_m));
  for (int n = 0; n < blind; ++n) ASSERT_EQ(step(LineCue{}).intent, Intent::kForward) << n;
  EXPECT_EQ(step(LineCue{}).intent, Intent::kTurnLeft);
  EXPECT_EQ(state_.mode, Mode::kSearch);
}

TEST_F(MarathonDecisionTest, LostLineSearchesTowardWhereItWasThenStops) {
  step(on_line(-0.08f));
  LineCue none;
  for (int n = 0; n < params_.search_cycles_max; ++n) {
    const Decision d = step(none);
    ASSERT_EQ(d.mode, Mode::kSearch);
    ASSERT_EQ(d.intent, Intent::kTurnRight);
  }
  EXPECT_EQ(step(none).mode, Mode::kLost);
  EXPECT_EQ(step(on_line(0.0f)).intent, Intent::kStop) << "stopping is final";
}

TEST_F(MarathonDecisionTest, AMarkerBeforeAGapMakesTheRobotCrossItThenFollowAgain) {
  MarkerCue marker;
  marker.found = true;
  marker.direction = MarkerDirection::kForward;
  step(on_line(0.0f), marker);
  for (int n = 0; n < 10; ++n) {
    const Decision d = step(LineCue{});
    ASSERT_EQ(d.mode, Mode::kCrossGap);
    ASSERT_EQ(d.intent, Intent::kForward);
  }
  EXPECT_EQ(step(on_line(-0.02f, -0.3f)).mode, Mode::kCorrect);
  EXPECT_EQ(state_.marker, MarkerDirection::kNone) << "the marker is spent once the line is back";
  EXPECT_EQ(step(LineCue{}).mode, Mode::kSearch) << "a later gap without a marker is a search";
}

TEST_F(MarathonDecisionTest, ALeftMarkerIsWalkedToThenTurnedAtThenCrossed) {
  MarkerCue marker;
  marker.found = true;
  marker.direction = MarkerDirection::kLeft;
  marker.distance_m = 3.5f * params_.forward_step_m;
  step(on_line(0.0f), marker);
  for (int n = 0; n < 4; ++n) ASSERT_EQ(step(LineCue{}).intent, Intent::kForward) << n;
  for (int n = 0; n < params_.gap_turn_cycles; ++n) {
    ASSERT_EQ(step(LineCue{}).intent, Intent::kTurnLeft) << n;
  }
  for (int n = 0; n < 10; ++n) ASSERT_EQ(step(LineCue{}).intent, Intent::kForward) << n;
  EXPECT_EQ(state_.mode, Mode::kCrossGap);
}

TEST_F(MarathonDecisionTest, AGapLongerThanTheBoundTurnsIntoASearchTowardTheMarker) {
  MarkerCue marker;
  marker.found = true;
  marker.direction = MarkerDirection::kForward;
  step(on_line(-0.08f), marker);
  for (int n = 0; n < params_.gap_cycles_max; ++n) ASSERT_EQ(step(LineCue{}).mode, Mode::kCrossGap);
  const Decision d = step(LineCue{});
  EXPECT_EQ(d.mode, Mode::kSearch);
  EXPECT_EQ(d.intent, Intent::kTurnRight) << "a forward marker leaves the side to the last offset";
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
  MarathonParams bad = params_;
  bad.warning_offset_m = 0.6f;  // beyond the violation band
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(validate(bad), Status::kInvalidArgument);
}

TEST_F(MarathonDecisionTest, ADecisionCycleDoesNotAllocate) {
  STRIDE_EXPECT_NO_ALLOCATION(step(on_line(0.2f, 0.1f, 0.3f)));
  STRIDE_EXPECT_NO_ALLOCATION(step(LineCue{}));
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
