#include "stride/host/servo_file.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "stride/host/error.h"
#include "stride/host/file_io.h"
#include "stride/host/yaml_text.h"
#include "stride/math/se2.h"

namespace stride::host {
namespace {

constexpr double kRadPerDeg = math::kPiDouble / 180.0;

YAML::Node load_yaml_file(const std::string& path) {
  return parse_yaml_text(read_file(path), path);
}

// Every key of `node` must be one of `known`.
void refuse_unknown(const YAML::Node& node, const std::string& where,
                    const std::set<std::string>& known) {
  for (const auto& entry : node) {
    const std::string key = yaml_key(entry.first, where, "");
    if (known.count(key) == 0) throw Error(where + ": " + key + ": unknown key");
  }
}

enum class Sign { kPositive, kNonNegative };

// A number with its source: `key: {value: X, source: "..."}`, X finite and of the given sign.
double sourced(const YAML::Node& parent, const std::string& key, const std::string& where,
               Sign sign) {
  const YAML::Node node = parent[key];
  if (!node) throw Error(where + ": missing key '" + key + "'");
  if (!node.IsMap() || !node["value"] || !node["source"]) {
    throw Error(where + ": " + key + ": expected {value: NUMBER, source: TEXT}");
  }
  refuse_unknown(node, where + ": " + key, {"value", "source"});
  const YAML::Node source = node["source"];
  if (!source.IsScalar() || source.Scalar().empty()) {
    throw Error(where + ": " + key +
                ".source: must name where the value comes from, or say "
                "'estimate: why'");
  }
  const double v = yaml_number(node["value"], where, key + ".value");
  if (sign == Sign::kPositive && !(v > 0.0)) {
    throw Error(where + ": " + key + ".value: must be positive");
  }
  if (!(v >= 0.0)) throw Error(where + ": " + key + ".value: must not be negative");
  return v;
}

ServoRating read_rating(const YAML::Node& node, const std::string& where) {
  if (!node.IsMap()) throw Error(where + ": expected a mapping");
  refuse_unknown(node, where,
                 {"voltage_v", "stall_torque_nm", "no_load_speed_rad_s", "stall_current_a"});
  ServoRating r;
  r.voltage_v = sourced(node, "voltage_v", where, Sign::kPositive);
  r.stall_torque_nm = sourced(node, "stall_torque_nm", where, Sign::kPositive);
  r.no_load_speed_rad_s = sourced(node, "no_load_speed_rad_s", where, Sign::kPositive);
  r.stall_current_a = sourced(node, "stall_current_a", where, Sign::kPositive);
  return r;
}

ServoSpec read_servo(const YAML::Node& root, const std::string& where) {
  if (!root.IsMap()) throw Error(where + ": expected a mapping at the top");
  refuse_unknown(root, where,
                 {"model", "ratings", "proportional_band_deg", "dead_band_deg", "backlash_deg",
                  "rotor_inertia_kg_m2", "friction_nm", "idle_current_a"});
  ServoSpec spec;
  spec.source = where;
  const YAML::Node model = root["model"];
  if (!model) throw Error(where + ": missing key 'model'");
  if (!model.IsScalar() || model.Scalar().empty()) throw Error(where + ": model: must be a name");
  spec.model = model.Scalar();
  const YAML::Node ratings = root["ratings"];
  if (!ratings) throw Error(where + ": missing key 'ratings'");
  if (!ratings.IsSequence() || ratings.size() == 0) {
    throw Error(where + ": ratings: expected a list of at least one rating");
  }
  for (std::size_t i = 0; i < ratings.size(); ++i) {
    const std::string at = where + ": ratings[" + std::to_string(i) + "]";
    spec.ratings.push_back(read_rating(ratings[i], at));
    if (i > 0 && !(spec.ratings[i].voltage_v > spec.ratings[i - 1].voltage_v)) {
      throw Error(at + ": voltage_v: ratings must be listed by rising voltage");
    }
  }
  spec.proportional_band_rad =
      kRadPerDeg * sourced(root, "proportional_band_deg", where, Sign::kPositive);
  spec.dead_band_rad = kRadPerDeg * sourced(root, "dead_band_deg", where, Sign::kNonNegative);
  spec.backlash_rad = kRadPerDeg * sourced(root, "backlash_deg", where, Sign::kNonNegative);
  spec.rotor_inertia_kg_m2 = sourced(root, "rotor_inertia_kg_m2", where, Sign::kNonNegative);
  spec.friction_nm = sourced(root, "friction_nm", where, Sign::kNonNegative);
  spec.idle_current_a = sourced(root, "idle_current_a", where, Sign::kNonNegative);
  if (!(spec.dead_band_rad < spec.proportional_band_rad)) {
    throw Error(where + ": dead_band_deg: must be below proportional_band_deg");
  }
  return spec;
}

// A servo file named in a side file: a bare name in `servo_dir`, else relative to the side file.
std::string servo_path(const std::string& name, const std::string& side_file,
                       const std::string& servo_dir) {
  const bool bare = name.find('/') == std::string::npos &&
                    (name.size() < 5 || name.compare(name.size() - 5, 5, ".yaml") != 0);
  if (bare) return servo_dir + "/" + name + ".yaml";
  const std::filesystem::path p(name);
  if (p.is_absolute()) return name;
  return (std::filesystem::path(side_file).parent_path() / p).string();
}

// The servo file that `node` (at `where` in the side file) names; its errors say where.
ServoSpec named_servo(const YAML::Node& node, const std::string& where,
                      const std::string& side_file, const std::string& servo_dir) {
  if (!node.IsScalar() || node.Scalar().empty()) throw Error(where + ": must name a servo file");
  try {
    return load_servo_file(servo_path(node.Scalar(), side_file, servo_dir));
  } catch (const Error& e) {
    throw Error(where + ": " + e.what());
  }
}

// A plain number of the battery section, finite and positive.
double positive(const YAML::Node& section, const char* key, const std::string& where) {
  const YAML::Node node = section[key];
  if (!node) throw Error(where + ": missing key '" + std::string(key) + "'");
  const double v = yaml_number(node, where, key);
  if (!(v > 0.0)) throw Error(where + ": " + key + ": must be a positive finite number");
  return v;
}

BatterySpec read_battery(const YAML::Node& node, const std::string& where) {
  if (!node.IsMap()) throw Error(where + ": expected a mapping");
  refuse_unknown(node, where, {"cells", "capacity_ah", "internal_resistance_ohm"});
  BatterySpec b;
  const double cells = positive(node, "cells", where);
  if (cells != std::floor(cells) || cells > 24) {
    throw Error(where + ": cells: must be a whole number 1..24");
  }
  b.cells = static_cast<int>(cells);
  b.capacity_ah = positive(node, "capacity_ah", where);
  b.internal_resistance_ohm = positive(node, "internal_resistance_ohm", where);
  return b;
}

}  // namespace

ServoSpec parse_servo_file(const std::string& text, const std::string& where) {
  return yaml_guarded(where, [&] { return read_servo(parse_yaml_text(text, where), where); });
}

ServoSpec load_servo_file(const std::string& path) {
  return yaml_guarded(path, [&] { return read_servo(load_yaml_file(path), path); });
}

std::string robot_servos_path(const std::string& urdf_path) {
  std::filesystem::path p(urdf_path);
  p.replace_extension(".servos.yaml");
  return p.string();
}

RobotServos load_robot_servos(const std::string& path, const std::string& servo_dir) {
  return yaml_guarded(path, [&] {
    const YAML::Node root = load_yaml_file(path);
    if (!root.IsMap()) throw Error(path + ": expected a mapping at the top");
    refuse_unknown(root, path, {"servo", "joints", "battery"});
    RobotServos robot;
    robot.source = path;
    if (!root["servo"]) throw Error(path + ": missing key 'servo'");
    robot.default_servo = named_servo(root["servo"], path + ": servo", path, servo_dir);
    if (const YAML::Node joints = root["joints"]) {
      if (!joints.IsMap()) throw Error(path + ": joints: expected a mapping joint -> servo");
      for (const auto& entry : joints) {
        const std::string joint = yaml_key(entry.first, path, "joints");
        robot.joint_servos.emplace_back(
            joint, named_servo(entry.second, path + ": joints." + joint, path, servo_dir));
      }
    }
    if (const YAML::Node battery = root["battery"]) {
      robot.battery = read_battery(battery, path + ": battery");
    }
    return robot;
  });
}

}  // namespace stride::host
