// The track model: built-ins, YAML, geometry queries, law checks, progress and finish.
#include "track/track.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "stride/host/error.h"
#include "stride/math/se2.h"

namespace {

using namespace stride::sim;
using stride::math::kPiDouble;

TEST(Track, CircleIsThePapersSixPointTwoMetres) {
  const Track t = Track::builtin("circle");
  EXPECT_NEAR(t.length_m(), 6.2, 1e-9);
  EXPECT_TRUE(t.closed());
  const double r = 6.2 / (2 * kPiDouble);
  // A left turn from (0,0) heading +x: centre (0, r).
  const Pose2 half = t.pose_at(3.1);
  EXPECT_NEAR(half.x_m, 0.0, 1e-9);
  EXPECT_NEAR(half.y_m, 2 * r, 1e-9);
  EXPECT_NEAR(t.project(0.0, r).distance_m, r, 1e-9);       // the centre
  EXPECT_NEAR(t.project(0.0, -0.2).distance_m, 0.2, 1e-9);  // outside
  const Projection p = t.project(r + 0.1, r);               // beside the quarter point
  EXPECT_NEAR(p.distance_m, 0.1, 1e-9);
  EXPECT_NEAR(p.s_m, 6.2 / 4, 1e-9);
  // The paper's circle has r = 0.987 m < 1 m: reported as a breach of the laws.
  const LawReport laws = t.check_laws();
  ASSERT_EQ(laws.breaches.size(), 1u);
  EXPECT_NE(laws.breaches[0].find("turn radius"), std::string::npos);
  EXPECT_THROW(Track::load("circle", true), stride::host::Error);
  std::vector<std::string> warnings;
  EXPECT_NO_THROW(Track::load("circle", false, &warnings));
  EXPECT_EQ(warnings.size(), 1u);
}

TEST(Track, SCurveEndsWhereGeometrySays) {
  const Track t = Track::builtin("s-curve");
  EXPECT_TRUE(t.check_laws().ok());
  // 1.5 straight, left 90 on r 1.5, right 90 on r 1.5, 1.5 straight: finishes at (6, 3),
  // heading 0, and the line runs on 0.6 m past the finish.
  const Pose2 end = t.pose_at(t.finish_s_m());
  EXPECT_NEAR(end.x_m, 1.5 + 1.5 + 1.5 + 1.5, 1e-9);
  EXPECT_NEAR(end.y_m, 3.0, 1e-9);
  EXPECT_NEAR(end.heading_rad, 0.0, 1e-9);
  EXPECT_NEAR(t.finish_s_m(), 3.0 + 1.5 * kPiDouble, 1e-9);
  EXPECT_NEAR(t.length_m(), t.finish_s_m() + 0.6, 1e-9);
}

TEST(Track, YamlWithGapAndMarker) {
  const Track t = Track::from_yaml(R"(
line:  {width_m: 0.05, rgb: [200, 30, 30]}
floor: {rgb: [90, 140, 80]}
start: {x: 1.0, y: 2.0, heading_deg: 90}
segments:
  - straight: 2.0
  - gap: {length: 1.5, marker: right}
  - arc: {radius: 1.2, angle_deg: -45}
finish: end
)",
                                   "t.yaml");
  EXPECT_EQ(t.line_rgb()[0], 200);
  EXPECT_NEAR(t.line_width_m(), 0.05, 1e-12);
  ASSERT_EQ(t.markers().size(), 1u);
  EXPECT_EQ(t.markers()[0].direction, MarkerDirection::kRight);
  // Marker 0.10 m beyond the line's end (1, 4), along the old heading (+y).
  EXPECT_NEAR(t.markers()[0].pose.x_m, 1.0, 1e-9);
  EXPECT_NEAR(t.markers()[0].pose.y_m, 4.1, 1e-9);
  // The gap turns right (heading 0) and runs 1.5 m: the arc starts at (2.5, 4).
  EXPECT_NEAR(t.segments()[2].start.x_m, 2.5, 1e-9);
  EXPECT_NEAR(t.segments()[2].start.y_m, 4.0, 1e-9);
  EXPECT_NEAR(t.segments()[2].start.heading_rad, 0.0, 1e-9);
  EXPECT_TRUE(t.check_laws().ok());
  // The gap is not painted; its virtual centre line still counts for "left the track".
  EXPECT_GT(t.distance_to_paint_m(1.75, 4.0), 0.5);
  EXPECT_NEAR(t.project(1.75, 4.0).distance_m, 0.0, 1e-9);
  EXPECT_NEAR(t.lateral_offset_m(1.1, 3.0, 2.0 - 1.0), -0.1, 1e-9);  // right of the line
}

