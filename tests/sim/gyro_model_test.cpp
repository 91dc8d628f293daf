// The simulated MPU-6050 gyro: its draws stay inside the datasheet's figures and follow the
// seed, a still part reads its bias with the datasheet's noise, and through the core's heading
// estimator a gap's quarter turn (five turns on the spot, the bias learnt while standing
// before each) comes out within 3 deg on average over seeds.
#include "world/gyro_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "stride/hal/gyro.h"

namespace stride::sim {
namespace {

constexpr double kDt = 0.01;
constexpr double kPi = math::kPiDouble;

TEST(GyroModelTest, DrawsInsideTheDatasheetAndFollowTheSeed) {
  const GyroConfig config;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const GyroModel gyro(config, seed);
    EXPECT_LE(std::fabs(gyro.bias_rad_s()), config.initial_bias_rad_s);
    EXPECT_LE(std::fabs(gyro.scale_error()), config.scale_error);
  }
  EXPECT_EQ(GyroModel(config, 3).bias_rad_s(), GyroModel(config, 3).bias_rad_s());
  EXPECT_NE(GyroModel(config, 3).bias_rad_s(), GyroModel(config, 4).bias_rad_s());
}

TEST(GyroModelTest, StillPartReadsItsBiasWithTheDatasheetNoise) {
  GyroConfig config;
  config.bias_walk_rad_s_sqrt_s = 0.0;
  GyroModel gyro(config, 7);
  const int n = 20000;  // 200 s at 100 Hz
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double r = gyro.sample(Eigen::Vector3d::Zero(), kDt);
    sum += r;
    sum2 += r * r;
  }
  const double mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, gyro.bias_rad_s(), 0.002 * GyroConfig{}.initial_bias_rad_s);
  // 0.005 deg/s/sqrt(Hz) at 100 Hz: 0.05 deg/s, the datasheet's total RMS noise.
  EXPECT_NEAR(sd / kGyroRadPerDeg, 0.05, 0.005);
}

TEST(GyroModelTest, ReadsTheTurnWithItsScaleErrorAndResolution) {
  GyroConfig config;
  config.noise_density_rad_s_sqrt_hz = 0.0;
  config.initial_bias_rad_s = 0.0;
  config.bias_walk_rad_s_sqrt_s = 0.0;
  config.cross_axis = 0.0;
  GyroModel gyro(config, 11);
  const double rate = 0.5;  // rad/s about z
  const double r = gyro.sample(Eigen::Vector3d(0.0, 0.0, rate * kDt), kDt);
  EXPECT_NEAR(r, (1.0 + gyro.scale_error()) * rate, 0.5 * config.resolution_rad_s + 1e-12);
  EXPECT_NEAR(std::remainder(r, config.resolution_rad_s), 0.0, 1e-12);
  // Beyond the range it saturates.
  EXPECT_NEAR(gyro.sample(Eigen::Vector3d(0.0, 0.0, 10.0 * kDt), kDt), config.range_rad_s,
              config.resolution_rad_s);
}

// A gap's quarter turn as the marathon makes it: standing at the start (the loop's start
// stand), then five turns on the spot of 18.5 deg in 1.2 s each, swaying in yaw and roll with
// the steps, with the loop's 0.3 s settle after each. Returns the integrated heading's error,
// deg.
double gap_turn_error_deg(std::uint64_t seed) {
  GyroModel gyro(GyroConfig{}, seed);
  hal::HeadingEstimator estimator;
  const hal::HeadingParams params;
  double t = 0.0, yaw = 0.0;
  auto sample = [&](double new_yaw, double roll_rate, bool standing) {
    const Eigen::Vector3d turn(roll_rate * kDt, 0.0, new_yaw - yaw);
    yaw = new_yaw;
    t += kDt;
    estimator.update(static_cast<float>(t), static_cast<float>(gyro.sample(turn, kDt)), standing);
  };
  auto stand = [&](double seconds) {
    for (double s = 0.0; s < seconds - 1e-9; s += kDt) {
      sample(yaw, 0.0, s >= static_cast<double>(params.still_after_s));
    }
  };
  stand(static_cast<double>(params.start_stand_s));
  const double turn_rad = -18.5 * kGyroRadPerDeg, motion_s = 1.2;
  for (int k = 0; k < 5; ++k) {
    const double from = yaw;
    for (double s = kDt; s <= motion_s + 1e-9; s += kDt) {
      const double u = s / motion_s;
      const double sway = 2.0 * kGyroRadPerDeg * std::sin(4.0 * kPi * u);
      sample(from + turn_rad * 0.5 * (1.0 - std::cos(kPi * u)) + sway,
             0.3 * std::sin(4.0 * kPi * u), false);
    }
    stand(0.3);
  }
  return (static_cast<double>(estimator.heading_rad()) - yaw) / kGyroRadPerDeg;
}

TEST(GyroModelTest, GapQuarterTurnWithin3DegOnAverage) {
  double sum = 0.0, worst = 0.0;
  const int seeds = 100;
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    const double error = std::fabs(gap_turn_error_deg(seed));
    sum += error;
    worst = std::fmax(worst, error);
  }
  const double mean = sum / seeds;
  std::printf("gap quarter turn, %d seeds: heading error mean %.2f deg, worst %.2f deg\n", seeds,
              mean, worst);
  EXPECT_LT(mean, 3.0);
  // The scale error alone makes up to 3 % of 92.5 deg.
  EXPECT_LT(worst, 3.5);
}

}  // namespace
}  // namespace stride::sim
