// Reading whole files for the host tools and stride-robot, without OpenCV (so the ARM build of
// stride-robot, which has no OpenCV, shares the config loaders).
#pragma once

#include <string>

namespace stride::host {

/// Reads a whole file. Throws Error naming the path when it cannot.
std::string read_file(const std::string& path);

}  // namespace stride::host
