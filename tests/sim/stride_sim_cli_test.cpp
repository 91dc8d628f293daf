// stride-sim's command line: results on stdout, bad input -> one line on stderr, non-zero exit.
#include <gtest/gtest.h>
#include "tool_run.h"

#include <array>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

struct Result {
  int code = 0;
  std::string out, err;
};

Result run(const std::string& args) {
  const stride::test::ToolRun t =
      stride::test::run_command(std::string(STRIDE_SIM_BIN) + " " + args);
  return Result{t.status, t.out, t.err};
}

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(StrideSimCli, StandPrintsTheContractsFields) {
  const Result r = run("stand --seconds 2");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* field : {"\"fell\":false", "\"com_drift_m\"", "\"min_com_height_m\""}) {
    EXPECT_NE(r.out.find(field), std::string::npos) << r.out;
  }
}

// A rest between repetitions (of a standing library's motion) is stood but not timed or metered
// as the motion: each repetition still takes the motion's duration and still advances by its
// steps.
TEST(StrideSimCli, MotionWithARestMeasuresEachRepetitionToTheRestsEnd) {
  const Result r = run("motion --name step_forward --repeat 2 --rest 0.3 --library " +
                       std::string(STRIDE_SOURCE_DIR) + "/data/motions/hit2_standing.yaml");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["completed"].get<int>(), 2) << r.out;
  EXPECT_NEAR(j["duration_s"].get<double>(), j["nominal_duration_s"].get<double>(), 0.05) << r.out;
  EXPECT_NEAR(j["dx"].get<double>(), 0.04, 0.015) << r.out;
  EXPECT_FALSE(j["fell"].get<bool>()) << r.out;
}

// The chained library's walks follow each other without a join or a rest: the sequence takes
// the sum of the motions' durations and walks the sum of their displacements.
TEST(StrideSimCli, MotionSequencePlaysChainedWalksBackToBack) {
  const Result r = run("motion --library " + std::string(STRIDE_SOURCE_DIR) +
                       "/data/motions/hit2.yaml --sequence walk_start,forward_short,walk_stop");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto s = nlohmann::json::parse(r.out).at("sequence");
  EXPECT_EQ(s["completed"].get<int>(), 3) << r.out;
  EXPECT_NEAR(s["time_s"].get<double>(), 1.02 + 0.80 + 0.78, 0.03) << r.out;
  EXPECT_NEAR(s["path_m"].get<double>(), 0.1125 + 0.15 + 0.0375, 0.06) << r.out;
  EXPECT_GT(s["speed_m_s"].get<double>(), 0.08) << r.out;
  EXPECT_FALSE(nlohmann::json::parse(r.out)["fell"].get<bool>()) << r.out;
}

TEST(StrideSimCli, RenderWritesAPng) {
  const std::string out = testing::TempDir() + "/stride_sim_render.png";
  std::remove(out.c_str());
  const Result r = run("render --track circle --pose 0,0,0 --out " + out + " --light-seed 3");
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream png(out, std::ios::binary);
  char magic[4] = {};
  png.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

// The parameter file is read, and a tuning flag overrides it: without the planner (from the
// file or from --no-planner) no cycle is planned; with the shipped file, cycles are.
// `track` resolves the built-in lap: its length, its three markers (one per direction) lying on
// the lap where its gaps begin, the law check, and a picture on request.
TEST(StrideSimCli, TrackPrintsTheGeometryMarkersAndLaws) {
  const std::string picture = testing::TempDir() + "/stride_sim_track.png";
  std::remove(picture.c_str());
  const Result r = run("track --track hurocup --laps 2 --picture " + picture);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["lap_length_m"].get<double>(), 28.13, 0.005) << r.out;
  EXPECT_NEAR(j["length_m"].get<double>(), 2 * 28.13, 0.01) << r.out;
  EXPECT_EQ(j["laps"].get<int>(), 2);
  EXPECT_TRUE(j["laws"]["ok"].get<bool>()) << r.out;
  ASSERT_EQ(j["markers"].size(), 6u) << r.out;
  std::array<int, 3> seen{};  // forward, left, right on the first lap
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& m = j["markers"][k];
    const std::string dir = m["direction"].get<std::string>();
    seen[dir == "forward" ? 0 : dir == "left" ? 1 : 2] += 1;
    EXPECT_LT(m["s_m"].get<double>(), 28.13);
  }
  EXPECT_EQ(seen, (std::array<int, 3>{1, 1, 1}));
  double gaps_m = 0.0;
  for (const auto& seg : j["segments"]) {
    if (seg["kind"] == "gap") gaps_m += seg["length_m"].get<double>();
  }
  EXPECT_GT(gaps_m, 0.0);
  std::ifstream png(picture, std::ios::binary);
  char magic[4] = {};
  png.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");

  const Result bad = run("track --track no-such-track");
  EXPECT_EQ(bad.code, 1);
  EXPECT_EQ(lines(bad.err), 1) << bad.err;
  EXPECT_TRUE(bad.out.empty());
}

