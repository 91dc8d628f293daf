// What a robot brings besides its URDF: its motion library and its gait defaults, found from the
// URDF's name so a tool given `--robot NAME.urdf` needs no other flag (docs/formats.md "Robot
// files", docs/tools.md).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace stride::host {

/// The motion library of the robot `urdf_path`: data/motions/NAME.yaml (in data_dir()) for
/// .../NAME.urdf. Throws Error naming the missing file and --library when there is none.
std::string default_motion_library(const std::string& urdf_path);

/// The `gait` section of the robot's file (robot_file_path), in the file's order: each key a
/// `stride-gait generate` flag without its dashes, with its value's text (`step-time: 0.45`).
/// Empty when the robot has no file or the file no section. Throws Error naming the file and
/// the key when the section is not a mapping of scalars.
std::vector<std::pair<std::string, std::string>> robot_gait_defaults(const std::string& urdf_path);

}  // namespace stride::host
