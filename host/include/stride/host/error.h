// The host library's one error type. Library code (loaders, set-up, the simulator's libraries)
// throws it with a message that names the file, key or flag and what is wrong; only a tool's
// main turns it into an exit code (host::run_tool: one line on stderr, exit 1).
#pragma once

#include <stdexcept>

namespace stride::host {

/// Bad input: an unreadable or malformed file, a value out of range, a contradictory setting.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace stride::host
