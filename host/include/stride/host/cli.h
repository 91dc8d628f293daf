// What every Stride command-line tool shares: one-line errors with a non-zero exit, and JSON on
// stdout (docs/tools.md, exit codes: "one clear line on stderr that names the file or flag").
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <type_traits>

#include "stride/host/error.h"

namespace stride::host {

/// The exit codes of every tool (docs/tools.md "Exit status and errors").
constexpr int kExitDone = 0;        // success, --help, --version
constexpr int kExitBadInput = 1;    // a host::Error or any other exception
constexpr int kExitUsage = 2;       // a command line CLI11 refuses
constexpr int kExitUnfinished = 3;  // ran, but did not finish (a marathon, a motion that fell)

/// Parses argv into `app` and runs the selected callbacks. Returns the process exit code:
/// kExitDone, kExitBadInput (one line "TOOL: message" on stderr) or kExitUsage (one line naming
/// the flag). Every tool gets `--version`: it prints "TOOL VERSION" (the project's version) and
/// exits 0. Every option that takes a value shows its default in --help (show_defaults).
int run_tool(CLI::App& app, int argc, char** argv);

/// Appends "(default X)" to the help text of every option of `app` and its subcommands that
/// takes a value, is not required and does not already say its default: X is the bound
/// variable's value before parsing ("none" when empty), with a path inside data_dir() shown as
/// "data/..." whatever folder the data was found in.
void show_defaults(CLI::App& app);

/// A closed range check for a floating-point flag that also refuses NaN and infinities: CLI11's
/// Range lets NaN through, since every comparison with NaN is false. Same help text as Range.
class FiniteRange : public CLI::Validator {
 public:
  template <typename T>
  FiniteRange(T min, T max) {
    static_assert(std::is_floating_point_v<T>, "FiniteRange is for floating-point flags");
    std::ostringstream text;
    text << CLI::detail::type_name<T>() << " in [" << min << " - " << max << "]";
    description(text.str());
    func_ = [min, max](std::string& input) {
      T value{};
      if (!CLI::detail::lexical_cast(input, value) || !std::isfinite(value) ||
          !(value >= min && value <= max)) {
        std::ostringstream why;
        why << "Value " << input << " not in range " << min << " to " << max;
        return why.str();
      }
      return std::string{};
    };
  }
};

/// For an unsigned integer flag: digits only. CLI11 would wrap "-1" into 2^64 - 1.
class NonNegativeInteger : public CLI::Validator {
 public:
  NonNegativeInteger() {
    description(">= 0");
    func_ = [](std::string& input) {
      return !input.empty() && input.find_first_not_of("0123456789") == std::string::npos
                 ? std::string{}
                 : "'" + input + "' is not an integer >= 0";
    };
  }
};

/// `value` rounded to `decimals` places, for JSON numbers that say no more than they mean (no
/// 253.01000000000002); never -0.
inline double round_to(double value, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(value * scale) / scale + 0.0;
}

/// Prints a JSON object on stdout, one line, as every tool's machine-readable result. Keys are
/// sorted at every level (an ordered_json converts to json, which sorts), the one order of every
/// tool's output.
void print_json(const nlohmann::json& object);

/// Writes `contents` to `path` through a temporary file and a rename, so a failed write never
/// leaves a half file over a good one. Throws Error naming the path on failure.
void write_file_atomically(const std::string& path, const std::string& contents);

/// A file that replaces `path` only when complete: a temporary made by mkstemps beside it (a
/// fresh, unpredictable name opened with O_EXCL, keeping `path`'s extension), renamed over
/// `path` by commit(), removed if never committed, so an error on the way, however late, leaves
/// `path` as it was. For writers that open files by name (a video) or write in pieces.
class PendingFile {
 public:
  /// Throws Error naming `path` when the temporary cannot be made.
  explicit PendingFile(const std::string& path);
  ~PendingFile();
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;

  const std::string& temporary_path() const { return temporary_; }
  /// The temporary's descriptor (-1 after close()).
  int fd() const { return fd_; }
  /// Closes the descriptor; false on an error (the data may not have reached the file).
  bool close();
  /// Closes and renames the temporary over `path`. Throws Error naming `path` on failure.
  void commit();

 private:
  std::string path_, temporary_;
  int fd_ = -1;
  bool committed_ = false;
};

}  // namespace stride::host