void expect_error(const std::string& yaml, const std::string& what) {
  try {
    Track::from_yaml(yaml, "bad.yaml");
    FAIL() << "accepted " << what;
  } catch (const stride::host::Error& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
  }
}

TEST(Track, MalformedYamlIsRefusedNamingTheField) {
  expect_error("segments: [{straight: -1}]", "segments[0].straight");
  expect_error("segments: [{spiral: 2}]", "unknown segment 'spiral'");
  expect_error("segments: []", "'segments'");
  expect_error("segments: [{gap: {length: 1, marker: up}}]", "marker must be");
  expect_error("line: {rgb: [1, 2]}\nsegments: [{straight: 1}]", "line.rgb");
  expect_error("segments: [{arc: {radius: 1}}]", "angle_deg");
  expect_error(": : :", "bad.yaml");
  EXPECT_THROW(Track::load("/no/such/track.yaml", false), stride::host::Error);
}

TEST(Track, ABaseTrackInOtherColoursKeepsItsCourse) {
  const Track hurocup = Track::builtin("hurocup");
  const Track recoloured = Track::from_yaml(
      "base: hurocup\nline: {width_m: 0.05, rgb: [240, 240, 235]}\nfloor: {rgb: [40, 110, 50]}",
      "white-green.yaml");
  EXPECT_EQ(recoloured.name(), "white-green.yaml");
  EXPECT_NEAR(recoloured.length_m(), hurocup.length_m(), 1e-12);
  EXPECT_NEAR(recoloured.finish_s_m(), hurocup.finish_s_m(), 1e-12);
  EXPECT_TRUE(recoloured.closed());
  ASSERT_EQ(recoloured.segments().size(), hurocup.segments().size());
  ASSERT_EQ(recoloured.markers().size(), hurocup.markers().size());
  for (std::size_t k = 0; k < hurocup.markers().size(); ++k) {
    EXPECT_EQ(recoloured.markers()[k].direction, hurocup.markers()[k].direction);
    EXPECT_EQ(recoloured.markers()[k].dark_square, hurocup.markers()[k].dark_square);
  }
  EXPECT_EQ(recoloured.line_rgb(), (std::array<std::uint8_t, 3>{240, 240, 235}));
  EXPECT_EQ(recoloured.floor_rgb(), (std::array<std::uint8_t, 3>{40, 110, 50}));
  EXPECT_DOUBLE_EQ(recoloured.line_width_m(), 0.05);
  // A start moves the whole course.
  const Track moved = Track::from_yaml("base: straight\nstart: {x: 1, y: 2, heading_deg: 90}", "m");
  EXPECT_NEAR(moved.pose_at(1.0).x_m, 1.0, 1e-9);
  EXPECT_NEAR(moved.pose_at(1.0).y_m, 3.0, 1e-9);
  EXPECT_NEAR(moved.finish_s_m(), Track::builtin("straight").finish_s_m(), 1e-12);
}

TEST(Track, ABaseIsABuiltinAndGivesTheCourseAlone) {
  expect_error("base: marathon", "unknown built-in track 'marathon' (circle, hurocup");
  expect_error("base: [hurocup]", "base");
  expect_error("base: circle\nsegments: [{straight: 1}]", "segments: not with base");
  expect_error("base: circle\nfinish: 3", "finish: not with base");
}

TEST(Track, LawBreachesAreFound) {
  const Track narrow = Track::from_yaml("line: {width_m: 0.02}\nsegments: [{straight: 3}]", "n");
  EXPECT_EQ(narrow.check_laws().breaches.size(), 1u);
  const Track tight = Track::from_yaml("segments: [{arc: {radius: 0.5, angle_deg: 90}}]", "t");
  EXPECT_EQ(tight.check_laws().breaches.size(), 1u);
  const Track long_gap = Track::from_yaml(
      "segments: [{straight: 2}, {gap: {length: 2.5, marker: forward}}, {straight: 2}]", "g");
  EXPECT_EQ(long_gap.check_laws().breaches.size(), 1u);
  // A hairpin whose legs run 0.6 m apart: segments closer than 1 m.
  const Track hairpin = Track::from_yaml(
      "segments: [{straight: 4}, {gap: {length: 0.6, marker: left}}, {gap: {length: 0.01, marker: "
      "left}}, {straight: 4}]",
      "h");
  bool found = false;
  for (const auto& b : hairpin.check_laws().breaches) found |= b.find("apart") != std::string::npos;
  EXPECT_TRUE(found);
  // A loop back across the first straight: a crossing.
  const Track eight = Track::from_yaml(
      "segments: [{straight: 3}, {arc: {radius: 1, angle_deg: 270}}, {straight: 2}]", "e");
  EXPECT_FALSE(eight.check_laws().ok());
}

