// What every Stride command-line tool shares: one-line errors with a non-zero exit, and JSON on
// stdout (docs/tools.md, exit codes: "one clear line on stderr that names the file or flag").
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>

namespace stride::host {

/// Thrown by host code for bad input; run_tool() prints it as one line and exits 1.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses argv into `app` and runs the selected callbacks. Returns the process exit code:
/// 0 on success, 1 for bad input (one line "TOOL: message" on stderr), 2 for usage errors.
int run_tool(CLI::App& app, int argc, char** argv);

/// Prints a JSON object on stdout, one line, as every tool's machine-readable result.
void print_json(const nlohmann::json& object);

/// Writes `contents` to `path` through a temporary file and a rename, so a failed write never
/// leaves a half file over a good one. Throws UsageError naming the path on failure.
void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace stride::host
