// The closed loop across a gap: `stride-sim marathon` on a short course whose line
// breaks for 1.0 m after a forward arrow marker. The robot must see the marker, cross the gap
// blind and pick the line up again: finished, no fall, never far from the centre line.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tool_run.h"

namespace {

TEST(GapCrossing, AForwardGapIsCrossedAndTheLineFollowedToTheFinish) {
  const std::string out = ::testing::TempDir() + "/gap-crossing";
  const stride::test::ToolRun r = stride::test::run_command(
      std::string(STRIDE_SIM_BIN) +
      " marathon --track " STRIDE_TEST_DATA_DIR "/marathon/one-gap.yaml --out " + out +
      " --lcm-url memq:// --max-seconds 90");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["finished"].get<bool>()) << r.out;
  EXPECT_EQ(j["falls"].get<int>(), 0) << r.out;
  EXPECT_FALSE(j["left_track"].get<bool>()) << r.out;
  EXPECT_LT(j["max_deviation_m"].get<double>(), 0.25) << r.out;
  EXPECT_GE(j["distance_m"].get<double>(), 3.18) << r.out;
  EXPECT_LT(j["time_s"].get<double>(), 90.0) << r.out;
  EXPECT_GT(j["lost_cycles"].get<int>(), 0) << "the gap must have hidden the line: " << r.out;
  EXPECT_TRUE(std::filesystem::exists(out + "/summary.json"));
  EXPECT_TRUE(std::filesystem::exists(out + "/trajectory.png"));
}

}  // namespace
