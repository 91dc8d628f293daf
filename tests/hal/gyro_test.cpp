// The heading estimator: the bias learnt from standing samples is taken off every sample, the
// heading integrates the rest, and what is not the bias (a push while standing, a missed read)
// does not spoil it.
#include <gtest/gtest.h>

#include <cmath>

#include "core_errors.h"
#include "stride/hal/gyro.h"
#include "stride/math/se2.h"

namespace stride::hal {
namespace {

class HeadingEstimatorTest : public stride::test::CoreTest {};

constexpr float kPeriodS = 0.01f;

TEST_F(HeadingEstimatorTest, BiasLearntStandingIsTakenOffTheTurn) {
  HeadingEstimator estimator;
  const float bias = 0.3f;  // 17 deg/s, inside the MPU-6050's initial zero-rate tolerance
  int i = 0;
  for (; i < 50; ++i) estimator.update(static_cast<float>(i) * kPeriodS, bias, true);
  EXPECT_TRUE(estimator.bias_known());
  EXPECT_NEAR(estimator.bias_rad_s(), bias, 1e-6f);
  EXPECT_NEAR(estimator.heading_rad(), 0.0f, 1e-6f);
  // A quarter turn left in 2 s.
  const float rate = 0.5f * math::kPi / 2.0f;
  for (const int end = i + 200; i < end; ++i) {
    estimator.update(static_cast<float>(i) * kPeriodS, rate + bias, false);
  }
  EXPECT_NEAR(estimator.heading_rad(), 0.5f * math::kPi, 1e-3f);
  EXPECT_EQ(estimator.sample_gaps(), 0u);
}

TEST_F(HeadingEstimatorTest, UntilItHasStoodTheBiasIsUnknownAndNothingIntegrated) {
  HeadingEstimator estimator;
  for (int i = 0; i <= 100; ++i) estimator.update(static_cast<float>(i) * kPeriodS, 0.1f, false);
  EXPECT_FALSE(estimator.bias_known());
  EXPECT_EQ(estimator.heading_rad(), 0.0f);
  estimator.update(1.01f, 0.1f, true);
  estimator.update(1.02f, 0.3f, false);
  EXPECT_NEAR(estimator.heading_rad(), 0.002f, 1e-6f);
}

TEST_F(HeadingEstimatorTest, PushWhileStandingIsNotTheBias) {
  HeadingEstimator estimator;
  float t = 0.0f;
  for (int i = 0; i < 100; ++i, t += kPeriodS) estimator.update(t, 0.02f, true);
  // A 1 rad/s twitch for 0.1 s (ten samples, each integrated over the period before it):
  // turned, not learnt.
  for (int i = 0; i < 10; ++i, t += kPeriodS) estimator.update(t, 1.02f, true);
  EXPECT_NEAR(estimator.bias_rad_s(), 0.02f, 1e-6f);
  EXPECT_NEAR(estimator.heading_rad(), 0.1f, 1e-3f);
}

TEST_F(HeadingEstimatorTest, BiasFollowsItsDriftOverTheLastSamples) {
  HeadingParams params;
  params.bias_samples = 100;
  HeadingEstimator estimator(params);
  float t = 0.0f;
  for (int i = 0; i < 1000; ++i, t += kPeriodS) estimator.update(t, 0.0f, true);
  for (int i = 0; i < 1000; ++i, t += kPeriodS) estimator.update(t, 0.05f, true);
  EXPECT_NEAR(estimator.bias_rad_s(), 0.05f, 1e-4f);
}

TEST_F(HeadingEstimatorTest, GapIsNotIntegratedAndWraps) {
  HeadingEstimator estimator;
  estimator.update(0.0f, 0.0f, true);
  estimator.update(1.0f, 3.0f, false);  // a second without samples
  EXPECT_EQ(estimator.sample_gaps(), 1u);
  EXPECT_EQ(estimator.heading_rad(), 0.0f);
  float t = 1.0f;
  for (int i = 0; i < 150; ++i) {  // 4.5 rad left: past pi, wrapped
    t += kPeriodS;
    estimator.update(t, 3.0f, false);
  }
  EXPECT_NEAR(estimator.heading_rad(), math::wrap_angle(4.5f), 1e-3f);
  estimator.update(t + kPeriodS, NAN, false);  // ignored
  EXPECT_NEAR(estimator.heading_rad(), math::wrap_angle(4.5f), 1e-3f);
  estimator.reset();
  EXPECT_EQ(estimator.heading_rad(), 0.0f);
  EXPECT_FALSE(estimator.bias_known());
}

TEST_F(HeadingEstimatorTest, ParamsOutsideTheirRangesAreRefused) {
  EXPECT_EQ(validate(HeadingParams{}), Status::kOk);
  HeadingParams params;
  params.bias_samples = 0;
  expect_core_error(Status::kOutOfRange);
  EXPECT_EQ(validate(params), Status::kOutOfRange);
  params = HeadingParams{};
  params.start_stand_s = NAN;
  expect_core_error(Status::kOutOfRange);
  EXPECT_EQ(validate(params), Status::kOutOfRange);
}

}  // namespace
}  // namespace stride::hal
