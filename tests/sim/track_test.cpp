// The track model: built-ins, YAML, geometry queries, law checks, progress and finish.
#include "track/track.h"

#include <gtest/gtest.h>

#include <cmath>

#include "cli.h"

namespace {

using namespace stride::sim;
constexpr double kPi = 3.14159265358979323846;

TEST(Track, CircleIsThePapersSixPointTwoMetres) {
  const Track t = Track::builtin("circle");
  EXPECT_NEAR(t.length_m(), 6.2, 1e-9);
  EXPECT_TRUE(t.closed());
  const double r = 6.2 / (2 * kPi);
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
  EXPECT_THROW(Track::load("circle", true), stride::host::UsageError);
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
  EXPECT_NEAR(t.finish_s_m(), 3.0 + 1.5 * kPi, 1e-9);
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
  } catch (const stride::host::UsageError& e) {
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
  EXPECT_THROW(Track::load("/no/such/track.yaml", false), stride::host::UsageError);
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
  const double r = 6.2 / (2 * kPi);
  for (int k = 0; k <= 400; ++k) {
    const double a = 2 * kPi * k / 400.0;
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

TEST(Track, BuiltinsAreKnown) {
  EXPECT_EQ(Track::builtin_names().size(), 3u);
  EXPECT_THROW(Track::builtin("moon"), stride::host::UsageError);
  EXPECT_TRUE(Track::builtin("straight").check_laws().ok());
}

}  // namespace
