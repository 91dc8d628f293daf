// Runs a command line through the shell and captures what a tool's tests check: exit status,
// stdout and stderr (the one-line error contract).
#pragma once

#include <string>

namespace stride::test {

struct ToolRun {
  int status = -1;  // exit status; -1 when the command did not exit normally
  std::string out;
  std::string err;
};

/// Runs `command` (a shell command line; stderr is captured through a temporary file).
ToolRun run_command(const std::string& command);

}  // namespace stride::test
