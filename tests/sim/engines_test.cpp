// Two engines agree on the gait: `stride-sim compare` plays a walk and a turn in ODE and in
// MuJoCo, and neither falls, the displacement per repeat differs by at most 15 % of ODE's (from
// 1 cm on) and the heading by at most 3 deg.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "tool_run.h"

namespace {

nlohmann::json compare(const std::string& motion, int repeat) {
  const stride::test::ToolRun r =
      stride::test::run_command(std::string(STRIDE_SIM_BIN) + " compare --name " + motion +
                                " --repeat " + std::to_string(repeat));
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

void expect_agreement(const nlohmann::json& c) {
  for (const char* engine : {"ode", "mujoco"}) {
    EXPECT_FALSE(c[engine]["fell"].get<bool>()) << engine << " fell: " << c;
    EXPECT_EQ(c[engine]["completed"].get<int>(), c["repeat"].get<int>()) << engine << ": " << c;
  }
  const nlohmann::json& ode = c["ode"];
  const nlohmann::json& mj = c["mujoco"];
  const double ode_m = std::hypot(ode["dx"].get<double>(), ode["dy"].get<double>());
  const double apart_m = std::hypot(mj["dx"].get<double>() - ode["dx"].get<double>(),
                                    mj["dy"].get<double>() - ode["dy"].get<double>());
  // A displacement under 1 cm (a turn on the spot) has no share to compare.
  if (ode_m >= 0.01) {
    EXPECT_LE(apart_m, 0.15 * ode_m) << c;
  }
  EXPECT_LE(std::abs(mj["dtheta_deg"].get<double>() - ode["dtheta_deg"].get<double>()), 3.0) << c;
  EXPECT_TRUE(c["agree"].get<bool>()) << c;
  // Both stood on their feet: the peak foot force is at least the robot's weight.
  EXPECT_GT(mj["max_foot_force_n"].get<double>(), 3.5 * 9.81) << c;
  EXPECT_GT(ode["max_foot_force_n"].get<double>(), 3.5 * 9.81) << c;
}

TEST(Engines, ForwardWalksAlikeInOdeAndMujoco) {
  const nlohmann::json c = compare("forward", 3);
  expect_agreement(c);
  EXPECT_GT(c["ode"]["dx"].get<double>(), 0.2) << "the walk must move the robot: " << c;
}

TEST(Engines, TurnLeftTurnsAlikeInOdeAndMujoco) {
  const nlohmann::json c = compare("turn_left", 3);
  expect_agreement(c);
  EXPECT_GT(c["ode"]["dtheta_deg"].get<double>(), 10.0) << "the turn must turn: " << c;
}

// An unknown engine is refused with one line naming the flag.
TEST(Engines, AnUnknownEngineIsRefused) {
  const stride::test::ToolRun r =
      stride::test::run_command(std::string(STRIDE_SIM_BIN) + " stand --seconds 1 --engine bullet");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("--engine"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace
