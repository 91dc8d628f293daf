// The referee's progress along a closed track: a robot that starts a little behind the start
// line of the circle (its COM sways) must not be credited with the whole lap.
#include <gtest/gtest.h>

#include <cmath>

#include "track/track.h"

#include "stride/math/se2.h"

namespace stride::sim {
namespace {

TEST(Referee, StandingJustBehindTheCircleStartEarnsNoProgress) {
  const Track circle = Track::builtin("circle");
  ProgressTracker referee(circle);
  for (int k = 0; k < 200; ++k) {
    const Projection p = referee.update(-0.005, 0.001);  // 5 mm behind the start
    ASSERT_LT(p.distance_m, 0.01) << k;
  }
  EXPECT_LT(referee.s_m(), 0.01);
  EXPECT_FALSE(referee.finished());
}

TEST(Referee, WalkingRoundTheCircleFinishesOnlyAtTheEnd) {
  const Track circle = Track::builtin("circle");
  ProgressTracker referee(circle);
  const double r = circle.segments().front().radius_m;
  for (int k = 1; k <= 360; ++k) {
    const double a = 2.0 * math::kPiDouble * k / 360.0;
    referee.update(r * std::sin(a), r - r * std::cos(a));
    if (k < 355) {
      ASSERT_FALSE(referee.finished()) << k;
    }
  }
  EXPECT_TRUE(referee.finished());
  EXPECT_NEAR(referee.s_m(), circle.length_m(), 0.03);
}

TEST(Referee, WalkingOffTheTrackEarnsNoProgress) {
  const Track straight = Track::builtin("straight");
  ProgressTracker referee(straight);
  referee.update(0.5, 0.0);
  const double before = referee.s_m();
  for (int k = 0; k < 50; ++k) referee.update(0.5, 2.0);  // 2 m beside the line
  EXPECT_NEAR(referee.s_m(), before, 1e-9);
}

}  // namespace
}  // namespace stride::sim
