#include "stride/host/joint_map.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>

#include "stride/host/error.h"
#include "stride/host/file_io.h"
#include "stride/host/yaml_text.h"
#include "stride/math/se2.h"

namespace stride::host {
namespace {

// The gait's joint called `name`, kNumJoints when there is none.
std::size_t joint_index(const std::string& name) {
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    if (name == kJointNames[j]) return j;
  }
  return kNumJoints;
}

JointBinding read_binding(const YAML::Node& node, const std::string& where,
                          const std::string& key) {
  if (!node.IsMap()) yaml_fail(where, key, "expected {urdf: NAME, sign: 1|-1, offset_rad: X}");
  for (const auto& entry : node) {
    const std::string field = yaml_key(entry.first, where, key);
    if (field != "urdf" && field != "sign" && field != "offset_rad") {
      yaml_fail(where, key + "." + field, "unknown key (urdf, sign, offset_rad)");
    }
  }
  JointBinding b;
  b.urdf_joint = yaml_string(node["urdf"], where, key + ".urdf");
  if (b.urdf_joint.empty()) yaml_fail(where, key + ".urdf", "empty");
  if (node["sign"]) {
    b.sign = yaml_number(node["sign"], where, key + ".sign");
    if (b.sign != 1.0 && b.sign != -1.0) yaml_fail(where, key + ".sign", "must be 1 or -1");
  }
  if (node["offset_rad"]) {
    b.offset_rad = yaml_number(node["offset_rad"], where, key + ".offset_rad", -math::kPiDouble,
                               math::kPiDouble);
  }
  return b;
}

JointMap read_map(const YAML::Node& root, const std::string& where) {
  if (!root.IsMap()) yaml_fail(where, "", "expected a mapping at the top");
  for (const auto& entry : root) {
    const std::string key = yaml_key(entry.first, where, "");
    // gait: the robot's defaults for stride-gait generate (robot_defaults.h).
    if (key != "joints" && key != "gait") yaml_fail(where, key, "unknown key (joints, gait)");
  }
  const YAML::Node joints = root["joints"];
  if (!joints) yaml_fail(where, "joints", "missing");
  if (!joints.IsMap()) yaml_fail(where, "joints", "expected a mapping joint -> {urdf, ...}");
  JointMap map;
  map.source = where;
  for (const auto& entry : joints) {
    const std::string name = yaml_key(entry.first, where, "joints");
    const std::string key = "joints." + name;
    const std::size_t j = joint_index(name);
    if (j == kNumJoints) yaml_fail(where, key, "not one of the gait's joints (docs/formats.md)");
    if (has_joint(map.joints, j)) yaml_fail(where, key, "listed twice");
    const JointBinding binding = read_binding(entry.second, where, key);
    for (std::size_t other = 0; other < kNumJoints; ++other) {
      if (has_joint(map.joints, other) && map.bindings[other].urdf_joint == binding.urdf_joint) {
        yaml_fail(where, key + ".urdf",
                  "'" + binding.urdf_joint + "' already plays " + kJointNames[other]);
      }
    }
    map.bindings[j] = binding;
    map.joints |= JointSet{1} << j;
  }
  for (std::size_t j = 0; j < kNumLegJoints; ++j) {
    if (!has_joint(map.joints, j)) {
      yaml_fail(where, std::string("joints.") + kJointNames[j],
                "missing (every leg joint needs a URDF joint)");
    }
  }
  return map;
}

// `names` of the joints in `set`, for messages.
std::string joint_names(JointSet set) {
  std::string names;
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    if (has_joint(set, j)) names += (names.empty() ? "" : ", ") + std::string(kJointNames[j]);
  }
  return names;
}

}  // namespace

std::string robot_file_path(const std::string& urdf_path) {
  std::filesystem::path p(urdf_path);
  p.replace_extension(".robot.yaml");
  return p.string();
}

JointMap parse_joint_map(const std::string& text, const std::string& where) {
  return yaml_guarded(where, [&] { return read_map(parse_yaml_text(text, where), where); });
}

JointMap load_joint_map(const std::string& path) { return parse_joint_map(read_file(path), path); }

void apply_joint_map(const JointMap& map, UrdfRobot& urdf) {
  std::array<int, kNumJoints> mapped{};
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    mapped[j] = -1;
    if (!has_joint(map.joints, j)) continue;
    const JointBinding& b = map.bindings[j];
    const std::string key = std::string("joints.") + kJointNames[j] + ".urdf";
    mapped[j] = urdf.find_joint(b.urdf_joint);
    if (mapped[j] < 0)
      yaml_fail(map.source, key, urdf.source + " has no joint '" + b.urdf_joint + "'");
    const UrdfJoint& joint = urdf.joints[static_cast<std::size_t>(mapped[j])];
    if (joint.type != UrdfJoint::Type::kRevolute && joint.type != UrdfJoint::Type::kContinuous) {
      yaml_fail(map.source, key, "'" + b.urdf_joint + "' in " + urdf.source + " does not turn");
    }
  }
  for (std::size_t i = 0; i < urdf.joints.size(); ++i) {
    const std::size_t j = joint_index(urdf.joints[i].name);
    if (j < kNumJoints && mapped[j] != static_cast<int>(i)) {
      yaml_fail(map.source, std::string("joints.") + kJointNames[j],
                urdf.source + "'s joint '" + urdf.joints[i].name +
                    "' carries the gait's name but does not play it");
    }
  }
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    if (mapped[j] < 0) continue;
    const JointBinding& b = map.bindings[j];
    UrdfJoint& joint = urdf.joints[static_cast<std::size_t>(mapped[j])];
    joint.name = kJointNames[j];
    // origin * R(axis, sign * q + offset) = (origin * R(axis, offset)) * R(sign * axis, q).
    if (b.offset_rad != 0.0) {
      joint.origin.rotate(Eigen::AngleAxisd(b.offset_rad, joint.axis.normalized()));
    }
    joint.axis *= b.sign;
    const double lower = b.sign * (joint.lower_rad - b.offset_rad);
    const double upper = b.sign * (joint.upper_rad - b.offset_rad);
    joint.lower_rad = std::fmin(lower, upper);
    joint.upper_rad = std::fmax(lower, upper);
  }
}

void check_library_robot(const gait::MotionLibrary& library, const std::string& library_path,
                         const gait::RobotModel& model, const std::string& robot_name,
                         const std::string& robot_path) {
  if (!gait::name_equals(library.robot, robot_name.c_str())) {
    throw Error(library_path + ": is for robot '" + library.robot.data() + "', not " + robot_path +
                "'s '" + robot_name + "'");
  }
  if (library.joints != model.joints) {
    const JointSet missing = library.joints & ~model.joints;
    throw Error(library_path + ": drives joints " + joint_names(library.joints) + "; " +
                robot_path + " has " + joint_names(model.joints) +
                (missing != 0u ? " (lacks " + joint_names(missing) + ")" : std::string()));
  }
}

}  // namespace stride::host
