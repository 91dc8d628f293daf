// The marathon track: YAML parsing, built-ins, law checks and geometry (see track.h).
#include "track.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <unordered_map>

#include "stride/host/error.h"
#include "stride/host/file_io.h"
#include "stride/host/yaml_text.h"
#include "stride/math/se2.h"

namespace stride::sim {
namespace {

using math::kPiDouble;
constexpr double kDeg = kPiDouble / 180.0;

// The laws of docs/method.md §11.
constexpr double kMinLineWidthM = 0.04;
constexpr double kMaxLineWidthM = 0.08;
constexpr double kMinTurnRadiusM = 1.0;
constexpr double kMaxGapM = 2.0;
constexpr double kMinSeparationM = 1.0;

using host::Error;

double wrap_2pi(double a) {
  a = std::fmod(a, 2.0 * kPiDouble);
  return a < 0.0 ? a + 2.0 * kPiDouble : a;
}

double sign_of(double v) { return v < 0.0 ? -1.0 : 1.0; }

Pose2 point_on(const Segment& seg, double t) {
  const Pose2& p = seg.start;
  if (seg.kind != Segment::Kind::kArc) {
    return {p.x_m + t * std::cos(p.heading_rad), p.y_m + t * std::sin(p.heading_rad),
            p.heading_rad};
  }
  const double sg = sign_of(seg.angle_rad);
  const double r = seg.radius_m;
  const double cx = p.x_m - sg * r * std::sin(p.heading_rad);
  const double cy = p.y_m + sg * r * std::cos(p.heading_rad);
  const double h = p.heading_rad + sg * t / r;
  return {cx + sg * r * std::sin(h), cy - sg * r * std::cos(h), h};
}

std::array<std::uint8_t, 3> parse_rgb(const YAML::Node& node, const std::string& source,
                                      const std::string& key) {
  if (!node.IsSequence() || node.size() != 3) {
    host::yaml_fail(source, key, "expected [R, G, B], got " + host::yaml_shown(node));
  }
  std::array<std::uint8_t, 3> rgb{};
  for (std::size_t i = 0; i < 3; ++i) {
    rgb[i] = static_cast<std::uint8_t>(
        host::yaml_integer(node[i], source, key + "[" + std::to_string(i) + "]", 0, 255));
  }
  return rgb;
}

// A length in metres: positive and no longer than a whole track may be.
double positive(const YAML::Node& node, const std::string& source, const std::string& key) {
  const double v = host::yaml_number(node, source, key, 0.0, Track::kMaxLengthM);
  if (!(v > 0.0)) host::yaml_fail(source, key, "must be a positive number");
  return v;
}

MarkerDirection parse_direction(const std::string& text, const std::string& where) {
  if (text == "forward") return MarkerDirection::kForward;
  if (text == "left") return MarkerDirection::kLeft;
  if (text == "right") return MarkerDirection::kRight;
  throw Error(where + ": marker must be forward, left or right, not '" + text + "'");
}

Track::Spec builtin_circle() {
  Track::Spec spec;
  spec.name = "circle";
  Segment arc;
  arc.kind = Segment::Kind::kArc;
  arc.radius_m = 6.2 / (2.0 * kPiDouble);  // the paper's 6.2 m circle
  arc.angle_rad = 2.0 * kPiDouble;
  spec.segments.push_back(arc);
  return spec;
}

// The line runs on 0.6 m past an open course's finish, as the tape does past a finish line:
// the head camera sees the floor from some 0.3 m ahead of the feet, so a line ending at the
// finish would vanish from view before the robot got there.
void add_runout(Track::Spec& spec) {
  double course_m = 0.0;
  for (const Segment& seg : spec.segments) {
    course_m +=
        seg.kind == Segment::Kind::kArc ? seg.radius_m * std::abs(seg.angle_rad) : seg.length_m;
  }
  Segment runout;
  runout.kind = Segment::Kind::kStraight;
  runout.length_m = 0.6;
  spec.segments.push_back(runout);
  spec.finish_s_m = course_m;
}

Track::Spec builtin_straight() {
  Track::Spec spec;
  spec.name = "straight";
  Segment s;
  s.kind = Segment::Kind::kStraight;
  s.length_m = 8.0;
  spec.segments.push_back(s);
  add_runout(spec);
  return spec;
}

Track::Spec builtin_s_curve() {
  Track::Spec spec;
  spec.name = "s-curve";
  Segment s;
  s.kind = Segment::Kind::kStraight;
  s.length_m = 1.5;
  Segment left;
  left.kind = Segment::Kind::kArc;
  left.radius_m = 1.5;
  left.angle_rad = 90.0 * kDeg;
  Segment right = left;
  right.angle_rad = -90.0 * kDeg;
  spec.segments = {s, left, right, s};
  add_runout(spec);
  return spec;
}

// The full marathon (docs/method.md §11) and the hurocup lap that makes it in 15 laps.
constexpr double kMarathonM = 421.95;
constexpr int kHurocupLapsPerMarathon = 15;

// A closed lap of 28.13 m (421.95 m / 15) on a 9 x 6.2 m patch, counter-clockwise from (0, 0)
// heading +x, within the laws: turns of 1.0-1.2 m radius, corners of 90 deg only at the gaps,
// gaps of 1.5 m (forward, dark marker), 1.0 m (left, light marker) and 1.0 m (right, dark
// marker), legs at least 3 m apart. The turns add up to 360 deg: four left quarter arcs, a
// left and a right corner. Outline (x, y in m):
//   (0,0) -> 2 -> forward gap -> (4.5,0) ) r 1.2 up to (5.7,6.2) -> left gap -> west to (1.05,6.2)
//   ) r 1.2 down to (-0.15,3.8) -> right gap -> west to (-2.15,3.8) ) r 1.0 down to (-3.15,1.2)
//   ) r 1.2 -> east along y = 0 back to the start.
Track::Spec builtin_hurocup() {
  Track::Spec spec;
  spec.name = "hurocup";
  const auto straight = [](double length_m) {
    Segment s;
    s.kind = Segment::Kind::kStraight;
    s.length_m = length_m;
    return s;
  };
  const auto left_arc = [](double radius_m) {
    Segment s;
    s.kind = Segment::Kind::kArc;
    s.radius_m = radius_m;
    s.angle_rad = 90.0 * kDeg;
    return s;
  };
  const auto gap = [&spec](double length_m, MarkerDirection direction, bool dark) {
    Segment s;
    s.kind = Segment::Kind::kGap;
    s.length_m = length_m;
    Marker m;
    m.direction = direction;
    m.dark_square = dark;
    spec.gap_markers.push_back(m);
    return s;
  };
  // The top leg's length `c` sets the lap's length; the closing leg along y = 0 is then c - 1.7
  // (x closes), and the lap is 13.6 m of fixed straights and gaps + 2c + arcs of 2.3 pi m.
  const double lap_m = kMarathonM / kHurocupLapsPerMarathon;
  const double c = 0.5 * (lap_m - 13.6 - 2.3 * kPiDouble);
  spec.segments = {straight(2.0),    gap(1.5, MarkerDirection::kForward, true),
                   straight(1.0),    left_arc(1.2),
                   straight(5.0),    gap(1.0, MarkerDirection::kLeft, false),
                   straight(c),      left_arc(1.2),
                   straight(1.2),    gap(1.0, MarkerDirection::kRight, true),
                   straight(1.0),    left_arc(1.0),
                   straight(1.6),    left_arc(1.2),
                   straight(c - 1.7)};
  return spec;
}

// Name -> builder. Adding a built-in is one line here.
const std::map<std::string, std::function<Track::Spec()>>& builtins() {
  static const std::map<std::string, std::function<Track::Spec()>> table = {
      {"circle", builtin_circle},
      {"straight", builtin_straight},
      {"s-curve", builtin_s_curve},
      {"hurocup", builtin_hurocup}};
  return table;
}

std::string builtin_list() {
  std::string names;
  for (const auto& entry : builtins()) names += (names.empty() ? "" : ", ") + entry.first;
  return names;
}

void check_laps(int laps) {
  if (laps < 1 || laps > Track::kMaxLaps) {
    throw Error("--laps: must be 1.." + std::to_string(Track::kMaxLaps) + ", not " +
                std::to_string(laps));
  }
}

constexpr const char* kLapsSuffix = ":laps=";

// "NAME:laps=N" -> NAME, N (strict digits); false when `text` has no such suffix.
bool split_laps(const std::string& text, std::string& name, int& laps) {
  const std::size_t at = text.rfind(kLapsSuffix);
  if (at == std::string::npos) return false;
  const std::string digits = text.substr(at + std::string(kLapsSuffix).size());
  if (digits.empty() || digits.size() > 6 ||
      digits.find_first_not_of("0123456789") != std::string::npos) {
    throw Error("--laps: '" + digits + "' in '" + text + "' is not a whole number of laps");
  }
  name = text.substr(0, at);
  laps = std::stoi(digits);
  return true;
}

}  // namespace

void project_on_segment(const Segment& seg, double x, double y, double& distance, double& along) {
  const Pose2& p = seg.start;
  if (seg.kind != Segment::Kind::kArc) {
    const double c = std::cos(p.heading_rad), s = std::sin(p.heading_rad);
    const double t = std::clamp((x - p.x_m) * c + (y - p.y_m) * s, 0.0, seg.length_m);
    along = t;
    distance = std::hypot(x - (p.x_m + t * c), y - (p.y_m + t * s));
    return;
  }
  const double sg = sign_of(seg.angle_rad);
  const double r = seg.radius_m;
  const double cx = p.x_m - sg * r * std::sin(p.heading_rad);
  const double cy = p.y_m + sg * r * std::cos(p.heading_rad);
  const double phi = std::atan2(y - cy, x - cx);
  const double phi0 = p.heading_rad - sg * kPiDouble / 2.0;
  const double delta = wrap_2pi(sg * (phi - phi0));
  const double t = r * delta;
  const double rho = std::hypot(x - cx, y - cy);
  if (t <= seg.length_m) {
    along = t;
    distance = std::abs(rho - r);
    return;
  }
  // Beyond the arc's ends: the nearer end point.
  const Pose2 e = point_on(seg, seg.length_m);
  const double d0 = std::hypot(x - p.x_m, y - p.y_m);
  const double d1 = std::hypot(x - e.x_m, y - e.y_m);
  if (d0 <= d1) {
    along = 0.0;
    distance = d0;
  } else {
    along = seg.length_m;
    distance = d1;
  }
}

Track Track::from_spec(const Spec& spec) {
  Track track;
  track.name_ = spec.name;
  track.line_width_m_ = spec.line_width_m;
  track.line_rgb_ = spec.line_rgb;
  track.floor_rgb_ = spec.floor_rgb;
  track.start_ = spec.start;
  if (spec.segments.empty()) throw Error(spec.name + ": a track needs at least one segment");
  if (spec.segments.size() > kMaxSegments) {
    throw Error(spec.name + ": " + std::to_string(spec.segments.size()) + " segments, at most " +
                std::to_string(kMaxSegments));
  }
  if (!std::isfinite(spec.start.x_m) || !std::isfinite(spec.start.y_m) ||
      !std::isfinite(spec.start.heading_rad) || std::abs(spec.start.x_m) > kMaxLengthM ||
      std::abs(spec.start.y_m) > kMaxLengthM) {
    throw Error(spec.name + ": the start must be finite and within " +
                std::to_string(static_cast<int>(kMaxLengthM)) + " m of the origin");
  }
  Pose2 at = spec.start;
  double s = 0.0;
  std::size_t gap_index = 0;
  for (Segment seg : spec.segments) {
    if (seg.kind == Segment::Kind::kArc) {
      if (!(seg.radius_m > 0.0)) throw Error(spec.name + ": arc radius must be positive");
      seg.length_m = seg.radius_m * std::abs(seg.angle_rad);
    }
    if (!(seg.length_m > 0.0)) throw Error(spec.name + ": segment length must be positive");
    if (seg.kind == Segment::Kind::kGap) {
      if (gap_index >= spec.gap_markers.size()) {
        throw Error(spec.name + ": a gap has no marker");
      }
      Marker marker = spec.gap_markers[gap_index++];
      marker.pose = {at.x_m + 0.10 * std::cos(at.heading_rad),
                     at.y_m + 0.10 * std::sin(at.heading_rad), at.heading_rad};
      track.markers_.push_back(marker);
      seg.angle_rad = marker.direction == MarkerDirection::kLeft    ? kPiDouble / 2.0
                      : marker.direction == MarkerDirection::kRight ? -kPiDouble / 2.0
                                                                    : 0.0;
      at.heading_rad += seg.angle_rad;
    }
    seg.start = at;
    seg.s_start_m = s;
    track.segments_.push_back(seg);
    at = point_on(seg, seg.length_m);
    s += seg.length_m;
    if (!(s <= kMaxLengthM)) {
      std::ostringstream why;
      why << spec.name << ": " << s << " m long by segment " << track.segments_.size() - 1
          << ", longer than " << kMaxLengthM << " m";
      throw Error(why.str());
    }
  }
  track.length_m_ = s;
  track.finish_s_m_ = spec.finish_s_m < 0.0 ? s : std::min(spec.finish_s_m, s);
  track.closed_ = std::hypot(at.x_m - spec.start.x_m, at.y_m - spec.start.y_m) < 0.05;
  return track;
}

Track Track::from_yaml(const std::string& text, const std::string& source) {
  return host::yaml_guarded(source, [&] {
    const YAML::Node root = host::parse_yaml_text(text, source);
    if (!root.IsMap()) throw Error(source + ": a track file is a YAML mapping");
    Spec spec;
    const YAML::Node base = root["base"];
    if (base) {
      const std::string name = host::yaml_string(base, source, "base");
      const auto it = builtins().find(name);
      if (it == builtins().end()) {
        host::yaml_fail(source, "base",
                        "unknown built-in track '" + name + "' (" + builtin_list() + ")");
      }
      spec = it->second();
    }
    spec.name = source;
    if (const auto line = root["line"]) {
      if (line["width_m"]) spec.line_width_m = positive(line["width_m"], source, "line.width_m");
      if (line["rgb"]) spec.line_rgb = parse_rgb(line["rgb"], source, "line.rgb");
    }
    if (const auto floor = root["floor"]) {
      if (floor["rgb"]) spec.floor_rgb = parse_rgb(floor["rgb"], source, "floor.rgb");
    }
    if (const auto start = root["start"]) {
      if (!start.IsMap()) host::yaml_fail(source, "start", "expected {x, y, heading_deg}");
      const auto coordinate = [&](const char* key) {
        return start[key] ? host::yaml_number(start[key], source, std::string("start.") + key,
                                              -kMaxLengthM, kMaxLengthM)
                          : 0.0;
      };
      spec.start.x_m = coordinate("x");
      spec.start.y_m = coordinate("y");
      spec.start.heading_rad =
          (start["heading_deg"]
               ? host::yaml_number(start["heading_deg"], source, "start.heading_deg", -360.0, 360.0)
               : 0.0) *
          kDeg;
    }
    const auto segments = root["segments"];
    if (base) {
      if (segments) host::yaml_fail(source, "segments", "not with base (the built-in gives them)");
      if (root["finish"])
        host::yaml_fail(source, "finish", "not with base (the built-in gives it)");
      return from_spec(spec);
    }
    if (!segments || !segments.IsSequence() || segments.size() == 0) {
      throw Error(source + ": 'segments' must be a non-empty list");
    }
    if (segments.size() > kMaxSegments) {
      throw Error(source + ": segments: " + std::to_string(segments.size()) +
                  " segments, at most " + std::to_string(kMaxSegments));
    }
    std::size_t i = 0;
    for (const auto& node : segments) {
      const std::string where = "segments[" + std::to_string(i++) + "]";
      if (!node.IsMap() || node.size() != 1) {
        host::yaml_fail(source, where, "expected one of straight, arc, gap");
      }
      const std::string kind = host::yaml_key(node.begin()->first, source, where);
      const YAML::Node body = node.begin()->second;
      Segment seg;
      if (kind == "straight") {
        seg.kind = Segment::Kind::kStraight;
        seg.length_m = positive(body, source, where + ".straight");
      } else if (kind == "arc") {
        seg.kind = Segment::Kind::kArc;
        if (!body.IsMap()) host::yaml_fail(source, where + ".arc", "expected {radius, angle_deg}");
        seg.radius_m = positive(body["radius"], source, where + ".arc.radius");
        seg.angle_rad = host::yaml_number(body["angle_deg"], source, where + ".arc.angle_deg",
                                          -3600.0, 3600.0) *
                        kDeg;
        if (seg.angle_rad == 0.0)
          host::yaml_fail(source, where + ".arc.angle_deg", "must be non-zero");
      } else if (kind == "gap") {
        seg.kind = Segment::Kind::kGap;
        if (!body.IsMap())
          host::yaml_fail(source, where + ".gap", "expected {length, marker, style}");
        seg.length_m = positive(body["length"], source, where + ".gap.length");
        Marker marker;
        marker.direction = parse_direction(
            body["marker"] ? host::yaml_string(body["marker"], source, where + ".gap.marker")
                           : std::string("forward"),
            source + ": " + where + ".gap");
        if (body["style"]) {
          const std::string style = host::yaml_string(body["style"], source, where + ".gap.style");
          if (style != "dark" && style != "light") {
            host::yaml_fail(source, where + ".gap.style", "must be dark or light");
          }
          marker.dark_square = style == "dark";
        }
        spec.gap_markers.push_back(marker);
      } else {
        host::yaml_fail(source, where, "unknown segment '" + kind + "' (straight, arc, gap)");
      }
      spec.segments.push_back(seg);
    }
    if (const auto finish = root["finish"]) {
      if (finish.IsScalar() && finish.Scalar() == "end") {
        spec.finish_s_m = -1.0;
      } else {
        spec.finish_s_m = positive(finish, source, "finish (end or metres)");
      }
    }
    return from_spec(spec);
  });
}

Track Track::from_file(const std::string& path) { return from_yaml(host::read_file(path), path); }

Track Track::builtin(const std::string& name) {
  const auto it = builtins().find(name);
  if (it == builtins().end()) throw Error("unknown built-in track '" + name + "'");
  return from_spec(it->second());
}

std::vector<std::string> Track::builtin_names() {
  std::vector<std::string> names;
  for (const auto& entry : builtins()) names.push_back(entry.first);
  return names;
}

std::string Track::with_laps(const std::string& name_or_file, int laps) {
  check_laps(laps);
  return laps == 1 ? name_or_file : name_or_file + kLapsSuffix + std::to_string(laps);
}

Track Track::load(const std::string& name_or_file, bool strict, std::vector<std::string>* warnings,
                  int laps) {
  check_laps(laps);
  const bool is_builtin = builtins().count(name_or_file) != 0;
  if (!is_builtin) {
    // Asked without opening: a FIFO's open would wait for a writer (read_file refuses it).
    std::error_code error;
    if (!std::filesystem::exists(name_or_file, error)) {
      std::string base;
      int more = 1;
      if (split_laps(name_or_file, base, more)) {
        check_laps(more);
        if (static_cast<long>(more) * laps > kMaxLaps) {
          throw Error("--laps: " + std::to_string(laps) + " laps of '" + name_or_file + "' are " +
                      std::to_string(static_cast<long>(more) * laps) + " laps, at most " +
                      std::to_string(kMaxLaps));
        }
        return load(base, strict, warnings, more * laps);
      }
      throw Error("--track: '" + name_or_file + "' is neither a readable file nor a built-in (" +
                  builtin_list() + ")");
    }
  }
  Track track = is_builtin ? builtin(name_or_file) : from_file(name_or_file);
  if (laps != 1) track = track.repeat(laps);
  const LawReport report = track.check_laws();
  for (const auto& breach : report.breaches) {
    if (strict) throw Error(track.name() + ": breaks the marathon laws: " + breach);
    if (warnings != nullptr) warnings->push_back(track.name() + ": " + breach);
  }
  return track;
}

Track Track::repeat(int laps) const {
  check_laps(laps);
  if (laps_ != 1) throw Error("--laps: " + name_ + " is already a repeated track");
  const Pose2 end = pose_at(length_m_);
  const double turn = std::remainder(end.heading_rad - start_.heading_rad, 2.0 * kPiDouble);
  if (!closed_ || std::abs(turn) > 1e-6 || finish_s_m_ < length_m_ - 1e-9) {
    std::ostringstream msg;
    msg.precision(3);
    msg << "--laps: " << name_ << " is not a closed lap (it ends "
        << std::hypot(end.x_m - start_.x_m, end.y_m - start_.y_m) << " m from its start, turned "
        << turn / kDeg << " deg"
        << (finish_s_m_ < length_m_ - 1e-9 ? ", finishing before its end)" : ")");
    throw Error(msg.str());
  }
  if (laps == 1) return *this;
  Spec spec;
  spec.name = name_ + " x" + std::to_string(laps);
  spec.line_width_m = line_width_m_;
  spec.line_rgb = line_rgb_;
  spec.floor_rgb = floor_rgb_;
  spec.start = start_;
  for (int lap = 0; lap < laps; ++lap) {
    spec.segments.insert(spec.segments.end(), segments_.begin(), segments_.end());
    spec.gap_markers.insert(spec.gap_markers.end(), markers_.begin(), markers_.end());
  }
  Track track = from_spec(spec);
  track.laps_ = laps;
  return track;
}

Pose2 Track::pose_at(double s) const {
  s = std::clamp(s, 0.0, length_m_);
  for (const auto& seg : segments_) {
    if (s <= seg.s_start_m + seg.length_m) return point_on(seg, s - seg.s_start_m);
  }
  return point_on(segments_.back(), segments_.back().length_m);
}

Projection Track::project(double x, double y) const { return project(x, y, 0.0, length_m_); }

Projection Track::project(double x, double y, double s_lo, double s_hi) const {
  Projection best;
  best.distance_m = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const Segment& seg = segments_[i];
    if (seg.s_start_m > s_hi || seg.s_start_m + seg.length_m < s_lo) continue;
    double d = 0.0, t = 0.0;
    project_on_segment(seg, x, y, d, t);
    // When the nearest point lies outside the window, the nearest one inside it is at one of
    // the window's ends on this segment; which one is a matter of distance, not of arc length
    // (on a full circle a point just behind the start projects near its far end).
    const double s = seg.s_start_m + t;
    if (s < s_lo || s > s_hi) {
      d = std::numeric_limits<double>::infinity();
      for (const double end :
           {std::max(s_lo, seg.s_start_m), std::min(s_hi, seg.s_start_m + seg.length_m)}) {
        const Pose2 p = point_on(seg, end - seg.s_start_m);
        const double de = std::hypot(x - p.x_m, y - p.y_m);
        if (de < d) {
          d = de;
          t = end - seg.s_start_m;
        }
      }
    }
    if (d < best.distance_m) {
      best.distance_m = d;
      best.s_m = seg.s_start_m + t;
      best.segment = i;
    }
  }
  return best;
}

