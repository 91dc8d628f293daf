// The colour configuration YAML of docs/formats.md, loaded into the core's vision::ColorConfig, and
// written back (stride-vision calibrate). Every problem is one Error naming the file and
// the offending key.
#pragma once

#include <string>
#include <vector>

#include "stride/vision/color_table.h"

namespace stride::host {

/// A loaded colour configuration: the core's view plus the colour names, in config order.
struct ColorConfigFile {
  vision::ColorConfig config;
  std::vector<std::string> names;
  /// Index of colour `name`; throws Error (naming `flag`) when there is none.
  std::size_t index_of(const std::string& name, const std::string& flag) const;
};

/// Parses YAML text; `where` (the file name) prefixes every error. Throws Error.
ColorConfigFile parse_color_config(const std::string& yaml_text, const std::string& where);

/// Reads and parses a colour configuration file. Throws Error.
ColorConfigFile load_color_config(const std::string& path);

/// Builds the core's lookup table of `colors` into `table`. Throws Error naming `where` (the
/// file) when the core rejects the configuration.
void make_color_table(const ColorConfigFile& colors, const std::string& where,
                      vision::ColorTable& table);

/// One `colors:` list entry as YAML (the indented "- name: ..." block).
std::string color_entry_yaml(const std::string& name, const vision::ColorSpec& spec);

}  // namespace stride::host
