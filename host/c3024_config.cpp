#include "stride/host/c3024_config.h"

#include <yaml-cpp/yaml.h>

#include <climits>

#include "stride/host/error.h"
#include "stride/host/file_io.h"
#include "stride/host/yaml_text.h"

namespace stride::host {
namespace {

// KEY of SECTION in the file at `path`.
template <typename T>
T number(const YAML::Node& section, const char* key, const std::string& path,
         const std::string& section_name, T low, T high) {
  const std::string where = path + ": " + section_name;
  const YAML::Node node = section[key];
  if (!node) throw Error(where + ": missing key '" + key + "'");
  const long long value = yaml_integer(node, path, section_name + "." + key, LLONG_MIN, LLONG_MAX);
  if (value < static_cast<long long>(low) || value > static_cast<long long>(high)) {
    throw Error(where + ": '" + key + "' = " + std::to_string(value) + " is outside [" +
                std::to_string(low) + ", " + std::to_string(high) + "]");
  }
  return static_cast<T>(value);
}

std::uint8_t code_or_none(const YAML::Node& section, const char* key, const std::string& path,
                          const std::string& section_name) {
  const YAML::Node node = section[key];
  if (!node || (node.IsScalar() && node.Scalar() == "none")) return hal::c3024::kNoMotionCode;
  return number<std::uint8_t>(section, key, path, section_name, 0, 254);
}

}  // namespace

hal::c3024::LinkKind parse_link_kind(const std::string& name, const std::string& where) {
  if (name == "motion_code" || name == "motion-code") return hal::c3024::LinkKind::kMotionCode;
  if (name == "streaming") return hal::c3024::LinkKind::kStreaming;
  throw Error(where + ": link '" + name + "' is neither motion_code nor streaming");
}

const char* link_kind_name(hal::c3024::LinkKind kind) {
  return kind == hal::c3024::LinkKind::kStreaming ? "streaming" : "motion_code";
}

C3024Settings load_c3024_settings(const std::string& path, const std::string& link_override) {
  return parse_c3024_settings(read_file(path), path, link_override);
}

C3024Settings parse_c3024_settings(const std::string& text, const std::string& path,
                                   const std::string& link_override) {
  return yaml_guarded(path, [&] {
    const YAML::Node root = parse_yaml_text(text, path);
    if (!root.IsMap()) throw Error(path + ": expected a mapping at the top");
    C3024Settings settings;
    if (root["device"]) settings.device = yaml_string(root["device"], path, "device");
    std::string link = link_override;
    if (link.empty()) {
      if (!root["link"]) throw Error(path + ": missing key 'link'");
      link = yaml_string(root["link"], path, "link");
    }
    auto& c = settings.link;
    c.kind = parse_link_kind(link, path);
    const char* section_name =
        c.kind == hal::c3024::LinkKind::kStreaming ? "streaming" : "motion_code";
    const YAML::Node section = root[section_name];
    const std::string where = path + ": " + section_name;
    if (!section || !section.IsMap())
      throw Error(path + ": missing section '" + section_name + "'");
    c.baud = number<std::uint32_t>(section, "baud", path, section_name, 1200, 1000000);
    c.reply_timeout_ms =
        number<std::uint32_t>(section, "reply_timeout_ms", path, section_name, 1, 10000);
    c.write_timeout_ms =
        number<std::uint32_t>(section, "write_timeout_ms", path, section_name, 1, 10000);
    c.retries = number<std::uint8_t>(section, "retries", path, section_name, 0, 10);
    if (c.kind == hal::c3024::LinkKind::kMotionCode) {
      c.max_motion_code = number<std::uint8_t>(section, "max_code", path, section_name, 0, 254);
      c.torque_on_code = code_or_none(section, "torque_on_code", path, section_name);
      c.torque_off_code = code_or_none(section, "torque_off_code", path, section_name);
    }
    if (!hal::c3024::valid(c)) {
      throw Error(where + ": baud " + std::to_string(c.baud) +
                  " is not a standard rate (1200 ... 1000000)");
    }
    return settings;
  });
}

}  // namespace stride::host
