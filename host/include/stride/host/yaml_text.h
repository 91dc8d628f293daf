// The one way host loaders turn YAML text into a node and read its values: a syntax error
// becomes a single Error line "WHERE: not valid YAML (line N): what", and a value of the wrong
// type or out of range "WHERE: KEY: what is wrong" with the key's path (colors[2].kind).
// Header-only, so libraries that use only cli.h's headers (the simulator's track model) can
// share it.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>
#include <string>

#include "stride/host/error.h"

namespace stride::host {

/// Parses `text`; `where` (usually the file name) starts the error message.
inline YAML::Node parse_yaml_text(const std::string& text, const std::string& where) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(where + ": not valid YAML (line " + std::to_string(e.mark.line + 1) +
                "): " + e.msg);
  }
}

/// Runs `read` (a loader's walk over its parsed file) and returns what it returns. A yaml-cpp
/// exception that gets through it (a key looked up in a scalar, say) becomes the Error
/// "WHERE: line N: what", so no loader lets one out without the file's name.
template <class Read>
auto yaml_guarded(const std::string& where, Read&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const YAML::Exception& e) {
    throw Error(where + ": line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

/// Throws "WHERE: KEY: what" ("WHERE: what" when `key` is empty).
[[noreturn]] inline void yaml_fail(const std::string& where, const std::string& key,
                                   const std::string& what) {
  throw Error(where + ": " + (key.empty() ? std::string() : key + ": ") + what);
}

/// What a node is, for messages: its text in quotes, or "a list", "a mapping", "nothing".
inline std::string yaml_shown(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "'" + node.Scalar() + "'";
}

/// A scalar's text; a list, mapping or missing value is refused naming the key.
inline std::string yaml_string(const YAML::Node& node, const std::string& where,
                               const std::string& key) {
  if (!node.IsDefined() || node.IsNull()) yaml_fail(where, key, "missing");
  if (!node.IsScalar()) yaml_fail(where, key, "expected a text, got " + yaml_shown(node));
  return node.Scalar();
}

/// A mapping key's text (a key that is a list or a mapping is refused); `parent` is the path
/// of the mapping, the result the key alone.
inline std::string yaml_key(const YAML::Node& key, const std::string& where,
                            const std::string& parent) {
  if (!key.IsScalar()) yaml_fail(where, parent, "a key is " + yaml_shown(key) + ", not a name");
  return key.Scalar();
}

/// `parent.key`, or `key` at the top.
inline std::string yaml_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

/// A finite number (yaml-cpp's reading: 1e3, .nan and .inf are numbers, and refused here as
/// not finite), in [min, max].
inline double yaml_number(const YAML::Node& node, const std::string& where, const std::string& key,
                          double min = -HUGE_VAL, double max = HUGE_VAL) {
  if (!node.IsDefined() || node.IsNull()) yaml_fail(where, key, "missing");
  double value = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value)) {
    yaml_fail(where, key, yaml_shown(node) + " is not a number");
  }
  if (!std::isfinite(value)) yaml_fail(where, key, yaml_shown(node) + " is not a finite number");
  if (!(value >= min && value <= max)) {
    std::ostringstream range;
    range << node.Scalar() << " is out of range [" << min << ", " << max << "]";
    yaml_fail(where, key, range.str());
  }
  return value;
}

/// An integer in [min, max]: digits that overflow 64 bits are refused, not wrapped; a number
/// with a zero fraction (20.0) counts as the integer it equals.
inline long long yaml_integer(const YAML::Node& node, const std::string& where,
                              const std::string& key, long long min, long long max) {
  if (!node.IsDefined() || node.IsNull()) yaml_fail(where, key, "missing");
  long long value = 0;
  double real = 0.0;
  if (!node.IsScalar()) yaml_fail(where, key, yaml_shown(node) + " is not an integer");
  if (!YAML::convert<long long>::decode(node, value)) {
    // 2^63 bounds the doubles that convert to a long long exactly.
    if (!YAML::convert<double>::decode(node, real) || !std::isfinite(real) ||
        std::floor(real) != real || std::fabs(real) >= 9.2e18) {
      yaml_fail(where, key, yaml_shown(node) + " is not an integer");
    }
    value = static_cast<long long>(real);
  }
  if (value < min || value > max) {
    yaml_fail(where, key,
              node.Scalar() + " is out of range [" + std::to_string(min) + ", " +
                  std::to_string(max) + "]");
  }
  return value;
}

}  // namespace stride::host
