// kid20 (data/robots/kid20.urdf, a 20-DoF robot through its joint map) in the simulator: it
// stands, walks its library's forward without a fall, and refuses the HIT-2's library in one
// line naming both files.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "tool_run.h"

namespace {

const std::string kKid20 = std::string(STRIDE_SOURCE_DIR) + "/data/robots/kid20.urdf";
const std::string kLibrary = std::string(STRIDE_SOURCE_DIR) + "/data/motions/kid20.yaml";

stride::test::ToolRun stride_sim(const std::string& args) {
  return stride::test::run_command(std::string(STRIDE_SIM_BIN) + " " + args);
}

TEST(Kid20, Stands) {
  const auto r = stride_sim("stand --seconds 2 --robot " + kKid20);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["fell"].get<bool>()) << r.out;
  EXPECT_LT(j["com_drift_m"].get<double>(), 0.02) << r.out;
}

TEST(Kid20, WalksForwardWithoutAFall) {
  const auto r = stride_sim("motion --name forward --robot " + kKid20 + " --library " + kLibrary);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["fell"].get<bool>()) << r.out;
  EXPECT_EQ(j["completed"].get<int>(), 1) << r.out;
  // Most of the nominal 0.375 m, nearly straight.
  EXPECT_GT(j["dx"].get<double>(), 0.3) << r.out;
  EXPECT_LT(std::abs(j["dy"].get<double>()), 0.05) << r.out;
  EXPECT_LT(std::abs(j["dtheta_deg"].get<double>()), 5.0) << r.out;
  EXPECT_LT(j["max_tilt_deg"].get<double>(), 10.0) << r.out;
}

TEST(Kid20, RefusesTheHit2Library) {
  const std::string hit2 = std::string(STRIDE_SOURCE_DIR) + "/data/motions/hit2_standing.yaml";
  const auto r = stride_sim("motion --name forward --robot " + kKid20 + " --library " + hit2);
  EXPECT_NE(r.status, 0);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;  // one line
  EXPECT_NE(r.err.find(hit2 + ": is for robot 'hit2', not " + kKid20 + "'s 'kid20'"),
            std::string::npos)
      << r.err;
}

}  // namespace
