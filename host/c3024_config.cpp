#include "stride/host/c3024_config.h"

#include <yaml-cpp/yaml.h>

#include "stride/host/error.h"

namespace stride::host {
namespace {

template <typename T>
T number(const YAML::Node& section, const char* key, const std::string& where, T low, T high) {
  const YAML::Node node = section[key];
  if (!node) throw Error(where + ": missing key '" + key + "'");
  long long value = 0;
  try {
    value = node.as<long long>();
  } catch (const YAML::Exception&) {
    throw Error(where + ": '" + key + "' must be an integer");
  }
  if (value < static_cast<long long>(low) || value > static_cast<long long>(high)) {
    throw Error(where + ": '" + key + "' = " + std::to_string(value) + " is outside [" +
                std::to_string(low) + ", " + std::to_string(high) + "]");
  }
  return static_cast<T>(value);
}

std::uint8_t code_or_none(const YAML::Node& section, const char* key, const std::string& where) {
  const YAML::Node node = section[key];
  if (!node || (node.IsScalar() && node.Scalar() == "none")) return hal::c3024::kNoMotionCode;
  return number<std::uint8_t>(section, key, where, 0, 254);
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
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw Error(path + ": cannot read file");
  } catch (const YAML::Exception& e) {
    throw Error(path + ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw Error(path + ": expected a mapping at the top");
  C3024Settings settings;
  if (root["device"]) settings.device = root["device"].as<std::string>();
  std::string link = link_override;
  if (link.empty()) {
    if (!root["link"]) throw Error(path + ": missing key 'link'");
    link = root["link"].as<std::string>();
  }
  auto& c = settings.link;
  c.kind = parse_link_kind(link, path);
  const char* section_name =
      c.kind == hal::c3024::LinkKind::kStreaming ? "streaming" : "motion_code";
  const YAML::Node section = root[section_name];
  const std::string where = path + ": " + section_name;
  if (!section || !section.IsMap()) throw Error(path + ": missing section '" + section_name + "'");
  c.baud = number<std::uint32_t>(section, "baud", where, 1200, 1000000);
  c.reply_timeout_ms = number<std::uint32_t>(section, "reply_timeout_ms", where, 1, 10000);
  c.write_timeout_ms = number<std::uint32_t>(section, "write_timeout_ms", where, 1, 10000);
  c.retries = number<std::uint8_t>(section, "retries", where, 0, 10);
  if (c.kind == hal::c3024::LinkKind::kMotionCode) {
    c.max_motion_code = number<std::uint8_t>(section, "max_code", where, 0, 254);
    c.torque_on_code = code_or_none(section, "torque_on_code", where);
    c.torque_off_code = code_or_none(section, "torque_off_code", where);
  }
  if (!hal::c3024::valid(c)) {
    throw Error(where + ": baud " + std::to_string(c.baud) +
                " is not a standard rate (1200 ... 1000000)");
  }
  return settings;
}

}  // namespace stride::host
