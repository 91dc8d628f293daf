#include "world/randomize.h"

#include <cmath>
#include <random>

#include "stride/host/cli.h"

namespace stride::sim {
namespace {

constexpr double kDegPerRad = 180.0 / math::kPiDouble;

// Independent streams for the nominal world's calibration error and the randomised worlds.
constexpr std::uint64_t kCalibrationStream = 0x63616c6962726174ULL;
constexpr std::uint64_t kWorldStream = 0x776f726c64647261ULL;

// Uniform draws from a seed. The bits come from std::mt19937_64, whose sequence the standard
// fixes, and are mapped to [lo, hi] here (the standard's distributions may differ between
// libraries), so that a seed gives the same draw everywhere.
class Draw {
 public:
  Draw(std::uint64_t stream, std::uint64_t seed) : rng_(mix(stream ^ mix(seed))) {}
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng_() >> 11) * 0x1.0p-53;
  }
  double around_one(double change) { return uniform(1.0 - change, 1.0 + change); }

 private:
  // splitmix64's finaliser: nearby seeds give unrelated generator states.
  static std::uint64_t mix(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
  }
  std::mt19937_64 rng_;
};

CalibrationError draw_calibration(Draw& draw) {
  CalibrationError error;
  error.pitch_rad = draw.uniform(-CalibrationError::kMaxAngleRad, CalibrationError::kMaxAngleRad);
  error.roll_rad = draw.uniform(-CalibrationError::kMaxAngleRad, CalibrationError::kMaxAngleRad);
  for (int i = 0; i < 3; ++i) {
    error.offset_m[i] = draw.uniform(-CalibrationError::kMaxOffsetM, CalibrationError::kMaxOffsetM);
  }
  return error;
}

}  // namespace

CalibrationError draw_calibration_error(std::uint64_t seed) {
  Draw draw(kCalibrationStream, seed);
  return draw_calibration(draw);
}

RandomWorld draw_world(std::uint64_t index, const RobotModel& model, const WorldConfig& nominal) {
  RandomWorld world;
  world.index = index;
  world.friction = nominal.friction;
  world.body_mass_scale.assign(model.bodies.size(), 1.0);
  if (index == 0) return world;
  Draw draw(kWorldStream, index);
  world.friction = draw.uniform(RandomWorld::kMinFriction, RandomWorld::kMaxFriction);
  world.servo_strength_scale = draw.around_one(RandomWorld::kMaxStrengthChange);
  world.backlash_rad = draw.uniform(0.0, RandomWorld::kMaxBacklashRad);
  world.command_latency_s = draw.uniform(0.0, RandomWorld::kMaxCommandLatencyS);
  world.calibration = draw_calibration(draw);
  for (double& scale : world.body_mass_scale) scale = draw.around_one(RandomWorld::kMaxMassChange);
  return world;
}

void apply_world(const RandomWorld& world, RobotModel& model, WorldConfig& config) {
  config.friction = world.friction;
  config.servo.command_latency_s = world.command_latency_s;
  config.servo.strength_scale = world.servo_strength_scale;
  if (world.index != 0) config.servo.backlash_override_rad = world.backlash_rad;
  // A body made uniformly denser or lighter: its centre stays, its inertia scales with its mass.
  for (std::size_t b = 0; b < model.bodies.size() && b < world.body_mass_scale.size(); ++b) {
    model.bodies[b].mass_kg *= world.body_mass_scale[b];
    model.bodies[b].inertia *= world.body_mass_scale[b];
  }
}

nlohmann::ordered_json world_json(const RandomWorld& world, const RobotModel& model,
                                  const WorldConfig& config) {
  // Each number to what it means: scales and friction to 0.001, masses to the gram, angles to
  // 0.01 deg, the camera's offsets to 0.1 mm.
  using host::round_to;
  nlohmann::ordered_json mass_scale = nlohmann::ordered_json::object();
  for (std::size_t b = 0; b < model.bodies.size() && b < world.body_mass_scale.size(); ++b) {
    mass_scale[model.bodies[b].name] = round_to(world.body_mass_scale[b], 3);
  }
  const CalibrationError& c = world.calibration;
  nlohmann::ordered_json j;
  j["index"] = world.index;
  j["friction"] = round_to(config.friction, 3);
  j["servo_strength_scale"] = round_to(world.servo_strength_scale, 3);
  j["mass_kg"] = round_to(model.total_mass_kg(), 3);
  j["body_mass_scale"] = mass_scale;
  // The nominal world keeps each servo file's own play: null.
  j["backlash_deg"] = world.index != 0
                          ? nlohmann::ordered_json(round_to(world.backlash_rad * kDegPerRad, 2))
                          : nlohmann::ordered_json(nullptr);
  j["command_period_s"] = round_to(config.servo.command_period_s, 4);
  j["command_latency_s"] = round_to(config.servo.command_latency_s, 4);
  j["camera_calibration_error"] = {{"pitch_deg", round_to(c.pitch_rad * kDegPerRad, 2)},
                                   {"roll_deg", round_to(c.roll_rad * kDegPerRad, 2)},
                                   {"x_m", round_to(c.offset_m.x(), 4)},
                                   {"y_m", round_to(c.offset_m.y(), 4)},
                                   {"z_m", round_to(c.offset_m.z(), 4)}};
  return j;
}

}  // namespace stride::sim
