#include "faults/fault_spec.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "stride/host/error.h"
#include "stride/math/se2.h"

namespace stride::sim {
namespace {

using host::Error;
constexpr double kRadPerDeg = math::kPiDouble / 180.0;
constexpr double kMaxWalkS = 36000.0;  // --max-seconds' bound

// One number of an item: its name in errors, its optional unit and its closed range.
struct Field {
  const char* what;
  const char* unit;
  double min, max;
};

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  if (text.empty()) return {""};
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

class ItemParser {
 public:
  explicit ItemParser(const std::string& item) : item_(item) {}

  [[noreturn]] void fail(const std::string& why) const {
    throw Error("--faults: '" + item_ + "': " + why);
  }

  // The item's numbers: `required` of `fields` first, the rest optional (their defaults kept).
  std::vector<double> numbers(const std::string& value, const std::vector<Field>& fields,
                              std::size_t required, const std::vector<double>& defaults) const {
    const std::vector<std::string> parts = split(value, ':');
    if (parts.size() < required || parts.size() > fields.size()) {
      std::ostringstream why;
      why << "expected " << required;
      if (fields.size() > required) why << " to " << fields.size();
      why << (fields.size() > 1 ? " numbers separated by ':'" : " number");
      fail(why.str());
    }
    std::vector<double> out = defaults;
    out.resize(fields.size());
    for (std::size_t i = 0; i < parts.size(); ++i) out[i] = number(trimmed(parts[i]), fields[i]);
    return out;
  }

 private:
  double number(const std::string& text, const Field& field) const {
    const char* begin = text.c_str();
    char* end = nullptr;
    const double value = std::strtod(begin, &end);
    const std::string unit(end);
    if (text.empty() || end == begin || (!unit.empty() && unit != field.unit)) {
      fail(std::string("the ") + field.what + " '" + text + "' is not a number" +
           (field.unit[0] != '\0' ? std::string(" (unit: ") + field.unit + ", optional)" : ""));
    }
    if (!std::isfinite(value) || !(value >= field.min && value <= field.max)) {
      std::ostringstream why;
      why << "the " << field.what << " " << text << " is not in [" << field.min << ", " << field.max
          << "]";
      fail(why.str());
    }
    return value;
  }

  std::string item_;
};

const Field kRate{"rate", "", 0.0, 1.0};
const Field kStart{"start time", "s", 0.0, kMaxWalkS};

}  // namespace

bool FaultSpec::any() const {
  return frame_drop > 0.0 || frame_late > 0.0 || frame_corrupt > 0.0 || servo_link() ||
         tilt_noise_rad > 0.0 || !tilt_stuck.empty() || !pushes.empty();
}

FaultSpec parse_fault_spec(const std::string& spec) {
  FaultSpec out;
  if (trimmed(spec).empty()) return out;
  std::vector<std::string> seen;
  for (const std::string& raw : split(spec, ',')) {
    const std::string item = trimmed(raw);
    const ItemParser parser(item);
    if (item.empty()) throw Error("--faults: '" + spec + "': an empty item");
    const auto equals = item.find('=');
    if (equals == std::string::npos) parser.fail("expected NAME=VALUE");
    const std::string name = trimmed(item.substr(0, equals));
    const std::string value = item.substr(equals + 1);
    const bool repeatable = name == "tilt_stuck" || name == "push";
    if (!repeatable) {
      for (const std::string& s : seen) {
        if (s == name) parser.fail("'" + name + "' is given twice");
      }
      seen.push_back(name);
    }
    if (name == "frame_drop") {
      out.frame_drop = parser.numbers(value, {kRate}, 1, {})[0];
    } else if (name == "frame_late") {
      const auto v = parser.numbers(value, {kRate, {"delay", "ms", 1.0, 1000.0}}, 1,
                                    {0.0, 1e3 * out.frame_late_s});
      out.frame_late = v[0];
      out.frame_late_s = v[1] * 1e-3;
    } else if (name == "frame_corrupt") {
      out.frame_corrupt = parser.numbers(value, {kRate}, 1, {})[0];
    } else if (name == "servo_drop") {
      out.servo_drop = parser.numbers(value, {kRate}, 1, {})[0];
    } else if (name == "servo_corrupt") {
      out.servo_corrupt = parser.numbers(value, {kRate}, 1, {})[0];
    } else if (name == "tilt_noise") {
      out.tilt_noise_rad =
          parser.numbers(value, {{"standard deviation", "deg", 0.0, 30.0}}, 1, {})[0] * kRadPerDeg;
    } else if (name == "tilt_stuck") {
      const auto v = parser.numbers(value, {kStart, {"duration", "s", 0.01, kMaxWalkS}}, 2, {});
      out.tilt_stuck.push_back({v[0], v[1]});
    } else if (name == "push") {
      const Push defaults;
      const auto v =
          parser.numbers(value,
                         {kStart,
                          {"force", "N", 0.1, 500.0},
                          {"duration", "s", 0.01, 10.0},
                          {"direction", "deg", -360.0, 360.0}},
                         2, {0.0, 0.0, defaults.duration_s, defaults.direction_rad / kRadPerDeg});
      out.pushes.push_back({v[0], v[1], v[2], v[3] * kRadPerDeg});
    } else {
      parser.fail("unknown fault '" + name +
                  "' (frame_drop, frame_late, frame_corrupt, servo_drop, servo_corrupt, "
                  "tilt_noise, tilt_stuck, push)");
    }
  }
  return out;
}

}  // namespace stride::sim