TEST(StrideSimCli, MarathonTakesItsParamsFileAndTheFlagsOverIt) {
  const std::string dir = testing::TempDir();
  const std::string no_planner = dir + "/no_planner.yaml";
  std::ofstream(no_planner) << "plan:\n  use_planner: false\n";
  const std::string course = std::string(" --track ") + STRIDE_TEST_DATA_DIR +
                             "/marathon/short-straight.yaml --max-seconds 20 --lcm-url memq:// "
                             "--out " +
                             dir + "/params-run";
  const auto planned = [&](const std::string& args) {
    const Result r = run("marathon" + course + args);
    EXPECT_EQ(r.code, 0) << args << ": " << r.err;
    return nlohmann::json::parse(r.out)["planned_cycles"].get<int>();
  };
  EXPECT_GT(planned(""), 0);
  EXPECT_EQ(planned(" --params " + no_planner), 0);
  EXPECT_EQ(planned(" --no-planner"), 0);
}

TEST(StrideSimCli, BadInputIsOneLineAndNonZero) {
  const std::string dir = testing::TempDir();
  {
    std::ofstream bad(dir + "/not_a_robot.urdf");
    bad << "hello";
    std::ofstream nojoint(dir + "/nojoint.urdf");
    nojoint << "<robot name='x'><link name='a'><inertial><mass value='1'/>"
               "<inertia ixx='0.001' ixy='0' ixz='0' iyy='0.001' iyz='0' izz='0.001'/>"
               "</inertial></link></robot>";
    std::ofstream track(dir + "/bad_track.yaml");
    track << "segments: [{straight: -2}]";
    std::ofstream params(dir + "/bad_params.yaml");
    params << "decision:\n  lookahead_m: 7\n";
  }
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"stand --robot /no/such.urdf", "/no/such.urdf"},
      {"stand --robot " + dir + "/not_a_robot.urdf", "not_a_robot.urdf"},
      {"stand --robot " + dir + "/nojoint.urdf", "no movable"},
      {"stand --seconds -1", "--seconds"},
      {"render --track nowhere --pose 0,0,0 --out " + dir + "/x.png", "--track"},
      {"render --track " + dir + "/bad_track.yaml --pose 0,0,0 --out " + dir + "/x.png",
       "bad_track.yaml"},
      {"render --track circle --pose 0,0 --out " + dir + "/x.png", "--pose"},
      {"render --track circle --pose 0,0,0 --out " + dir + "/x.jpg", "--out"},
      {"render --track circle --pose 0,0,0 --out " + dir + "/x.png --strict", "laws"},
      {"motion --name no_such_motion", "no_such_motion"},
      {std::string("motion --name forward --robot ") + STRIDE_TEST_DATA_DIR + "/sim/kid20.urdf",
       "kid20.urdf"},
      {"motion --name forward --repeat 0", "--repeat"},
      {"motion --name forward --rest -1", "--rest"},
      {"marathon --params /no/such/params.yaml --max-seconds 1", "/no/such/params.yaml"},
      {"marathon --params " + dir + "/bad_params.yaml --max-seconds 1",
       "bad_params.yaml: decision.lookahead_m: 7 is out of range [0.05, 2]"},
      {"marathon --look-ahead 3 --max-seconds 1", "--look-ahead"},
      {"marathon --tilt-gain 5 --max-seconds 1", "--tilt-gain"},
      // NaN and infinities fail every float flag's range (CLI11's own Range lets NaN through).
      {"marathon --tilt-gain nan --max-seconds 1", "--tilt-gain"},
      {"marathon --look-ahead inf --max-seconds 1", "--look-ahead"},
      {"motion --name forward --rest nan", "--rest"},
      {"render --track circle --pose 0,0,0 --neck-pitch-deg nan --out " + dir + "/x.png",
       "--neck-pitch-deg"},
      {"marathon --perception-ms -1 --max-seconds 1", "--perception-ms"},
      {"marathon --perception-ms nan --max-seconds 1", "--perception-ms"},
      {"marathon --randomize -1 --max-seconds 1", "--randomize"},
      {"motion --name forward --randomize 2 --update", "--update"},
  };
  for (const auto& [args, expect] : cases) {
    const Result r = run(args);
    EXPECT_NE(r.code, 0) << args;
    EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find(expect), std::string::npos) << args << ": " << r.err;
    EXPECT_EQ(r.out, "") << args;
  }
}

}  // namespace
