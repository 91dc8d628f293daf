// Energy measures (docs/method.md §7, eq. 8-12) on analytic traces against closed forms.
#include "stride/gait/energy.h"
#include "stride/math/se2.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core_errors.h"

namespace stride::gait {
namespace {

class EnergyTest : public test::CoreTest {};

using math::kPi;
constexpr float kPeriod = 0.01f;
constexpr int kSamples = 400;  // 4 s: whole periods of a 1 Hz wave

// tau_j = A sin(w t + phase_j), omega_j = B sin(w t + phase_j + shift) on every leg joint.
EnergyMeasures measure(float a, float b, float shift, int joints) {
  EnergyMeter meter;
  for (int k = 0; k < kSamples; ++k) {
    const float t = static_cast<float>(k) * kPeriod;
    JointArray<float> torque{}, velocity{};
    for (int j = 0; j < joints; ++j) {
      const float phase = 2.0f * kPi * t + 0.1f * static_cast<float>(j);
      torque[static_cast<std::size_t>(j)] = a * std::sin(phase);
      velocity[static_cast<std::size_t>(j)] = b * std::sin(phase + shift);
    }
    torque[index(Joint::kNeckPitch)] = 100.0f;  // not a leg joint: must not count
    velocity[index(Joint::kNeckPitch)] = 100.0f;
    EXPECT_EQ(meter.add(torque, velocity), Status::kOk);
  }
  EnergyMeasures m;
  EXPECT_EQ(meter.result(kPeriod, m), Status::kOk);
  return m;
}

TEST_F(EnergyTest, InPhaseSinusoidsOnOneJoint) {
  // tau omega = A B sin^2: P_av = AB/2, P - P_av = -AB/2 cos(2wt) so D_av = AB/(2 sqrt 2),
  // P_L = A^2/2.
  const float a = 1.5f, b = 2.0f;
  const EnergyMeasures m = measure(a, b, 0.0f, 1);
  EXPECT_NEAR(m.p_av_w, a * b / 2.0f, 1e-3f);
  EXPECT_NEAR(m.d_av_w, a * b / (2.0f * std::sqrt(2.0f)), 1e-3f);
  EXPECT_NEAR(m.p_l_nm2, a * a / 2.0f, 1e-3f);
  EXPECT_NEAR(m.e, m.p_av_w + m.d_av_w + m.p_l_nm2, 1e-5f);
  EXPECT_NEAR(m.duration_s, 4.0f, 1e-5f);
}

TEST_F(EnergyTest, QuadratureSinusoidsOnTwelveJoints) {
  // tau omega = AB/2 sin(2 phase): |.| averages AB/pi per joint, so P_av = 12 AB/pi. The
  // joints' phases differ by 0.1 rad, so P(t) = AB/2 sum_j sin(2 wt + 0.2 j) = AB/2 R sin(.)
  // with R = |sum_j e^{i 0.2 j}| = sin(1.2)/sin(0.1); mean P = 0, so
  // D_av^2 = (AB R / 2)^2 / 2 + P_av^2. P_L = 12 A^2 / 2.
  const float a = 0.8f, b = 3.0f;
  const EnergyMeasures m = measure(a, b, kPi / 2.0f, 12);
  const float p_av = 12.0f * a * b / kPi;
  const float r = std::sin(1.2f) / std::sin(0.1f);
  const float amplitude = a * b * r / 2.0f;
  EXPECT_NEAR(m.p_av_w, p_av, 2e-3f * p_av);
  EXPECT_NEAR(m.d_av_w, std::sqrt(amplitude * amplitude / 2.0f + p_av * p_av), 2e-3f * p_av);
  EXPECT_NEAR(m.p_l_nm2, 12.0f * a * a / 2.0f, 1e-3f);
}

TEST_F(EnergyTest, ConstantNegativeWorkDeviatesFromTheAbsoluteMean) {
  // A joint braking steadily: P(t) = -1 W constant while P_av (of |tau omega|) = 1 W, so eq. 10
  // gives D_av = |P - P_av| = 2 W.
  EnergyMeter meter;
  JointArray<float> torque{}, velocity{};
  torque[index(Joint::kLeftKnee)] = 2.0f;
  velocity[index(Joint::kLeftKnee)] = -0.5f;
  for (int k = 0; k < 50; ++k) ASSERT_EQ(meter.add(torque, velocity), Status::kOk);
  EnergyMeasures m;
  ASSERT_EQ(meter.result(kPeriod, m), Status::kOk);
  EXPECT_NEAR(m.p_av_w, 1.0f, 1e-6f);
  EXPECT_NEAR(m.d_av_w, 2.0f, 1e-5f);
  EXPECT_NEAR(m.p_l_nm2, 4.0f, 1e-6f);
}

TEST_F(EnergyTest, BadSamplesAndEmptyMetersAreErrors) {
  EnergyMeter meter;
  EnergyMeasures m;
  m.e = 7.0f;
  EXPECT_EQ(meter.result(kPeriod, m), Status::kInvalidArgument);
  EXPECT_EQ(m.e, 7.0f);
  JointArray<float> torque{}, velocity{};
  torque[0] = std::nanf("");
  EXPECT_EQ(meter.add(torque, velocity), Status::kInvalidArgument);
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(meter.samples(), 0u);
  torque[0] = 1.0f;
  ASSERT_EQ(meter.add(torque, velocity), Status::kOk);
  EXPECT_EQ(meter.result(0.0f, m), Status::kInvalidArgument);
}

}  // namespace
}  // namespace stride::gait
