// Host loader of data/hal/c3024.yaml into the core's c3024::LinkConfig.
#pragma once

#include <string>

#include "stride/hal/c3024/link_config.h"

namespace stride::host {

/// What the YAML file says: the device path and the selected link's settings.
struct C3024Settings {
  std::string device;
  hal::c3024::LinkConfig link;
};

/// Reads `path`. `link_override` ("", "motion_code" or "streaming") replaces the file's `link`.
/// Throws Error naming the file and the key on any problem.
C3024Settings load_c3024_settings(const std::string& path, const std::string& link_override = "");

/// As load_c3024_settings, from the file's text (`path` names it in errors).
C3024Settings parse_c3024_settings(const std::string& text, const std::string& path,
                                   const std::string& link_override = "");

/// Parses "motion_code" / "streaming" (also "motion-code"); throws Error otherwise.
hal::c3024::LinkKind parse_link_kind(const std::string& name, const std::string& where);

/// "motion_code" or "streaming".
const char* link_kind_name(hal::c3024::LinkKind kind);

}  // namespace stride::host
