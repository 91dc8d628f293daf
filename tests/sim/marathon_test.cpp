// The whole marathon loop in the simulator on a short course: camera -> vision ->
// decision -> planner -> gait -> HAL -> ODE, judged by the referee's ground truth.
#include "marathon/marathon.h"

#include <gtest/gtest.h>

#include <string>

#include "stride/host/error.h"

namespace stride::sim {
namespace {

MarathonOptions options_for(const std::string& track) {
  MarathonOptions o;
  o.track = track;
  o.robot = STRIDE_SOURCE_DIR "/data/robots/hit2.urdf";
  o.motions = STRIDE_SOURCE_DIR "/data/motions/hit2.yaml";
  o.colors = STRIDE_SOURCE_DIR "/data/colors/marathon.yaml";
  o.camera = STRIDE_SOURCE_DIR "/data/cameras/pro5000.yaml";
  o.params = STRIDE_SOURCE_DIR "/data/marathon.yaml";
  o.out_dir = ::testing::TempDir();
  o.lcm_url = "memq://";
  o.max_seconds = 60.0;
  return o;
}

TEST(Marathon, ShortStraightIsFinishedOnTheLineWithoutAFall) {
  const MarathonResult r =
      run_marathon(options_for(STRIDE_TEST_DATA_DIR "/marathon/short-straight.yaml"));
  EXPECT_TRUE(r.finished) << "along " << r.distance_m << " m in " << r.time_s << " s, mode "
                          << r.end_mode;
  EXPECT_EQ(r.falls, 0);
  EXPECT_LT(r.max_deviation_m, 0.25);
  EXPECT_FALSE(r.left_track);
  EXPECT_GT(r.steps, 0);
  EXPECT_GT(r.energy, 0.0);
  EXPECT_FALSE(r.path.empty());
}

// The nominal world's calibration error comes from the seed, the perception's delay is the
// default's, and the summary reports both.
TEST(Marathon, TheSummaryReportsTheWorldTheCalibrationErrorAndThePerceptionTime) {
  MarathonOptions o = options_for(STRIDE_TEST_DATA_DIR "/marathon/short-straight.yaml");
  o.seed = 3;
  const MarathonResult r = run_marathon(o);
  EXPECT_TRUE(r.finished) << "along " << r.distance_m << " m in " << r.time_s << " s";
  const CalibrationError drawn = draw_calibration_error(3);
  EXPECT_EQ(r.world["index"], 0);
  EXPECT_EQ(r.world["friction"], WorldConfig{}.friction);
  EXPECT_NEAR(r.world["camera_calibration_error"]["pitch_deg"].get<double>(),
              drawn.pitch_rad * 180.0 / stride::math::kPiDouble, 1e-9);
  EXPECT_NEAR(r.world["camera_calibration_error"]["z_m"].get<double>(), drawn.offset_m.z(), 1e-12);
  const std::string summary = summary_json(r);
  EXPECT_NE(summary.find("\"perception_ms\":60"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"world\":{\"index\":0"), std::string::npos) << summary;
}

TEST(Marathon, ARunCutByTheTimeLimitSaysSo) {
  MarathonOptions o = options_for(STRIDE_TEST_DATA_DIR "/marathon/short-straight.yaml");
  o.max_seconds = 3.0;
  const MarathonResult r = run_marathon(o);
  EXPECT_FALSE(r.finished);
  EXPECT_EQ(r.end_mode, "time_limit");
  EXPECT_NEAR(r.time_s, 3.0, 0.02);
  const std::string summary = summary_json(r);
  EXPECT_NE(summary.find("\"end_mode\":\"time_limit\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"gyro\":{\"part\":\"MPU-6050\""), std::string::npos) << summary;
  EXPECT_EQ(MarathonOptions{}.max_seconds, 3600.0) << "the laws' hour by default";
}

TEST(Marathon, AnUnknownTrackIsABadInputNotACrash) {
  EXPECT_THROW(run_marathon(options_for("no-such-track")), host::Error);
}

TEST(Marathon, AMissingMotionLibraryIsABadInput) {
  MarathonOptions o = options_for("straight");
  o.motions = "/nonexistent/motions.yaml";
  EXPECT_THROW(run_marathon(o), host::Error);
}

}  // namespace
}  // namespace stride::sim
