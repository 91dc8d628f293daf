// stride-plan as a user runs it: the JSON of docs/formats.md, agreement with the core planner, and
// one clear stderr line with a non-zero exit for every kind of bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include "tool_run.h"

#include <array>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "stride/math/se2.h"
#include "stride/planner/local_planner.h"

namespace {

struct Run {
  int exit_code = -1;
  std::string out;
  std::string err;
};

const std::string kData = STRIDE_TEST_DATA_DIR "/planner/";
const std::string kSix = kData + "six_motions.yaml";

Run run_tool(const std::string& args) {
  const stride::test::ToolRun t =
      stride::test::run_command(std::string("'") + STRIDE_PLAN_EXE + "' " + args + " </dev/null");
  Run r;
  r.exit_code = t.status;
  r.out = t.out;
  r.err = t.err;
  return r;
}

nlohmann::json plan(const std::string& args) {
  const Run r = run_tool(args);
  EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
  EXPECT_EQ(r.err, "");
  return nlohmann::json::parse(r.out, nullptr, /*allow_exceptions=*/false);
}

std::vector<std::string> names(const nlohmann::json& sequence) {
  std::vector<std::string> out;
  for (const auto& n : sequence) out.push_back(n.get<std::string>());
  return out;
}

// The same motions as six_motions.yaml, for the core planner.
const std::array<stride::planner::BasicMotion, 6> kSixMotions = {{
    {0.06f, 0.0f, 0.0f, 0.8f, 12.0f},
    {-0.04f, 0.0f, 0.0f, 0.8f, 11.0f},
    {0.0f, 0.03f, 0.0f, 0.8f, 10.0f},
    {0.0f, -0.03f, 0.0f, 0.8f, 10.0f},
    {0.0f, 0.0f, stride::math::deg_to_rad(20.0f), 0.8f, 9.0f},
    {0.0f, 0.0f, stride::math::deg_to_rad(-20.0f), 0.8f, 9.0f},
}};
const char* const kSixNames[] = {"forward", "backward", "left", "right", "turn_left", "turn_right"};

TEST(StridePlanTool, PrintsExactlyTheContractFields) {
  const auto j = plan("--library " + kSix + " --goal 0.12,0,0 --horizon 3 --method exact");
  ASSERT_TRUE(j.is_object());
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"end_pose", "energy", "evaluated", "plan_us", "reached",
                                            "sequence", "status"}));
  EXPECT_EQ(j["status"], "exact");
  EXPECT_EQ(j["reached"], true);
  EXPECT_EQ(names(j["sequence"]), (std::vector<std::string>{"forward", "forward"}));
  EXPECT_DOUBLE_EQ(j["energy"].get<double>(), 24.0);
  ASSERT_EQ(j["end_pose"].size(), 3u);
  EXPECT_NEAR(j["end_pose"][0].get<double>(), 0.12, 1e-6);
  EXPECT_NEAR(j["end_pose"][1].get<double>(), 0.0, 1e-6);
  EXPECT_NEAR(j["end_pose"][2].get<double>(), 0.0, 1e-6);
  EXPECT_GE(j["plan_us"].get<double>(), 0.0);
  EXPECT_GT(j["evaluated"].get<int>(), 0);
}

TEST(StridePlanTool, AgreesWithTheCorePlanner) {
  const stride::planner::MotionTable table{kSixMotions.data(), kSixMotions.size()};
  const char* goals[] = {"0.2,0.05,30", "-0.05,0.1,-45", "0.1,-0.1,90", "0.3,0,0", "0,0,180"};
  for (const char* goal : goals) {
    for (int horizon : {2, 4, 5}) {
      const auto j = plan("--library " + kSix + " --goal " + goal + " --horizon " +
                          std::to_string(horizon) + " --method exact");
      double v[3];
      std::sscanf(goal, "%lf,%lf,%lf", &v[0], &v[1], &v[2]);
      stride::planner::PlanRequest request;
      request.goal = stride::math::Pose2{
          static_cast<float>(v[0]), static_cast<float>(v[1]),
          stride::math::wrap_angle(static_cast<float>(v[2] * stride::math::kPiDouble / 180.0))};
      request.horizon = static_cast<std::size_t>(horizon);
      stride::planner::Plan core;
      ASSERT_TRUE(stride::ok(stride::planner::plan_exact(table, request, core)));
      std::vector<std::string> expected;
      for (std::size_t i = 0; i < core.count; ++i) expected.push_back(kSixNames[core.motion[i]]);
      EXPECT_EQ(names(j["sequence"]), expected) << goal << " h" << horizon;
      EXPECT_EQ(j["reached"].get<bool>(), core.reached) << goal << " h" << horizon;
      EXPECT_NEAR(j["energy"].get<double>(), static_cast<double>(core.energy), 1e-4);
      EXPECT_EQ(j["evaluated"].get<std::uint32_t>(), core.evaluated);
    }
  }
}