TEST(Track, ProgressAndFinishOnTheCircle) {
  const Track t = Track::builtin("circle");
  ProgressTracker progress(t);
  EXPECT_FALSE(progress.finished());
  const double r = 6.2 / (2 * kPiDouble);
  for (int k = 0; k <= 400; ++k) {
    const double a = 2 * kPiDouble * k / 400.0;
    // 5 cm outside the line all the way round.
    const Projection p = progress.update((r + 0.05) * std::sin(a), r - (r + 0.05) * std::cos(a));
    EXPECT_NEAR(p.distance_m, 0.05, 1e-6);
    if (k < 395) {
      EXPECT_FALSE(progress.finished()) << k;
    }
  }
  EXPECT_TRUE(progress.finished());
  EXPECT_NEAR(progress.s_m(), 6.2, 0.03);
}

TEST(Track, HurocupIsALapWithinTheLawsWithAGapOfEachDirection) {
  const Track t = Track::builtin("hurocup");
  const LawReport laws = t.check_laws();
  EXPECT_TRUE(laws.ok()) << (laws.ok() ? "" : laws.breaches[0]);
  EXPECT_NO_THROW(Track::load("hurocup", true));  // --strict
  EXPECT_TRUE(t.closed());
  const Pose2 end = t.pose_at(t.length_m());
  EXPECT_NEAR(std::remainder(end.heading_rad - t.start().heading_rad, 2 * kPiDouble), 0.0, 1e-9);
  EXPECT_NEAR(t.length_m(), 421.95 / 15, 1e-9);
  EXPECT_NEAR(t.finish_s_m(), t.length_m(), 1e-12);
  EXPECT_EQ(t.laps(), 1);
  // A kid-size field: a lap of 15-30 m on a patch of at most 12 x 10 m.
  const auto b = t.bounds(0.0);
  EXPECT_LT(b[2] - b[0], 12.0);
  EXPECT_LT(b[3] - b[1], 10.0);
  int directions[4] = {0, 0, 0, 0};  // indexed by MarkerDirection
  bool dark = false, light = false;
  for (const Marker& m : t.markers()) {
    ++directions[static_cast<int>(m.direction)];
    (m.dark_square ? dark : light) = true;
  }
  EXPECT_GE(directions[static_cast<int>(MarkerDirection::kForward)], 1);
  EXPECT_GE(directions[static_cast<int>(MarkerDirection::kLeft)], 1);
  EXPECT_GE(directions[static_cast<int>(MarkerDirection::kRight)], 1);
  EXPECT_TRUE(dark && light);  // both polarities of the laws
  // Each gap's line resumes `length` m away in the marker's direction; no gap exceeds 2 m; no
  // arc is tighter than 1 m.
  std::size_t gap = 0;
  for (const Segment& seg : t.segments()) {
    if (seg.kind == Segment::Kind::kArc) {
      EXPECT_GE(seg.radius_m, 1.0);
      EXPECT_LE(std::abs(seg.angle_rad), kPiDouble / 2 + 1e-9);
    }
    if (seg.kind != Segment::Kind::kGap) continue;
    EXPECT_LE(seg.length_m, 2.0);
    const Marker& m = t.markers()[gap++];
    const double turn = std::remainder(seg.start.heading_rad - m.pose.heading_rad, 2 * kPiDouble);
    const double want = m.direction == MarkerDirection::kLeft    ? kPiDouble / 2
                        : m.direction == MarkerDirection::kRight ? -kPiDouble / 2
                                                                 : 0.0;
    EXPECT_NEAR(turn, want, 1e-9);
    EXPECT_GT(t.distance_to_paint_m(m.pose.x_m, m.pose.y_m), 0.05);  // the marker is off paint
  }
  EXPECT_EQ(gap, t.markers().size());
}

