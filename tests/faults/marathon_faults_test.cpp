// The closed loop under faults (stride-sim marathon --faults): a bounded walk on the circle with
// camera frames lost, late and corrupted, servo frames damaged on the C3024 link and a noisy
// tilt sensor keeps walking without a fall, never applies a damaged command, and counts it all.
#include <gtest/gtest.h>

#include <string>

#include "marathon/marathon.h"

namespace stride::sim {
namespace {

constexpr double kWalkS = 20.0;        // simulated: about a minute of wall time
constexpr double kMinDistanceM = 1.0;  // the nominal walk covers about SEE m by then

TEST(MarathonFaults, TheLoopWalksOnThroughFaultsAndCountsThem) {
  MarathonOptions o;
  o.track = "circle";
  o.robot = STRIDE_SOURCE_DIR "/data/robots/hit2.urdf";
  o.motions = STRIDE_SOURCE_DIR "/data/motions/hit2.yaml";
  o.colors = STRIDE_SOURCE_DIR "/data/colors/marathon.yaml";
  o.camera = STRIDE_SOURCE_DIR "/data/cameras/pro5000.yaml";
  o.params = STRIDE_SOURCE_DIR "/data/marathon.yaml";
  o.out_dir = ::testing::TempDir();
  o.lcm_url = "memq://";
  o.max_seconds = kWalkS;
  o.faults =
      "frame_drop=0.1,frame_late=0.05,frame_corrupt=0.05,servo_drop=0.01,servo_corrupt=0.02,"
      "tilt_noise=1";
  const MarathonResult r = run_marathon(o);
  EXPECT_EQ(r.falls, 0);
  EXPECT_FALSE(r.left_track);
  EXPECT_GT(r.distance_m, kMinDistanceM) << "it keeps walking";
  const nlohmann::ordered_json& f = r.faults;
  ASSERT_TRUE(f.is_object());
  EXPECT_GT(f["frames"].get<int>(), 20);
  EXPECT_GT(f["frames_dropped"].get<int>(), 0);
  EXPECT_GT(f["servo_frames_sent"].get<int>(), 1000);
  EXPECT_GT(f["servo_frames_corrupted"].get<int>(), 0);
  EXPECT_GE(f["servo_frames_rejected"].get<int>(), f["servo_frames_corrupted"].get<int>());
  EXPECT_EQ(f["servo_frames_mismatched"], 0) << "no command from a damaged frame applied";
  EXPECT_EQ(f["tilt_noisy_reads"], f["tilt_reads"]);
  EXPECT_NE(summary_json(r).find("\"faults\":{\"frames\":"), std::string::npos);
}

}  // namespace
}  // namespace stride::sim