TEST(StridePlanTool, TolerancesAndTheFallbackShowInTheAnswer) {
  // 15 deg off: within a 20 deg tolerance one forward step reaches; within 10 deg it needs a turn.
  auto j =
      plan("--library " + kSix + " --goal 0.06,0,15 --horizon 3 --method exact --angle-tol 20");
  EXPECT_EQ(names(j["sequence"]), (std::vector<std::string>{"forward"}));
  j = plan("--library " + kSix + " --goal 0.06,0,15 --horizon 3 --method exact");
  EXPECT_EQ(j["reached"], true);
  EXPECT_EQ(j["sequence"].size(), 2u);
  // A tight position tolerance turns a reachable goal into the fallback.
  j = plan("--library " + kSix + " --goal 0.07,0,0 --horizon 1 --method exact --pos-tol 0.005");
  EXPECT_EQ(j["reached"], false);
  EXPECT_EQ(names(j["sequence"]), (std::vector<std::string>{"forward"}));
  // Out of reach: nearest.
  j = plan("--library " + kSix + " --goal 1,0,0 --horizon 2 --method exact");
  EXPECT_EQ(j["reached"], false);
  EXPECT_EQ(names(j["sequence"]), (std::vector<std::string>{"forward", "forward"}));
}

TEST(StridePlanTool, RandomRepeatsWithItsSeedAndRespectsItsBudget) {
  const std::string args =
      "--library " + kSix + " --goal 0.15,0.04,25 --horizon 4 --method random --seed 7";
  auto a = plan(args + " --samples 300");
  auto b = plan(args + " --samples 300");
  EXPECT_EQ(a["sequence"], b["sequence"]);
  EXPECT_EQ(a["energy"], b["energy"]);
  EXPECT_EQ(a["evaluated"], b["evaluated"]);
  EXPECT_LE(a["evaluated"].get<int>(), 300);
  const auto exact = plan("--library " + kSix + " --goal 0.15,0.04,25 --horizon 4 --method exact");
  if (a["reached"].get<bool>()) {
    EXPECT_GE(a["energy"].get<double>(), exact["energy"].get<double>());
  }
  const auto small = plan(args + " --samples 5");
  EXPECT_LE(small["evaluated"].get<int>(), 5);
}

TEST(StridePlanTool, ANodeBudgetGivesTheBestPlanSoFarFlaggedAsSuch) {
  const std::string args = "--library " + kSix + " --goal 0.12,0,0 --horizon 3 --method exact";
  EXPECT_EQ(plan(args)["status"], "exact");
  // The root, the six single motions and three pairs: forward alone is the nearest so far.
  auto j = plan(args + " --max-nodes 10");
  EXPECT_EQ(j["status"], "budget");
  EXPECT_EQ(j["reached"], false);
  EXPECT_EQ(j["evaluated"], 10);
  EXPECT_EQ(names(j["sequence"]), (std::vector<std::string>{"forward"}));
  j = plan(args + " --max-nodes 1");
  EXPECT_EQ(j["status"], "none");
  EXPECT_EQ(j["sequence"].size(), 0u);
  // A generous time budget changes nothing.
  j = plan(args + " --time-budget-ms 60000");
  EXPECT_EQ(j["status"], "exact");
  EXPECT_EQ(names(j["sequence"]), (std::vector<std::string>{"forward", "forward"}));
}

