// Where the tools find their default data (robot, motion library, colours, camera, parameters,
// servo models): the same folder whether they run from a build tree or an install.
#pragma once

#include <string>

namespace stride::host {

/// The data folder, the first of: $STRIDE_DATA_DIR; share/stride/data beside the running
/// binary's folder (an install: PREFIX/bin/../share/stride/data); the source tree's data/ this
/// build was configured from (a build tree); "data" in the working folder (a robot's copy).
std::string data_dir();

/// `relative` (e.g. "robots/hit2.urdf") inside data_dir().
std::string data_path(const std::string& relative);

}  // namespace stride::host
