// Randomised worlds: world K (K >= 1) draws the physics a run cannot know exactly (floor
// friction, servo strength, link masses, gear backlash, command latency) and the head camera's
// calibration error from a seeded distribution that depends on K alone; world 0 is the nominal
// world. A run reports its draw (world_json) so that anyone can rerun it.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "robot/urdf_loader.h"
#include "stride/math/se2.h"
#include "world/simulation.h"

namespace stride::sim {

/// How far a camera calibration on the standing robot misses the camera's true mounting, in
/// the robot's ground frame (x forward, y left, z up): a rotation by pitch_rad about y
/// (positive: the camera is believed to look further down) after roll_rad about x, and an
/// offset of the believed position. Each drawn uniformly within kMax*.
struct CalibrationError {
  static constexpr double kMaxAngleRad = 1.0 * math::kPiDouble / 180.0;
  static constexpr double kMaxOffsetM = 0.01;  // each axis
  double pitch_rad = 0.0;
  double roll_rad = 0.0;
  Eigen::Vector3d offset_m = Eigen::Vector3d::Zero();
};

/// The calibration error of a run in the nominal world, from the run's seed (its own stream,
/// independent of the simulation's sensor noise of the same seed).
CalibrationError draw_calibration_error(std::uint64_t seed);

/// One world's draw. World 0 holds the nominal values: no error, scales of 1, no backlash.
struct RandomWorld {
  // The ranges a world's values are drawn from, uniformly.
  static constexpr double kMinFriction = 0.5, kMaxFriction = 1.0;
  static constexpr double kMaxStrengthChange = 0.15;  // servo stall torque x (1 +- this)
  static constexpr double kMaxMassChange = 0.10;      // each body's mass and inertia x (1 +- this)
  static constexpr double kMaxBacklashRad = 0.5 * math::kPiDouble / 180.0;
  // From the controller's send to the board's receipt, s: a 24-servo frame's few ms on the
  // 115200-baud wire plus up to a frame period of the host's scheduling. The board's 20 ms
  // command tick is its servos' pulse frame, crystal-timed: not drawn.
  static constexpr double kMaxCommandLatencyS = 0.020;

  std::uint64_t index = 0;              // K
  double friction = 0.0;                // floor-robot Coulomb friction
  double servo_strength_scale = 1.0;    // every servo's stall torque x this
  std::vector<double> body_mass_scale;  // per RobotModel body (empty: all 1)
  double backlash_rad = 0.0;            // every servo's gear backlash (world 0: the files')
  double command_latency_s = 0.0;       // ServoConfig::command_latency_s
  CalibrationError calibration;
};

/// World `index`'s draw for `model` (one mass scale per body, drawn after the other values so
/// that they do not depend on the body count). Index 0: the nominal world, `nominal`'s friction.
RandomWorld draw_world(std::uint64_t index, const RobotModel& model, const WorldConfig& nominal);

/// Applies the physics of `world` to the model (body masses and inertias) and to the world's
/// configuration (friction, command latency, servo strength and, in a drawn world, every servo's
/// backlash). The calibration error is the camera's user's to apply.
void apply_world(const RandomWorld& world, RobotModel& model, WorldConfig& config);

/// The draw as JSON, with the values as applied to `model` and `config` (after apply_world).
nlohmann::ordered_json world_json(const RandomWorld& world, const RobotModel& model,
                                  const WorldConfig& config);

}  // namespace stride::sim
