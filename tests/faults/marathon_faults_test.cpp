// The closed loop under faults (`stride-sim marathon --faults`): a bounded walk on the circle with
// camera frames lost, late and corrupted, servo frames damaged on the C3024 link and a noisy
// tilt sensor keeps walking without a fall, never applies a damaged command, and counts it all
// in the summary and the telemetry.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "tool_run.h"

namespace {

constexpr const char* kWalkS = "20";   // simulated: about 20 s of wall time
constexpr double kMinDistanceM = 0.8;  // of the circle's 6.2 m, walked in about 60 s

TEST(MarathonFaults, TheLoopWalksOnThroughFaultsAndCountsThem) {
  const std::string out = ::testing::TempDir() + "/marathon-faults";
  const stride::test::ToolRun r = stride::test::run_command(
      std::string(STRIDE_SIM_BIN) + " marathon --track circle --out " + out + " --max-seconds " +
      kWalkS +
      " --faults frame_drop=0.2,frame_late=0.2,frame_corrupt=0.2,servo_drop=0.01,"
      "servo_corrupt=0.02,tilt_noise=1");
  ASSERT_EQ(r.status, 3) << "cut by --max-seconds before the finish: " << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["falls"].get<int>(), 0) << r.out;
  EXPECT_FALSE(j["left_track"].get<bool>()) << r.out;
  EXPECT_GT(j["distance_m"].get<double>(), kMinDistanceM) << "it keeps walking: " << r.out;
  const auto& f = j["faults"];
  ASSERT_TRUE(f.is_object()) << r.out;
  // The loop looks once a step (about 6 times here): some of its frames are hit.
  EXPECT_GT(f["frames"].get<int>(), 4);
  EXPECT_GT(f["frames_dropped"].get<int>() + f["frames_late"].get<int>() +
                f["frames_corrupted"].get<int>(),
            0);
  EXPECT_EQ(f["servo_link"], "c3024");
  EXPECT_GT(f["servo_frames_sent"].get<int>(), 1000);
  EXPECT_GT(f["servo_frames_corrupted"].get<int>(), 0);
  EXPECT_GT(f["servo_frames_byte_dropped"].get<int>(), 0);
  EXPECT_GE(f["servo_frames_rejected"].get<int>(), f["servo_frames_corrupted"].get<int>());
  EXPECT_EQ(f["servo_frames_applied"].get<int>() + f["servo_frames_rejected"].get<int>(),
            f["servo_frames_sent"].get<int>());
  EXPECT_EQ(f["servo_frames_mismatched"], 0) << "no command from a damaged frame applied";
  EXPECT_EQ(f["tilt_noisy_reads"], f["tilt_reads"]);
  // The counters on STRIDE_FAULTS, in the run's log.
  std::ifstream log(out + "/telemetry.lcm", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(bytes.find("STRIDE_FAULTS"), std::string::npos);
}

}  // namespace
