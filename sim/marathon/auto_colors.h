// `stride-sim marathon --auto-colors`: the colours calibrated on the spot from the standing
// robot's first frames (host/auto_calibrate.h), rendered under the run's light, before the start.
// Nothing is taken from the track's colours: the robot sees only its camera.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "world/sim_hal.h"

namespace stride::sim {

/// Frames the calibration takes from the standing robot.
constexpr int kAutoColorFrames = 4;

/// Grabs kAutoColorFrames frames from `camera`, calibrates the colours over `base_colors_path`
/// (its lambda table and unseen marker colours), writes them to OUT_DIR/auto_colors.yaml and
/// returns that path; `report` gets what was chosen. Throws stride::host::Error when the frames
/// show no line.
std::string calibrate_colors_on_the_spot(SimCamera& camera, const std::string& base_colors_path,
                                         const std::string& out_dir,
                                         nlohmann::ordered_json& report);

}  // namespace stride::sim
