#include "stride/host/marathon_params.h"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <type_traits>

#include "stride/host/error.h"
#include "stride/host/file_io.h"
#include "stride/host/yaml_text.h"

namespace stride::host {
namespace {

// A number as the message prints it: a float in the fewest digits that read back as the same
// float (0.05, not 0.0500000007), an integer as such, a bool as true/false.
template <class T>
std::string text_of(T value) {
  if constexpr (std::is_same_v<T, bool>) {
    return value ? "true" : "false";
  } else if constexpr (std::is_floating_point_v<T>) {
    std::string text;
    for (int digits = 6; digits <= 9; ++digits) {
      std::ostringstream out;
      out.precision(digits);
      out << value;
      text = out.str();
      if (std::strtof(text.c_str(), nullptr) == value) break;
    }
    return text;
  } else {
    return std::to_string(value);
  }
}

template <class T>
std::string range_text(T min, T max) {
  return "[" + text_of(min) + ", " + text_of(max) + "]";
}

// Reads `node` (a scalar) as a bool, a float or an integer; false when it is not one (wrong
// type, trailing text). Floats go through strtof, which rounds as the compiler rounds the
// defaults' literals; YAML's .nan and .inf are read as such (and refused as not finite).
bool read_scalar(const YAML::Node& node, bool& out) {
  if (!node.IsScalar()) return false;
  const std::string& text = node.Scalar();
  if (text != "true" && text != "false") return false;
  out = text == "true";
  return true;
}

bool read_scalar(const YAML::Node& node, float& out) {
  if (!node.IsScalar() || node.Scalar().empty()) return false;
  std::string text = node.Scalar();
  if (text == ".nan" || text == ".NaN" || text == ".NAN") text = "nan";
  for (const char* inf : {".inf", ".Inf", ".INF", "+.inf", "-.inf", "-.Inf", "-.INF"}) {
    if (text == inf) text = text[0] == '-' ? "-inf" : "inf";
  }
  char* end = nullptr;
  const float value = std::strtof(text.c_str(), &end);
  if (*end != '\0') return false;
  out = value;
  return true;
}

bool read_scalar(const YAML::Node& node, long long& out) {
  if (!node.IsScalar() || node.Scalar().empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(node.Scalar().c_str(), &end, 10);
  if (*end != '\0' || errno == ERANGE) return false;
  out = value;
  return true;
}

template <class T>
const char* type_name() {
  if constexpr (std::is_same_v<T, bool>)
    return "true or false";
  else if constexpr (std::is_floating_point_v<T>)
    return "a number";
  else
    return "an integer";
}

// The range check of one value, as the core's validate() does it; throws naming the key.
template <class T>
void check_range(const std::string& where, const std::string& key, T value, T min, T max) {
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(value)) {
      throw Error(where + ": " + key + ": " + text_of(value) + " is not a finite number (range " +
                  range_text(min, max) + ")");
    }
  }
  if (!(value >= min && value <= max)) {
    throw Error(where + ": " + key + ": " + text_of(value) + " is out of range " +
                range_text(min, max));
  }
}

// Reads one group's mapping over `params`: every key of the mapping must be one of the group's.
template <class Params>
void read_group(const YAML::Node& node, const std::string& where, const std::string& group,
                Params& params) {
  if (!node.IsMap()) throw Error(where + ": " + group + ": expected a mapping of keys");
  for (const auto& entry : node) {
    const std::string key = yaml_key(entry.first, where, group);
    bool known = false;
    visit_params(params, [&](const char* name, auto& field, auto min, auto max) {
      if (key != name) return;
      known = true;
      using T = std::remove_reference_t<decltype(field)>;
      const std::string path = group + "." + key;
      // Integers are read wide and checked against the range before they are narrowed.
      using Read =
          std::conditional_t<std::is_integral_v<T> && !std::is_same_v<T, bool>, long long, T>;
      Read value{};
      if (!read_scalar(entry.second, value)) {
        const std::string shown = entry.second.IsScalar() ? "'" + entry.second.Scalar() + "'"
                                                          : std::string("a non-scalar");
        throw Error(where + ": " + path + ": " + shown + " is not " + type_name<T>() + " (range " +
                    range_text(min, max) + ")");
      }
      if constexpr (std::is_same_v<Read, long long>) {
        if (value < static_cast<long long>(min) || value > static_cast<long long>(max)) {
          throw Error(where + ": " + path + ": " + text_of(value) + " is out of range " +
                      range_text(min, max));
        }
      } else {
        check_range(where, path, value, min, max);
      }
      field = static_cast<T>(value);
    });
    if (!known) throw Error(where + ": " + group + "." + key + ": unknown key");
  }
}

}  // namespace

void check_marathon_params(const marathon::MarathonParams& params, const std::string& where) {
  marathon::visit_groups(params, [&](const char* group, const auto& group_params) {
    visit_params(group_params, [&](const char* key, const auto& value, auto min, auto max) {
      check_range(where, std::string(group) + "." + key, value, min, max);
    });
  });
  const decision::DecisionParams& d = params.decision;
  if (!decision::bands_ordered(d)) {
    throw Error(where + ": decision.warning_offset_m: " + text_of(d.warning_offset_m) +
                " must lie above decision.correction_offset_m (" + text_of(d.correction_offset_m) +
                ") and below decision.violation_offset_m (" + text_of(d.violation_offset_m) + ")");
  }
  // What the host checks is what the core checks: a mismatch is a bug here, not in the file.
  if (marathon::validate(params) != Status::kOk) {
    throw Error(where + ": parameters refused by the core");
  }
}

marathon::MarathonParams parse_marathon_params(const std::string& text, const std::string& where) {
  return yaml_guarded(where, [&] {
    const YAML::Node root = parse_yaml_text(text, where);
    marathon::MarathonParams params;
    if (!root.IsNull()) {
      if (!root.IsMap()) throw Error(where + ": expected a mapping of groups at the top");
      for (const auto& entry : root) {
        const std::string group = yaml_key(entry.first, where, "");
        bool known = false;
        marathon::visit_groups(params, [&](const char* name, auto& group_params) {
          if (group != name) return;
          known = true;
          read_group(entry.second, where, group, group_params);
        });
        if (!known) {
          throw Error(where + ": " + group +
                      ": unknown group (the groups are decision, perception, plan, loop)");
        }
      }
    }
    check_marathon_params(params, where);
    return params;
  });
}

marathon::MarathonParams load_marathon_params(const std::string& path) {
  return parse_marathon_params(read_file(path), path);
}

}  // namespace stride::host