// Bad input: non-zero exit, nothing on stdout, exactly one stderr line containing `mention`.
void expect_refused(const std::string& args, const std::string& mention) {
  const Run r = run_tool(args);
  EXPECT_NE(r.exit_code, 0) << args;
  EXPECT_GT(r.exit_code, 0) << args << " (crashed?)";
  EXPECT_EQ(r.out, "") << args;
  ASSERT_FALSE(r.err.empty()) << args;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << args << ": more than one line:\n" << r.err;
  EXPECT_NE(r.err.find(mention), std::string::npos) << args << ": " << r.err;
}

TEST(StridePlanTool, RefusesBadFlags) {
  const std::string lib = "--library " + kSix;
  expect_refused(lib + " --goal 0.1,0,0 --horizon 3 --method astar", "--method");
  expect_refused(lib + " --goal 0.1,0,0 --horizon 0 --method exact", "--horizon");
  expect_refused(lib + " --goal 0.1,0,0 --horizon 9 --method exact", "--horizon");
  expect_refused(lib + " --goal 0.1,0,0 --horizon -2 --method exact", "--horizon");
  expect_refused(lib + " --goal 0.1,0,0 --horizon three --method exact", "--horizon");
  expect_refused(lib + " --goal 0.1,0 --horizon 3 --method exact", "--goal");
  expect_refused(lib + " --goal 0.1,0,0,5 --horizon 3 --method exact", "--goal");
  expect_refused(lib + " --goal a,b,c --horizon 3 --method exact", "--goal");
  expect_refused(lib + " --goal 0.1,,0 --horizon 3 --method exact", "--goal");
  expect_refused(lib + " --goal 0.1,0,nan --horizon 3 --method exact", "--goal");
  expect_refused(lib + " --goal 0.1,0,0, --horizon 3 --method exact", "--goal");
  expect_refused(lib + " --goal 1e39,0,0 --horizon 3 --method exact", "--goal");
  expect_refused(lib + " --goal 0.1,0,0 --horizon 3 --method exact --pos-tol -1", "--pos-tol");
  expect_refused(lib + " --goal 0.1,0,0 --horizon 3 --method exact --pos-tol 1e39", "--pos-tol");
  expect_refused(lib + " --goal 0.1,0,0 --horizon 3 --method exact --angle-weight -1",
                 "--angle-weight");
  expect_refused(lib + " --goal 0.1,0,0 --horizon 3 --method exact --angle-tol -5", "--angle-tol");
  expect_refused(lib + " --goal 0.1,0,0 --horizon 3 --method random --samples 0", "--samples");
  expect_refused(lib + " --goal 1001,0,0 --horizon 3 --method exact", "--goal");
  expect_refused(lib + " --goal 0.1,0,0 --horizon 3 --method exact --angle-weight 101",
                 "--angle-weight");
  expect_refused(lib + " --goal 0.1,0,0 --horizon 3 --method exact --max-nodes 0", "--max-nodes");
  expect_refused(lib + " --goal 0.1,0,0 --horizon 3 --method exact --max-nodes -5", "--max-nodes");
  expect_refused(lib + " --goal 0.1,0,0 --horizon 3 --method exact --time-budget-ms nan",
                 "--time-budget-ms");
  expect_refused(lib + " --goal 0.1,0,0 --horizon 3 --method exact --time-budget-ms -1",
                 "--time-budget-ms");
  expect_refused(lib + " --goal 0.1,0,0 --horizon 3", "--method");
  expect_refused("--goal 0.1,0,0 --horizon 3 --method exact", "--library");
}

TEST(StridePlanTool, RefusesBadLibraries) {
  const std::string rest = " --goal 0.1,0,0 --horizon 3 --method exact";
  expect_refused("--library " + kData + "does_not_exist.yaml" + rest, "does_not_exist.yaml");
  expect_refused("--library " + kData + "malformed.yaml" + rest, "malformed.yaml");
  expect_refused("--library " + kData + "unmeasured_energy.yaml" + rest, "energy");
  expect_refused("--library " + kData + "unmeasured_energy.yaml" + rest, "left");
  expect_refused("--library " + kData +
                     "unmeasured_energy.yaml --goal 0.1,0,0 --horizon 3 "
                     "--method random",
                 "unmeasured_energy.yaml");
  expect_refused("--library " + kData + "negative_energy.yaml" + rest, "turn_left");
  expect_refused("--library " + kData + "turn_beyond_180.yaml" + rest, "dtheta_deg");
}

}  // namespace
