#include "stride/host/color_config.h"

#include <yaml-cpp/yaml.h>

#include <climits>
#include <cmath>
#include <sstream>

#include "stride/host/error.h"
#include "stride/host/file_io.h"
#include "stride/host/yaml_text.h"

namespace stride::host {
namespace {

// Integers are read wide, so a value out of int's range is refused, not cast.
int to_int(const YAML::Node& n, const std::string& where, const std::string& key) {
  return static_cast<int>(yaml_integer(n, where, key, INT_MIN, INT_MAX));
}

void range(const YAML::Node& box, const char* axis, std::uint8_t& lo, std::uint8_t& hi,
           const std::string& where, const std::string& key, bool wraps) {
  const YAML::Node n = box[axis];
  const std::string k = key + "." + axis;
  if (!n) return;  // axis not given: the whole 0..255
  if (!n.IsSequence() || n.size() != 2) yaml_fail(where, k, "expected [min, max]");
  const int a = to_int(n[0], where, k), b = to_int(n[1], where, k);
  if (a < 0 || a > 255 || b < 0 || b > 255) yaml_fail(where, k, "values must lie in 0..255");
  if (!wraps && a > b) yaml_fail(where, k, "min must not exceed max");
  lo = static_cast<std::uint8_t>(a);
  hi = static_cast<std::uint8_t>(b);
}

vision::HsiBox parse_box(const YAML::Node& n, const std::string& where, const std::string& key) {
  if (!n.IsMap()) yaml_fail(where, key, "expected a map {h: [..], s: [..], i: [..]}");
  for (const auto& kv : n) {
    const std::string k = yaml_key(kv.first, where, key);
    if (k != "h" && k != "s" && k != "i") yaml_fail(where, key + "." + k, "unknown key");
  }
  vision::HsiBox box;
  range(n, "h", box.h_min, box.h_max, where, key, true);
  range(n, "s", box.s_min, box.s_max, where, key, false);
  range(n, "i", box.i_min, box.i_max, where, key, false);
  return box;
}

}  // namespace

std::size_t ColorConfigFile::index_of(const std::string& name, const std::string& flag) const {
  for (std::size_t j = 0; j < names.size(); ++j) {
    if (names[j] == name) return j;
  }
  throw Error(flag + ": no colour named '" + name + "' in the colour configuration");
}

namespace {

void parse_lambda_table(const YAML::Node& t, const std::string& where, vision::ColorConfig& cfg) {
  if (!t.IsSequence() || t.size() == 0)
    yaml_fail(where, "lambda_table", "expected [[N, lambda], ...]");
  if (t.size() > config::kMaxLambdaRows) {
    yaml_fail(where, "lambda_table",
              "more than " + std::to_string(config::kMaxLambdaRows) + " rows");
  }
  cfg.lambda_rows = 0;
  for (std::size_t r = 0; r < t.size(); ++r) {
    const std::string key = "lambda_table[" + std::to_string(r) + "]";
    if (!t[r].IsSequence() || t[r].size() != 2) yaml_fail(where, key, "expected [N, lambda]");
    const int n = to_int(t[r][0], where, key);
    const double l = yaml_number(t[r][1], where, key);
    if (n < 1) yaml_fail(where, key, "N must be positive");
    if (!(l >= 0.0 && l <= 1.0)) yaml_fail(where, key, "lambda must lie in 0..1");
    if (r > 0 && static_cast<std::uint32_t>(n) <= cfg.lambda_table[r - 1].n_high) {
      yaml_fail(where, key, "N must increase from row to row");
    }
    cfg.lambda_table[cfg.lambda_rows++] = {static_cast<std::uint32_t>(n), static_cast<float>(l)};
  }
}

// One colour's kind, gate and boxes; `key` names it in errors ("colors[2] (white)").
vision::ColorSpec parse_color_spec(const YAML::Node& c, const std::string& where,
                                   const std::string& key) {
  for (const auto& kv : c) {
    const std::string k = yaml_key(kv.first, where, key);
    if (k != "name" && k != "kind" && k != "gate_a" && k != "seed" && k != "grow" && k != "box") {
      yaml_fail(where, key + "." + k, "unknown key");
    }
  }
  vision::ColorSpec spec;
  if (c["kind"]) {
    const std::string kind = yaml_string(c["kind"], where, key + ".kind");
    if (kind == "chromatic") {
      spec.kind = vision::ColorKind::kChromatic;
    } else if (kind == "achromatic") {
      spec.kind = vision::ColorKind::kAchromatic;
    } else {
      yaml_fail(where, key + ".kind", "must be chromatic or achromatic, got '" + kind + "'");
    }
  }
  if (c["gate_a"]) {
    const double a = yaml_number(c["gate_a"], where, key + ".gate_a");
    if (!(a >= 0.0 && a <= 60.0)) yaml_fail(where, key + ".gate_a", "must lie in 0..60");
    spec.gated = true;
    spec.gate_a_milli = static_cast<std::uint16_t>(std::lround(a * 1000.0));
  }
  if (c["box"]) {
    if (c["seed"] || c["grow"]) yaml_fail(where, key, "give either 'box' or 'seed' and 'grow'");
    spec.seed = spec.grow = parse_box(c["box"], where, key + ".box");
  } else {
    if (!c["seed"] || !c["grow"]) yaml_fail(where, key, "needs 'seed' and 'grow' (or one 'box')");
    spec.seed = parse_box(c["seed"], where, key + ".seed");
    spec.grow = parse_box(c["grow"], where, key + ".grow");
    if (!vision::box_inside(spec.seed, spec.grow)) {
      yaml_fail(where, key, "seed box is not inside the grow box");
    }
  }
  return spec;
}

void parse_colors(const YAML::Node& colors, const std::string& where, ColorConfigFile& out) {
  if (!colors || !colors.IsSequence() || colors.size() == 0) {
    yaml_fail(where, "colors", "expected a non-empty list of colours");
  }
  if (colors.size() > config::kMaxColors) {
    yaml_fail(
        where, "colors",
        std::to_string(colors.size()) + " colours, at most " + std::to_string(config::kMaxColors));
  }
  std::size_t gated = 0;
  for (std::size_t j = 0; j < colors.size(); ++j) {
    const YAML::Node c = colors[j];
    const std::string key = "colors[" + std::to_string(j) + "]";
    if (!c.IsMap()) yaml_fail(where, key, "expected a map");
    if (!c["name"]) yaml_fail(where, key, "missing 'name'");
    const std::string name = yaml_string(c["name"], where, key + ".name");
    if (name.empty()) yaml_fail(where, key + ".name", "must not be empty");
    for (const auto& other : out.names) {
      if (other == name) yaml_fail(where, key + ".name", "duplicate colour '" + name + "'");
    }
    out.config.colors[j] = parse_color_spec(c, where, key + " (" + name + ")");
    gated += out.config.colors[j].gated ? 1u : 0u;
    out.names.push_back(name);
  }
  if (gated > config::kMaxGatedColors) {
    yaml_fail(where, "colors",
              "at most " + std::to_string(config::kMaxGatedColors) + " colours may have gate_a");
  }
  out.config.color_count = colors.size();
}

}  // namespace

ColorConfigFile parse_color_config(const std::string& text, const std::string& where) {
  return yaml_guarded(where, [&] {
    const YAML::Node root = parse_yaml_text(text, where);
    if (!root.IsMap()) throw Error(where + ": expected a YAML map with a 'colors' list");
    ColorConfigFile out;
    vision::ColorConfig& cfg = out.config;
    vision::set_paper_lambda_table(cfg);
    for (const auto& kv : root) {
      const std::string k = yaml_key(kv.first, where, "");
      if (k != "connectivity" && k != "min_blob" && k != "lambda_table" && k != "colors") {
        yaml_fail(where, k, "unknown key");
      }
    }
    if (root["connectivity"]) {
      const int c = to_int(root["connectivity"], where, "connectivity");
      if (c != 4 && c != 8) yaml_fail(where, "connectivity", "must be 4 or 8");
      cfg.connectivity = c == 4 ? vision::Connectivity::kFour : vision::Connectivity::kEight;
    }
    if (root["min_blob"]) {
      const int m = to_int(root["min_blob"], where, "min_blob");
      if (m < 1 || m > 1000000) yaml_fail(where, "min_blob", "must lie in 1..1000000");
      cfg.min_blob = static_cast<std::uint32_t>(m);
    }
    if (root["lambda_table"]) parse_lambda_table(root["lambda_table"], where, cfg);
    parse_colors(root["colors"], where, out);
    if (!ok(vision::validate(cfg))) throw Error(where + ": inconsistent colour configuration");
    return out;
  });
}

ColorConfigFile load_color_config(const std::string& path) {
  return parse_color_config(read_file(path), path);
}

std::string color_entry_yaml(const std::string& name, const vision::ColorSpec& spec) {
  std::ostringstream o;
  const auto box = [&](const vision::HsiBox& b) {
    o << "{h: [" << int{b.h_min} << ", " << int{b.h_max} << "], s: [" << int{b.s_min} << ", "
      << int{b.s_max} << "], i: [" << int{b.i_min} << ", " << int{b.i_max} << "]}";
  };
  o << "  - name: " << name << "\n";
  o << "    kind: " << (spec.kind == vision::ColorKind::kChromatic ? "chromatic" : "achromatic")
    << "\n";
  if (spec.gated) o << "    gate_a: " << spec.gate_a_milli / 1000.0 << "\n";
  o << "    seed: ";
  box(spec.seed);
  o << "\n    grow: ";
  box(spec.grow);
  o << "\n";
  return o.str();
}

void make_color_table(const ColorConfigFile& colors, const std::string& where,
                      vision::ColorTable& table) {
  if (!ok(vision::build_color_table(colors.config, table))) {
    throw Error(where + ": colour configuration rejected by the core");
  }
}

}  // namespace stride::host
