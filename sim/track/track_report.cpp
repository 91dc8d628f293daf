#include "track/track_report.h"

#include <cmath>

#include "stride/host/cli.h"
#include "stride/math/se2.h"

namespace stride::sim {
namespace {

double mm(double metres) { return host::round_to(metres, 3); }

double centideg(double rad) { return host::round_to(rad * 180.0 / math::kPiDouble, 2); }

nlohmann::ordered_json pose_json(const Pose2& pose) {
  return {
      {"x_m", mm(pose.x_m)}, {"y_m", mm(pose.y_m)}, {"heading_deg", centideg(pose.heading_rad)}};
}

const char* kind_name(Segment::Kind kind) {
  switch (kind) {
    case Segment::Kind::kStraight: return "straight";
    case Segment::Kind::kArc: return "arc";
    case Segment::Kind::kGap: return "gap";
  }
  return "straight";
}

nlohmann::ordered_json rgb_json(const std::array<std::uint8_t, 3>& rgb) {
  return nlohmann::ordered_json::array({rgb[0], rgb[1], rgb[2]});
}

}  // namespace

nlohmann::ordered_json track_report(const Track& track) {
  nlohmann::ordered_json j;
  j["name"] = track.name();
  j["length_m"] = mm(track.length_m());
  j["laps"] = track.laps();
  j["lap_length_m"] = mm(track.lap_length_m());
  j["finish_s_m"] = mm(track.finish_s_m());
  j["closed"] = track.closed();
  j["line_width_m"] = mm(track.line_width_m());
  j["line_rgb"] = rgb_json(track.line_rgb());
  j["floor_rgb"] = rgb_json(track.floor_rgb());
  j["start"] = pose_json(track.start());
  const std::array<double, 4> b = track.bounds(0.0);
  j["bounds_m"] = {
      {"x_min", mm(b[0])}, {"y_min", mm(b[1])}, {"x_max", mm(b[2])}, {"y_max", mm(b[3])}};
  nlohmann::ordered_json segments = nlohmann::ordered_json::array();
  for (const Segment& seg : track.segments()) {
    nlohmann::ordered_json s;
    s["kind"] = kind_name(seg.kind);
    s["length_m"] = mm(seg.length_m);
    if (seg.kind == Segment::Kind::kArc) s["radius_m"] = mm(seg.radius_m);
    if (seg.kind != Segment::Kind::kStraight) s["angle_deg"] = centideg(seg.angle_rad);
    s["s_start_m"] = mm(seg.s_start_m);
    s["start"] = pose_json(seg.start);
    segments.push_back(std::move(s));
  }
  j["segments"] = std::move(segments);
  nlohmann::ordered_json markers = nlohmann::ordered_json::array();
  for (const Marker& marker : track.markers()) {
    nlohmann::ordered_json m = pose_json(marker.pose);
    m["direction"] = vision::to_string(marker.direction);
    m["style"] = marker.dark_square ? "dark" : "light";
    m["size_m"] = mm(marker.size_m);
    m["s_m"] = mm(track.project(marker.pose.x_m, marker.pose.y_m).s_m);
    markers.push_back(std::move(m));
  }
  j["markers"] = std::move(markers);
  const LawReport laws = track.check_laws();
  j["laws"] = {{"ok", laws.ok()}, {"breaches", laws.breaches}};
  return j;
}

}  // namespace stride::sim
