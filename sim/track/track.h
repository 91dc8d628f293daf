// The marathon track (docs/formats.md "Track YAML"): a centre line made of straights, arcs and
// gaps with arrow markers, the law checks of docs/method.md §11, and the geometry queries the
// simulator, the renderer and the marathon's referee need (distance to the line's centre,
// arc-length progress, finish).
//
// Ground frame: x forward, y left, z up, metres; headings in radians, counter-clockwise.
// A gap {length, marker} is a corner of 0 (forward) or +-90 deg (left/right) at the marker,
// followed by `length` metres of unpainted straight in the new direction; the next segment
// starts at its end with that heading. The marker (10 cm square) lies just beyond the end of
// the painted line, centred 0.10 m ahead of the gap's start along the old heading.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "stride/vision/marker_detector.h"

namespace stride::sim {

/// A planar pose: position (m) and heading (rad, counter-clockwise from +x).
struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
};

using vision::MarkerDirection;  // a track's marker is never kNone

/// A 10 cm x 10 cm arrow marker lying on the floor.
struct Marker {
  Pose2 pose;  // centre; heading = the robot's "up/forward" as it approaches
  MarkerDirection direction = MarkerDirection::kForward;
  bool dark_square = true;  // true: black square with a white arrow; false: the reverse
  double size_m = 0.10;
};

/// One piece of the centre line, with its placement resolved.
struct Segment {
  enum class Kind : std::uint8_t { kStraight, kArc, kGap };
  Kind kind = Kind::kStraight;
  double length_m = 0.0;   // arc length of the piece (for a gap: its straight part)
  double radius_m = 0.0;   // arcs only
  double angle_rad = 0.0;  // arcs: signed turn (positive left); gaps: the corner at the marker
  Pose2 start;             // where the piece starts (gaps: after the corner)
  double s_start_m = 0.0;  // arc length of the track at the piece's start
  bool painted() const { return kind != Kind::kGap; }
};

/// The outcome of checking a track against the marathon laws.
struct LawReport {
  std::vector<std::string> breaches;  // one human-readable line each
  bool ok() const { return breaches.empty(); }
};

/// Nearest point of the centre line to a ground point.
struct Projection {
  double distance_m = 0.0;  // to the centre line (gaps count as their virtual straight)
  double s_m = 0.0;         // arc-length position of the nearest point
  std::size_t segment = 0;  // index of the piece holding it
};

class Track {
 public:
  /// Parses the track YAML of docs/formats.md; `source` names the file in error messages.
  /// Throws stride::host::Error ("SOURCE: what is wrong") on malformed input.
  static Track from_yaml(const std::string& text, const std::string& source);
  /// Reads and parses a track file.
  static Track from_file(const std::string& path);
  /// A built-in track: "circle" (6.2 m, the paper's test), "straight", "s-curve", "hurocup"
  /// (a 28.13 m lap within the marathon laws with a gap of each marker direction; 15 laps are
  /// the full 421.95 m). Throws Error for an unknown name.
  static Track builtin(const std::string& name);
  /// The names builtin() knows.
  static std::vector<std::string> builtin_names();
  /// A built-in name or a file path, walked `laps` times (repeat()). The law check runs:
  /// breaches go to `warnings` (if given), or are thrown as Error when `strict`.
  /// `name_or_file` may also be a with_laps() text, "NAME:laps=N" (a file or built-in of that
  /// exact name wins); its laps multiply `laps`.
  static Track load(const std::string& name_or_file, bool strict,
                    std::vector<std::string>* warnings = nullptr, int laps = 1);
  /// The text that makes load() walk `name_or_file` `laps` times ("NAME:laps=N"; the name
  /// itself for one lap): how `--laps N` reaches a loader that takes only a track name.
  /// Throws Error ("--laps: ...") for laps outside 1..kMaxLaps.
  static std::string with_laps(const std::string& name_or_file, int laps);
  /// Most laps repeat() makes: 100 laps of hurocup are 2.8 km, well past the marathon's 421.95 m.
  static constexpr int kMaxLaps = 100;
  /// Bounds of any track, laps included, so every loop over its length or segments ends soon:
  /// 10 km of line (23 marathons) in at most 10 000 segments.
  static constexpr double kMaxLengthM = 10000.0;
  static constexpr std::size_t kMaxSegments = 10000;

