// The one way host loaders turn YAML text into a node: a syntax error becomes a single
// Error line "WHERE: not valid YAML (line N): what". Header-only, so libraries that use
// only cli.h's headers (the simulator's track model) can share it.
#pragma once

#include <yaml-cpp/yaml.h>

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

}  // namespace stride::host
