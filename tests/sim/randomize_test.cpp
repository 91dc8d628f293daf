// Randomised worlds: the draw depends on K alone, stays in its ranges, K = 0 is nominal, and
// applying it changes the model and the world's configuration by the drawn amounts.
#include "world/randomize.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace stride::sim {
namespace {

const std::string kHit2 = STRIDE_SOURCE_DIR "/data/robots/hit2.urdf";

// Every value a world draws, the body masses last.
std::vector<double> drawn_values(const RandomWorld& w) {
  std::vector<double> v = {w.friction,
                           w.servo_strength_scale,
                           w.backlash_rad,
                           w.command_latency_s,
                           w.calibration.pitch_rad,
                           w.calibration.roll_rad,
                           w.calibration.offset_m.x(),
                           w.calibration.offset_m.y(),
                           w.calibration.offset_m.z()};
  v.insert(v.end(), w.body_mass_scale.begin(), w.body_mass_scale.end());
  return v;
}

class RandomizeTest : public ::testing::Test {
 protected:
  const RobotModel model_ = load_urdf(kHit2);
  const WorldConfig nominal_{};

  // World k applied to copies of the nominal model and world.
  RandomWorld apply(std::uint64_t k, RobotModel& model, WorldConfig& config) const {
    model = model_;
    config = nominal_;
    const RandomWorld w = draw_world(k, model, config);
    apply_world(w, model, config);
    return w;
  }
};

TEST_F(RandomizeTest, TheSameWorldDrawsTheSameValues) {
  EXPECT_EQ(drawn_values(draw_world(3, model_, nominal_)),
            drawn_values(draw_world(3, model_, nominal_)));
}

TEST_F(RandomizeTest, DifferentWorldsDrawDifferentValues) {
  const std::vector<double> a = drawn_values(draw_world(1, model_, nominal_));
  const std::vector<double> b = drawn_values(draw_world(2, model_, nominal_));
  ASSERT_EQ(a.size(), 9 + model_.bodies.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NE(a[i], b[i]) << "value " << i;
}

TEST_F(RandomizeTest, EveryDrawIsInItsRangeAndTheRangesAreUsed) {
  double min_friction = 1e9, max_friction = -1e9, min_mass = 1e9, max_mass = -1e9;
  for (std::uint64_t k = 1; k <= 200; ++k) {
    const RandomWorld w = draw_world(k, model_, nominal_);
    EXPECT_GE(w.friction, RandomWorld::kMinFriction);
    EXPECT_LE(w.friction, RandomWorld::kMaxFriction);
    EXPECT_NEAR(w.servo_strength_scale, 1.0, RandomWorld::kMaxStrengthChange);
    EXPECT_GE(w.backlash_rad, 0.0);
    EXPECT_LE(w.backlash_rad, RandomWorld::kMaxBacklashRad);
    EXPECT_GE(w.command_latency_s, 0.0);
    EXPECT_LE(w.command_latency_s, RandomWorld::kMaxCommandLatencyS);
    EXPECT_LE(std::abs(w.calibration.pitch_rad), CalibrationError::kMaxAngleRad);
    EXPECT_LE(std::abs(w.calibration.roll_rad), CalibrationError::kMaxAngleRad);
    EXPECT_LE(w.calibration.offset_m.cwiseAbs().maxCoeff(), CalibrationError::kMaxOffsetM);
    ASSERT_EQ(w.body_mass_scale.size(), model_.bodies.size());
    for (double s : w.body_mass_scale) {
      EXPECT_NEAR(s, 1.0, RandomWorld::kMaxMassChange);
      min_mass = std::min(min_mass, s);
      max_mass = std::max(max_mass, s);
    }
    min_friction = std::min(min_friction, w.friction);
    max_friction = std::max(max_friction, w.friction);
  }
  // Uniform over the range: 200 draws come near both ends.
  EXPECT_LT(min_friction, 0.52);
  EXPECT_GT(max_friction, 0.98);
  EXPECT_LT(min_mass, 0.91);
  EXPECT_GT(max_mass, 1.09);
}

TEST_F(RandomizeTest, WorldZeroIsTheNominalWorld) {
  RobotModel model;
  WorldConfig config;
  const RandomWorld w = apply(0, model, config);
  std::vector<double> nominal = {nominal_.friction, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  nominal.resize(nominal.size() + model_.bodies.size(), 1.0);
  EXPECT_EQ(drawn_values(w), nominal);
  EXPECT_EQ(config.friction, nominal_.friction);
  EXPECT_EQ(config.servo.command_period_s, nominal_.servo.command_period_s);
  EXPECT_EQ(config.servo.command_latency_s, 0.0);
  EXPECT_EQ(config.servo.strength_scale, 1.0);
  EXPECT_LT(config.servo.backlash_override_rad, 0.0);  // the servo files' own play
  EXPECT_EQ(model.total_mass_kg(), model_.total_mass_kg());
}

TEST_F(RandomizeTest, ApplyingAWorldScalesTheModelAndTheWorld) {
  RobotModel model;
  WorldConfig config;
  const RandomWorld w = apply(5, model, config);
  EXPECT_EQ(config.friction, w.friction);
  EXPECT_EQ(config.servo.command_period_s, nominal_.servo.command_period_s);
  EXPECT_EQ(config.servo.command_latency_s, w.command_latency_s);
  EXPECT_EQ(config.servo.strength_scale, w.servo_strength_scale);
  EXPECT_EQ(config.servo.backlash_override_rad, w.backlash_rad);
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    EXPECT_DOUBLE_EQ(model.bodies[b].mass_kg, model_.bodies[b].mass_kg * w.body_mass_scale[b]);
    EXPECT_TRUE(model.bodies[b].inertia.isApprox(model_.bodies[b].inertia * w.body_mass_scale[b]));
    EXPECT_EQ(model.bodies[b].com, model_.bodies[b].com);
  }
  const nlohmann::ordered_json j = world_json(w, model, config);
  EXPECT_EQ(j["index"], 5);
  // The report rounds each value to what it means (docs/simulator.md).
  EXPECT_NEAR(j["friction"].get<double>(), config.friction, 5e-4);
  EXPECT_NEAR(j["mass_kg"].get<double>(), model.total_mass_kg(), 5e-4);
  EXPECT_EQ(j["body_mass_scale"].size(), model.bodies.size());
  EXPECT_NEAR(j["backlash_deg"].get<double>(), w.backlash_rad * 180.0 / stride::math::kPiDouble,
              5e-3);
  EXPECT_NEAR(j["command_latency_s"].get<double>(), w.command_latency_s, 5e-5);
}

TEST(CalibrationErrorTest, TheRunsSeedDrawsItWithinOneDegreeAndOneCentimetre) {
  const CalibrationError a = draw_calibration_error(1), b = draw_calibration_error(1);
  const CalibrationError c = draw_calibration_error(2);
  EXPECT_EQ(a.pitch_rad, b.pitch_rad);
  EXPECT_EQ(a.offset_m, b.offset_m);
  EXPECT_NE(a.pitch_rad, c.pitch_rad);
  EXPECT_NE(a.pitch_rad, 0.0);
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    const CalibrationError e = draw_calibration_error(seed);
    EXPECT_LE(std::abs(e.pitch_rad), CalibrationError::kMaxAngleRad);
    EXPECT_LE(std::abs(e.roll_rad), CalibrationError::kMaxAngleRad);
    EXPECT_LE(e.offset_m.cwiseAbs().maxCoeff(), CalibrationError::kMaxOffsetM);
  }
}

}  // namespace
}  // namespace stride::sim
