#include "stride/host/motion_library.h"

#include <yaml-cpp/yaml.h>

#include <array>
#include <charconv>
#include <cmath>
#include <iterator>
#include <sstream>

#include "stride/host/cli.h"
#include "stride/host/file_io.h"
#include "stride/host/yaml_text.h"
#include "stride/math/se2.h"

namespace stride::host {

namespace {

using math::kPiDouble;
constexpr double kTimeTolerance_s = 1e-4;

double read_number(const YAML::Node& node, const std::string& source, const std::string& field) {
  return yaml_number(node, source, field);
}

// Within float's range, so the narrowing keeps the value finite.
float read_float(const YAML::Node& node, const std::string& source, const std::string& field) {
  return static_cast<float>(yaml_number(node, source, field, -1e30, 1e30));
}

std::string read_string(const YAML::Node& node, const std::string& source,
                        const std::string& field) {
  return yaml_string(node, source, field);
}

void read_name(gait::Name& name, const YAML::Node& node, const std::string& source,
               const std::string& field) {
  const std::string text = read_string(node, source, field);
  if (text.empty()) yaml_fail(source, field, "empty");
  if (!ok(gait::set_name(name, text.c_str()))) {
    yaml_fail(
        source, field,
        "longer than " + std::to_string(gait::kMaxNameLength) + " characters: '" + text + "'");
  }
}

// Column order of the keyframes' q_rad: column c holds joint order.joint[c]; `count` columns.
// Without a list, every joint in stride/joints.h's order.
struct JointOrder {
  std::array<std::size_t, kNumJoints> joint{};
  std::size_t count = kNumJoints;
  JointSet joints = kAllJoints;
};

JointOrder read_joint_order(const YAML::Node& node, const std::string& source) {
  JointOrder order;
  for (std::size_t j = 0; j < kNumJoints; ++j) order.joint[j] = j;
  if (!node || node.IsNull()) return order;
  if (!node.IsSequence()) yaml_fail(source, "joints", "expected a list of joint names");
  if (node.size() < kNumLegJoints || node.size() > kNumJoints) {
    yaml_fail(source, "joints",
              "expected " + std::to_string(kNumLegJoints) + " to " + std::to_string(kNumJoints) +
                  " names, got " + std::to_string(node.size()));
  }
  order.count = node.size();
  order.joints = 0;
  for (std::size_t c = 0; c < order.count; ++c) {
    const std::string field = "joints[" + std::to_string(c) + "]";
    const std::string name = read_string(node[c], source, field);
    std::size_t joint = kNumJoints;
    for (std::size_t j = 0; j < kNumJoints; ++j) {
      if (name == kJointNames[j]) joint = j;
    }
    if (joint == kNumJoints) yaml_fail(source, field, "unknown joint '" + name + "'");
    if (has_joint(order.joints, joint)) {
      yaml_fail(source, field, "joint '" + name + "' listed twice");
    }
    order.joints |= JointSet{1} << joint;
    order.joint[c] = joint;
  }
  for (std::size_t j = 0; j < kNumLegJoints; ++j) {
    if (!has_joint(order.joints, j)) {
      yaml_fail(source, "joints", std::string("leg joint '") + kJointNames[j] + "' missing");
    }
  }
  return order;
}

// The `chain:` key's values, indexed by gait::Chain.
constexpr const char* kChainNames[] = {"stand", "start", "walk", "stop"};

gait::Chain read_chain(const YAML::Node& node, const std::string& source, const std::string& at) {
  if (!node || node.IsNull()) return gait::Chain::kStand;
  const std::string text = read_string(node, source, at);
  for (std::size_t c = 0; c < std::size(kChainNames); ++c) {
    if (text == kChainNames[c]) return static_cast<gait::Chain>(c);
  }
  yaml_fail(source, at, "expected stand, start, walk or stop, got '" + text + "'");
}

gait::Displacement read_displacement(const YAML::Node& node, const std::string& source,
                                     const std::string& at) {
  if (!node.IsMap()) yaml_fail(source, at, "expected {dx, dy, dtheta_deg}");
  gait::Displacement d;
  d.dx_m = read_float(node["dx"], source, at + ".dx");
  d.dy_m = read_float(node["dy"], source, at + ".dy");
  d.dtheta_rad = static_cast<float>(read_number(node["dtheta_deg"], source, at + ".dtheta_deg") *
                                    kPiDouble / 180.0);
  return d;
}

void read_motion(gait::Motion& motion, const YAML::Node& node, const std::string& source,
                 const std::string& at, const JointOrder& order) {
  if (!node.IsMap()) yaml_fail(source, at, "expected a map");
  read_name(motion.name, node["name"], source, at + ".name");
  motion.chain = read_chain(node["chain"], source, at + ".chain");
  const double duration_s = read_number(node["duration_s"], source, at + ".duration_s");
  if (!(duration_s > 0.0)) yaml_fail(source, at + ".duration_s", "must be > 0");
  motion.duration_s = static_cast<float>(duration_s);

  const YAML::Node displacement = node["displacement"];
  if (!displacement || displacement.IsNull()) yaml_fail(source, at + ".displacement", "missing");
  motion.displacement = read_displacement(displacement, source, at + ".displacement");
  const YAML::Node measured = node["measured"];
  motion.has_measured = measured && !measured.IsNull();
  if (motion.has_measured) motion.measured = read_displacement(measured, source, at + ".measured");

  const YAML::Node energy = node["energy"];
  if (!energy || energy.IsNull()) {
    motion.has_energy = false;
    motion.energy = 0.0f;
  } else {
    motion.has_energy = true;
    motion.energy = read_float(energy, source, at + ".energy");
  }

  const YAML::Node keyframes = node["keyframes"];
  const std::string kf_at = at + ".keyframes";
  if (!keyframes || keyframes.IsNull()) yaml_fail(source, kf_at, "missing");
  if (!keyframes.IsSequence() || keyframes.size() == 0) {
    yaml_fail(source, kf_at, "expected a non-empty list of {t, q_rad}");
  }
  if (keyframes.size() > config::kMaxKeyframes) {
    yaml_fail(source, kf_at,
              std::to_string(keyframes.size()) + " keyframes, more than the capacity " +
                  std::to_string(config::kMaxKeyframes));
  }
  motion.keyframe_count = 0;
  for (std::size_t k = 0; k < keyframes.size(); ++k) {
    const std::string f_at = kf_at + "[" + std::to_string(k) + "]";
    const YAML::Node frame = keyframes[k];
    if (!frame.IsMap()) yaml_fail(source, f_at, "expected {t, q_rad}");
    gait::Keyframe keyframe;
    const double t = read_number(frame["t"], source, f_at + ".t");
    keyframe.time_s = static_cast<float>(t);
    if (k == 0 && std::fabs(t) > kTimeTolerance_s) yaml_fail(source, f_at + ".t", "must be 0");
    if (k > 0 && !(keyframe.time_s > motion.keyframes[k - 1].time_s)) {
      yaml_fail(source, f_at + ".t", "not after the previous keyframe's time");
    }
    const YAML::Node q = frame["q_rad"];
    if (!q || q.IsNull()) yaml_fail(source, f_at + ".q_rad", "missing");
    if (!q.IsSequence() || q.size() != order.count) {
      yaml_fail(source, f_at + ".q_rad",
                "expected " + std::to_string(order.count) + " numbers, got " +
                    (q.IsSequence() ? std::to_string(q.size()) : std::string("a non-list")));
    }
    for (std::size_t c = 0; c < order.count; ++c) {
      keyframe.angle_rad[order.joint[c]] =
          read_float(q[c], source, f_at + ".q_rad[" + std::to_string(c) + "]");
    }
    if (!ok(gait::add_keyframe(motion, keyframe))) yaml_fail(source, f_at, "rejected");
  }
  const double last_s = motion.keyframes[motion.keyframe_count - 1].time_s;
  if (std::fabs(last_s - duration_s) > kTimeTolerance_s) {
    yaml_fail(source, kf_at,
              "last keyframe at t = " + std::to_string(last_s) +
                  " s, not at duration_s = " + std::to_string(duration_s) + " s");
  }
  if (!ok(gait::validate(motion))) yaml_fail(source, at, "invalid motion");
}

// Shortest text that reads back as the same float ("0.02", not "0.0199999996").
std::string number(float value) {
  if (value == 0.0f) return "0";  // also -0
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

void write_displacement(YAML::Emitter& out, const gait::Displacement& d) {
  out << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "dx" << YAML::Value << number(d.dx_m);
  out << YAML::Key << "dy" << YAML::Value << number(d.dy_m);
  out << YAML::Key << "dtheta_deg" << YAML::Value
      << number(static_cast<float>(static_cast<double>(d.dtheta_rad) * 180.0 / kPiDouble));
  out << YAML::EndMap;
}

}  // namespace

std::unique_ptr<gait::MotionLibrary> parse_motion_library(const std::string& yaml_text,
                                                          const std::string& source) {
  return yaml_guarded(source, [&] {
    const YAML::Node root = parse_yaml_text(yaml_text, source);
    if (!root.IsMap()) throw Error(source + ": not a motion library (expected a YAML map)");
    auto library = std::make_unique<gait::MotionLibrary>();
    read_name(library->robot, root["robot"], source, "robot");
    const JointOrder order = read_joint_order(root["joints"], source);
    library->joints = order.joints;
    const YAML::Node motions = root["motions"];
    if (!motions || motions.IsNull()) yaml_fail(source, "motions", "missing");
    if (!motions.IsSequence()) yaml_fail(source, "motions", "expected a list");
    if (motions.size() > config::kMaxMotions) {
      yaml_fail(source, "motions",
                std::to_string(motions.size()) + " motions, more than the capacity " +
                    std::to_string(config::kMaxMotions));
    }
    for (std::size_t i = 0; i < motions.size(); ++i) {
      const std::string at = "motions[" + std::to_string(i) + "]";
      gait::Motion& motion = library->motions[i];
      read_motion(motion, motions[i], source, at, order);
      if (gait::find_motion(*library, motion.name.data()) != nullptr) {
        yaml_fail(source, at + ".name",
                  "duplicate motion name '" + std::string(motion.name.data()) + "'");
      }
      library->count = i + 1;
    }
    return library;
  });
}

std::unique_ptr<gait::MotionLibrary> load_motion_library(const std::string& path) {
  return parse_motion_library(read_file(path), path);
}

std::string motion_library_to_yaml(const gait::MotionLibrary& library) {
  if (library.count > library.motions.size()) {
    throw Error("motion library: count exceeds capacity");
  }
  YAML::Emitter out;
  out.SetNullFormat(YAML::LowerNull);
  out << YAML::BeginMap;
  out << YAML::Key << "robot" << YAML::Value << library.robot.data();
  out << YAML::Key << "joints" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    if (has_joint(library.joints, j)) out << kJointNames[j];
  }
  out << YAML::EndSeq << YAML::Comment("column order of every keyframe's q_rad");
  out << YAML::Key << "motions" << YAML::Value << YAML::BeginSeq;
  for (std::size_t i = 0; i < library.count; ++i) {
    const gait::Motion& motion = library.motions[i];
    if (!ok(gait::validate(motion))) {
      throw Error("motion library: motions[" + std::to_string(i) + "] ('" +
                  std::string(motion.name.data()) + "') is invalid");
    }
    out << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << motion.name.data();
    // Standing motions have no key, so a library without walks reads and writes as before.
    if (motion.chain != gait::Chain::kStand) {
      out << YAML::Key << "chain" << YAML::Value
          << kChainNames[static_cast<std::size_t>(motion.chain)];
    }
    out << YAML::Key << "duration_s" << YAML::Value << number(motion.duration_s);
    out << YAML::Key << "displacement" << YAML::Value;
    write_displacement(out, motion.displacement);
    out << YAML::Key << "measured" << YAML::Value;
    if (motion.has_measured) {
      write_displacement(out, motion.measured);
    } else {
      out << YAML::Null << YAML::Comment("not yet measured (stride-sim motion fills it)");
    }
    out << YAML::Key << "energy" << YAML::Value;
    if (motion.has_energy) {
      out << number(motion.energy);
    } else {
      out << YAML::Null << YAML::Comment("not yet measured (stride-sim motion fills it)");
    }
    out << YAML::Key << "keyframes" << YAML::Value << YAML::BeginSeq;
    for (std::size_t k = 0; k < motion.keyframe_count; ++k) {
      const gait::Keyframe& frame = motion.keyframes[k];
      out << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "t" << YAML::Value << number(frame.time_s);
      out << YAML::Key << "q_rad" << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (std::size_t j = 0; j < kNumJoints; ++j) {
        if (has_joint(library.joints, j)) out << number(frame.angle_rad[j]);
      }
      out << YAML::EndSeq << YAML::EndMap;
    }
    out << YAML::EndSeq;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::EndMap;
  if (!out.good()) throw Error("motion library: YAML emitter failed: " + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

const gait::Motion* find_chain_motion(const gait::MotionLibrary& library, gait::Chain chain,
                                      const std::string& path) {
  const gait::Motion* found = nullptr;
  for (std::size_t k = 0; k < library.count; ++k) {
    const gait::Motion& m = library.motions[k];
    if (m.chain != chain) continue;
    if (found != nullptr) {
      throw Error(path +
                  ": two motions of 'chain: " + kChainNames[static_cast<std::size_t>(chain)] +
                  "', '" + found->name.data() + "' and '" + m.name.data() + "'");
    }
    found = &m;
  }
  return found;
}

void save_motion_library(const std::string& path, const gait::MotionLibrary& library) {
  write_file_atomically(path, motion_library_to_yaml(library));
}

}  // namespace stride::host