  /// Builds a track from parts (what the YAML and the built-ins do). `segments` need only
  /// kind, length_m, radius_m, angle_rad and, for gaps, `gap_markers` in the same order.
  struct Spec {
    std::string name = "track";
    double line_width_m = 0.04;
    // Red tape on grey concrete, as on the FIRA course of tests/data/images (so the built-ins
    // match data/colors/marathon.yaml).
    std::array<std::uint8_t, 3> line_rgb{150, 25, 40};
    std::array<std::uint8_t, 3> floor_rgb{139, 133, 128};
    Pose2 start;
    std::vector<Segment> segments;
    std::vector<Marker> gap_markers;  // direction and style of each gap's marker, in order
    double finish_s_m = -1.0;         // < 0: the end of the last segment
  };
  static Track from_spec(const Spec& spec);

  const std::string& name() const { return name_; }
  double line_width_m() const { return line_width_m_; }
  const std::array<std::uint8_t, 3>& line_rgb() const { return line_rgb_; }
  const std::array<std::uint8_t, 3>& floor_rgb() const { return floor_rgb_; }
  const Pose2& start() const { return start_; }
  const std::vector<Segment>& segments() const { return segments_; }
  const std::vector<Marker>& markers() const { return markers_; }
  /// Total arc length, gaps included.
  double length_m() const { return length_m_; }
  /// Arc length at which the run is finished (the end, unless the file says otherwise).
  double finish_s_m() const { return finish_s_m_; }
  /// True when the end meets the start (a loop such as the circle).
  bool closed() const { return closed_; }
  /// How many times the lap is walked (repeat()); 1 for a plain track.
  int laps() const { return laps_; }
  /// Arc length of one lap (the whole track when laps() is 1).
  double lap_length_m() const { return length_m_ / laps_; }

  /// The same closed lap walked `laps` times in a row: one track `laps` times as long, its
  /// gaps and markers repeated, finished at the end of the last lap. Throws Error
  /// ("--laps: ...") for laps outside 1..kMaxLaps, for an open track (its end is not its
  /// start, heading included) or for a repeated one.
  Track repeat(int laps) const;

  /// Centre-line pose at arc length s (clamped to [0, length]).
  Pose2 pose_at(double s_m) const;
  /// Nearest centre-line point to (x, y), over the whole track.
  Projection project(double x_m, double y_m) const;
  /// Nearest centre-line point among arc lengths [s_lo, s_hi] (for progress tracking).
  Projection project(double x_m, double y_m, double s_lo_m, double s_hi_m) const;
  /// Distance from (x, y) to the nearest PAINTED line centre (gaps excluded); +inf if none.
  double distance_to_paint_m(double x_m, double y_m) const;
  /// Signed lateral offset of (x, y) from the centre at arc length s (positive: left of it).
  double lateral_offset_m(double x_m, double y_m, double s_m) const;

  /// Checks the laws of docs/method.md §11 (line width, turn radius, corners, gaps, separation).
  /// A repeated track is checked over one lap: its laps lie on each other by design.
  LawReport check_laws() const;

  /// Axis-aligned bounds of the centre line, inflated by `margin_m`: {xmin, ymin, xmax, ymax}.
  std::array<double, 4> bounds(double margin_m) const;

 private:
  std::string name_;
  double line_width_m_ = 0.04;
  std::array<std::uint8_t, 3> line_rgb_{};
  std::array<std::uint8_t, 3> floor_rgb_{};
  Pose2 start_;
  std::vector<Segment> segments_;
  std::vector<Marker> markers_;
  double length_m_ = 0.0;
  double finish_s_m_ = 0.0;
  bool closed_ = false;
  int laps_ = 1;
};

/// Nearest point of one segment to (x, y): distance and arc length along it (0..length).
void project_on_segment(const Segment& segment, double x_m, double y_m, double& distance_m,
                        double& along_m);

/// Follows a robot's progress along a track without jumping between nearby laps or sides:
/// each update searches only a window around the last arc length.
class ProgressTracker {
 public:
  /// A position farther than this from the line's centre is off the track (the marathon rule)
  /// and earns no progress.
  static constexpr double kOnTrackM = 0.50;
  explicit ProgressTracker(const Track& track, double window_m = 1.0);
  /// Feeds the robot's ground position; returns its projection on the track.
  Projection update(double x_m, double y_m);
  double s_m() const { return s_m_; }
  /// True once the arc-length progress has reached the track's finish.
  bool finished() const { return finished_; }

 private:
  const Track* track_;
  double window_m_;
  double s_m_ = 0.0;
  bool finished_ = false;
};

}  // namespace stride::sim