TEST(Track, LapsMultiplyTheLength) {
  const Track one = Track::builtin("hurocup");
  const Track full = Track::load("hurocup", true, nullptr, 15);
  EXPECT_NEAR(full.length_m(), 421.95, 1e-9);  // the marathon's distance
  EXPECT_NEAR(full.finish_s_m(), 421.95, 1e-9);
  EXPECT_NEAR(full.lap_length_m(), one.length_m(), 1e-9);
  EXPECT_EQ(full.laps(), 15);
  EXPECT_EQ(full.markers().size(), 15 * one.markers().size());
  EXPECT_EQ(full.segments().size(), 15 * one.segments().size());
  EXPECT_TRUE(full.check_laws().ok());  // the laps lie on each other: one lap is checked
  for (int lap = 0; lap <= 15; ++lap) {
    const Pose2 p = full.pose_at(lap * one.length_m());
    EXPECT_NEAR(p.x_m, one.start().x_m, 1e-6) << lap;
    EXPECT_NEAR(p.y_m, one.start().y_m, 1e-6) << lap;
  }
  // The same markers, lap after lap.
  for (std::size_t k = 0; k < full.markers().size(); ++k) {
    const Marker& a = full.markers()[k];
    const Marker& b = one.markers()[k % one.markers().size()];
    EXPECT_EQ(a.direction, b.direction);
    EXPECT_NEAR(a.pose.x_m, b.pose.x_m, 1e-6);
    EXPECT_NEAR(a.pose.y_m, b.pose.y_m, 1e-6);
  }
  // The text form that --laps hands to a loader taking only a name.
  EXPECT_EQ(Track::with_laps("hurocup", 1), "hurocup");
  const Track text = Track::load(Track::with_laps("hurocup", 3), true);
  EXPECT_NEAR(text.length_m(), 3 * one.length_m(), 1e-9);
  EXPECT_NEAR(Track::load(Track::with_laps("hurocup", 2), true, nullptr, 3).length_m(),
              6 * one.length_m(), 1e-9);
  // The circle repeats too (its breach reported once, not once a lap).
  std::vector<std::string> warnings;
  EXPECT_NEAR(Track::load("circle", false, &warnings, 4).length_m(), 4 * 6.2, 1e-9);
  EXPECT_EQ(warnings.size(), 1u);
}

TEST(Track, ProgressCountsLapAfterLapAndFinishesOnlyAtTheLast) {
  const Track t = Track::load("hurocup", true, nullptr, 3);
  ProgressTracker progress(t);
  const double step = 0.05;
  for (double s = 0.0; s <= t.length_m() + 1e-9; s += step) {
    // 3 cm beside the line (across the gaps too, where the centre line is virtual).
    const Pose2 p = t.pose_at(s);
    progress.update(p.x_m - 0.03 * std::sin(p.heading_rad), p.y_m + 0.03 * std::cos(p.heading_rad));
    if (s < t.length_m() - 0.1) {
      ASSERT_FALSE(progress.finished()) << s;
      EXPECT_NEAR(progress.s_m(), s, 0.06) << s;
    }
  }
  progress.update(t.start().x_m, t.start().y_m);
  EXPECT_TRUE(progress.finished());
  EXPECT_NEAR(progress.s_m(), t.length_m(), 0.06);
}

TEST(Track, BadLapsAreOneClearError) {
  const auto message = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const stride::host::Error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  for (const int bad : {0, -1, -100, Track::kMaxLaps + 1, 1000000}) {
    const std::string m = message([&] { (void)Track::load("hurocup", false, nullptr, bad); });
    EXPECT_EQ(m.rfind("--laps: must be 1..", 0), 0u) << bad << ": " << m;
    EXPECT_NE(m.find(std::to_string(bad)), std::string::npos) << m;
    EXPECT_EQ(message([&] { (void)Track::with_laps("hurocup", bad); }).rfind("--laps:", 0), 0u);
  }
  for (const char* text : {"hurocup:laps=", "hurocup:laps=x", "hurocup:laps=-2", "hurocup:laps=0",
                           "hurocup:laps=99999999", "hurocup:laps=2.5"}) {
    const std::string m = message([&] { (void)Track::load(text, false); });
    EXPECT_EQ(m.rfind("--laps:", 0), 0u) << text << ": " << m;
  }
  // The product of both counts is bounded too.
  EXPECT_EQ(
      message([&] { (void)Track::load("hurocup:laps=50", false, nullptr, 3); }).rfind("--laps:", 0),
      0u);
  // An open course has no laps.
  const std::string open = message([&] { (void)Track::load("straight", false, nullptr, 2); });
  EXPECT_NE(open.find("not a closed lap"), std::string::npos) << open;
  EXPECT_EQ(open.rfind("--laps:", 0), 0u) << open;
  EXPECT_NE(message([&] { (void)Track::load("nowhere:laps=2", false); }).find("nowhere"),
            std::string::npos);
  EXPECT_NE(message([&] { (void)Track::load("moon", false); }).find("hurocup"),
            std::string::npos);  // the unknown-name error lists the built-ins
}

TEST(Track, BuiltinsAreKnown) {
  EXPECT_EQ(Track::builtin_names().size(), 4u);
  EXPECT_TRUE(Track::builtin("hurocup").check_laws().ok());
  EXPECT_THROW(Track::builtin("moon"), stride::host::Error);
  EXPECT_TRUE(Track::builtin("straight").check_laws().ok());
}

}  // namespace