double Track::distance_to_paint_m(double x, double y) const {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& seg : segments_) {
    if (!seg.painted()) continue;
    double d = 0.0, t = 0.0;
    project_on_segment(seg, x, y, d, t);
    best = std::min(best, d);
  }
  return best;
}

double Track::lateral_offset_m(double x, double y, double s) const {
  const Pose2 p = pose_at(s);
  return -(x - p.x_m) * std::sin(p.heading_rad) + (y - p.y_m) * std::cos(p.heading_rad);
}

std::array<double, 4> Track::bounds(double margin) const {
  std::array<double, 4> b{1e300, 1e300, -1e300, -1e300};
  const double step = 0.05;
  for (double s = 0.0;; s += step) {
    const Pose2 p = pose_at(std::min(s, length_m_));
    b[0] = std::min(b[0], p.x_m);
    b[1] = std::min(b[1], p.y_m);
    b[2] = std::max(b[2], p.x_m);
    b[3] = std::max(b[3], p.y_m);
    if (s >= length_m_) break;
  }
  return {b[0] - margin, b[1] - margin, b[2] + margin, b[3] + margin};
}

LawReport Track::check_laws() const {
  LawReport report;
  std::ostringstream msg;
  auto add = [&report](const std::string& line) { report.breaches.push_back(line); };
  if (line_width_m_ < kMinLineWidthM - 1e-9 || line_width_m_ > kMaxLineWidthM + 1e-9) {
    add("line width " + std::to_string(line_width_m_) + " m is outside 0.04-0.08 m");
  }
  for (std::size_t i = 0; i < segments_.size() / static_cast<std::size_t>(laps_); ++i) {
    const Segment& seg = segments_[i];
    const std::string where = "segment " + std::to_string(i);
    if (seg.kind == Segment::Kind::kArc && seg.radius_m < kMinTurnRadiusM - 1e-9) {
      std::ostringstream line;
      line << where << ": turn radius " << seg.radius_m << " m is under 1 m";
      add(line.str());
    }
    if (seg.kind == Segment::Kind::kGap && seg.length_m > kMaxGapM + 1e-9) {
      std::ostringstream line;
      line << where << ": gap of " << seg.length_m << " m is longer than 2 m";
      add(line.str());
    }
  }
  // Separation and crossings: sample the centre line, hash into 1 m cells, and flag any two
  // samples closer than 1 m whose arc-length separation (around the loop, if closed) exceeds
  // 2.5 m (with turns of at least 1 m radius, nearer samples are the same stretch of line).
  const double step = 0.05;
  const double lap_m = lap_length_m();
  const std::size_t n = static_cast<std::size_t>(std::ceil(lap_m / step)) + 1;
  std::vector<Pose2> pts(n);
  for (std::size_t k = 0; k < n; ++k) pts[k] = pose_at(static_cast<double>(k) * step);
  std::unordered_map<std::int64_t, std::vector<std::size_t>> grid;
  auto key = [](std::int64_t cx, std::int64_t cy) { return cx * 1000003 + cy; };
  for (std::size_t k = 0; k < n; ++k) {
    grid[key(static_cast<std::int64_t>(std::floor(pts[k].x_m)),
             static_cast<std::int64_t>(std::floor(pts[k].y_m)))]
        .push_back(k);
  }
  double worst = kMinSeparationM;
  double worst_s = 0.0, worst_s2 = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto cx = static_cast<std::int64_t>(std::floor(pts[k].x_m));
    const auto cy = static_cast<std::int64_t>(std::floor(pts[k].y_m));
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto it = grid.find(key(cx + dx, cy + dy));
        if (it == grid.end()) continue;
        for (const std::size_t j : it->second) {
          if (j <= k) continue;
          double sep = static_cast<double>(j - k) * step;
          if (closed_) sep = std::min(sep, lap_m - sep);
          if (sep <= 2.5) continue;
          const double d = std::hypot(pts[k].x_m - pts[j].x_m, pts[k].y_m - pts[j].y_m);
          if (d < worst) {
            worst = d;
            worst_s = static_cast<double>(k) * step;
            worst_s2 = static_cast<double>(j) * step;
          }
        }
      }
    }
  }
  if (worst < kMinSeparationM) {
    std::ostringstream line;
    line.precision(3);
    line << "the line at s = " << worst_s << " m and s = " << worst_s2 << " m is only " << worst
         << " m apart (crossings and segments closer than 1 m are not allowed)";
    add(line.str());
  }
  (void)msg;
  return report;
}

ProgressTracker::ProgressTracker(const Track& track, double window_m)
    : track_(&track), window_m_(window_m) {}

Projection ProgressTracker::update(double x, double y) {
  const Projection p = track_->project(x, y, std::max(0.0, s_m_ - window_m_),
                                       std::min(track_->length_m(), s_m_ + window_m_));
  // Progress counts only from on-track positions: off the track, the window's nearest point
  // can be its far end, and taking it would let the progress creep forward a window at a time.
  if (p.distance_m <= kOnTrackM) s_m_ = std::max(s_m_, p.s_m);
  if (s_m_ >= track_->finish_s_m() - 0.02) finished_ = true;
  return p;
}

}  // namespace stride::sim
