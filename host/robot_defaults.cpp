#include "stride/host/robot_defaults.h"

#include <filesystem>

#include "stride/host/data_dir.h"
#include "stride/host/file_io.h"
#include "stride/host/joint_map.h"
#include "stride/host/yaml_text.h"

namespace stride::host {

std::string default_motion_library(const std::string& urdf_path) {
  const std::string name = std::filesystem::path(urdf_path).stem().string();
  const std::string library = data_path("motions/" + name + ".yaml");
  if (!std::filesystem::is_regular_file(library)) {
    throw Error("--library: no motion library for robot " + urdf_path + ": " + library +
                " does not exist (give --library)");
  }
  return library;
}

std::vector<std::pair<std::string, std::string>> robot_gait_defaults(const std::string& urdf_path) {
  const std::string path = robot_file_path(urdf_path);
  std::vector<std::pair<std::string, std::string>> defaults;
  if (!std::filesystem::exists(path)) return defaults;
  const YAML::Node root = parse_yaml_text(read_file(path), path);
  return yaml_guarded(path, [&] {
    const YAML::Node gait = root.IsMap() ? root["gait"] : YAML::Node();
    if (!gait) return defaults;
    if (!gait.IsMap()) yaml_fail(path, "gait", "expected a mapping flag -> value");
    for (const auto& entry : gait) {
      const std::string key = yaml_key(entry.first, path, "gait");
      defaults.emplace_back(key, yaml_string(entry.second, path, "gait." + key));
    }
    return defaults;
  });
}

}  // namespace stride::host
