// The whole marathon loop in the simulator on a short course: camera -> vision ->
// decision -> planner -> gait -> HAL -> ODE, judged by the referee's ground truth.
#include "marathon/marathon.h"

#include <gtest/gtest.h>
#include <lcm/eventlog.h>
#include <unistd.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

#include "shipped_marathon_options.h"
#include "stride/host/error.h"
#include "stride/truth_t.hpp"

namespace stride::sim {
namespace {

TEST(Marathon, ShortStraightIsFinishedOnTheLineWithoutAFall) {
  const MarathonResult r =
      run_marathon(shipped_marathon_options(STRIDE_TEST_DATA_DIR "/marathon/short-straight.yaml"));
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
  MarathonOptions o =
      shipped_marathon_options(STRIDE_TEST_DATA_DIR "/marathon/short-straight.yaml");
  o.seed = 3;
  const MarathonResult r = run_marathon(o);
  EXPECT_TRUE(r.finished) << "along " << r.distance_m << " m in " << r.time_s << " s";
  const CalibrationError drawn = draw_calibration_error(3);
  EXPECT_EQ(r.world["index"], 0);
  EXPECT_EQ(r.world["friction"], WorldConfig{}.friction);
  // Reported to 0.01 deg and 0.1 mm.
  EXPECT_NEAR(r.world["camera_calibration_error"]["pitch_deg"].get<double>(),
              drawn.pitch_rad * 180.0 / stride::math::kPiDouble, 0.005);
  EXPECT_NEAR(r.world["camera_calibration_error"]["z_m"].get<double>(), drawn.offset_m.z(), 5e-5);
  const std::string summary = summary_json(r);
  EXPECT_NE(summary.find("\"perception_ms\":60"), std::string::npos) << summary;
  EXPECT_EQ(nlohmann::json::parse(summary)["world"]["index"], 0) << summary;
}

TEST(Marathon, ARunCutByTheTimeLimitSaysSo) {
  MarathonOptions o =
      shipped_marathon_options(STRIDE_TEST_DATA_DIR "/marathon/short-straight.yaml");
  o.max_seconds = 3.0;
  const MarathonResult r = run_marathon(o);
  EXPECT_FALSE(r.finished);
  EXPECT_EQ(r.end_mode, "time_limit");
  EXPECT_NEAR(r.time_s, 3.0, 0.02);
  const std::string summary = summary_json(r);
  EXPECT_NE(summary.find("\"end_mode\":\"time_limit\""), std::string::npos) << summary;
  EXPECT_EQ(nlohmann::json::parse(summary)["gyro"]["part"], "MPU-6050") << summary;
  EXPECT_EQ(MarathonOptions{}.max_seconds, 3600.0) << "the laws' hour by default";
}

// The laws time the finish line: a run whose limit falls while its last motion plays out, after
// the finish, has finished at the crossing.
TEST(Marathon, AFinishCrossedJustInsideTheTimeLimitCounts) {
  MarathonOptions o =
      shipped_marathon_options(STRIDE_TEST_DATA_DIR "/marathon/short-straight.yaml");
  const MarathonResult whole = run_marathon(o);
  ASSERT_TRUE(whole.finished);
  o.max_seconds = whole.time_s + 0.2;
  const MarathonResult cut = run_marathon(o);
  EXPECT_TRUE(cut.finished) << cut.end_mode;
  EXPECT_EQ(cut.end_mode, "finished");
  EXPECT_DOUBLE_EQ(cut.time_s, whole.time_s);
  o.max_seconds = whole.time_s - 0.2;
  const MarathonResult short_of_it = run_marathon(o);
  EXPECT_FALSE(short_of_it.finished);
  EXPECT_EQ(short_of_it.end_mode, "time_limit");
}

// The log is stamped in simulated time (the messages' own utime, 100 Hz truth), and the video's
// frames show each instant: a camera pane from the first frame on, a caption that moves on.
TEST(Marathon, TheLogIsInSimulatedTimeAndTheVideoShowsEachInstant) {
  MarathonOptions o =
      shipped_marathon_options(STRIDE_TEST_DATA_DIR "/marathon/short-straight.yaml");
  o.out_dir = ::testing::TempDir() + "stride_sim_time_" + std::to_string(::getpid());
  o.lcm_url = "";
  o.video = o.out_dir + "/run.avi";
  o.max_seconds = 3.0;
  (void)run_marathon(o);

  lcm_eventlog_t* log = lcm_eventlog_create((o.out_dir + "/telemetry.lcm").c_str(), "r");
  ASSERT_NE(log, nullptr);
  int truths = 0;
  std::int64_t first_us = -1, last_us = -1;
  while (lcm_eventlog_event_t* event = lcm_eventlog_read_next_event(log)) {
    if (std::string(event->channel, static_cast<std::size_t>(event->channellen)) ==
        "STRIDE_TRUTH") {
      truth_t truth{};
      EXPECT_GT(truth.decode(event->data, 0, static_cast<int>(event->datalen)), 0);
      EXPECT_EQ(event->timestamp, truth.utime);
      if (first_us < 0) first_us = event->timestamp;
      last_us = event->timestamp;
      ++truths;
    }
    lcm_eventlog_free_event(event);
  }
  lcm_eventlog_destroy(log);
  EXPECT_NEAR(static_cast<double>(last_us - first_us) * 1e-6, 3.0, 0.02);
  EXPECT_NEAR(truths, 300, 2) << "100 Hz over 3 s";

  cv::VideoCapture video(o.video);
  ASSERT_TRUE(video.isOpened());
  std::vector<cv::Mat> frames;
  for (cv::Mat frame; video.read(frame);) frames.push_back(frame.clone());
  ASSERT_GE(frames.size(), 29u);
  const cv::Mat& first = frames.front();
  const cv::Mat camera_pane = first(cv::Rect(first.cols / 2, 0, first.cols / 2, first.rows));
  cv::Mat gray;
  cv::cvtColor(camera_pane, gray, cv::COLOR_BGR2GRAY);
  EXPECT_LT(cv::mean(gray)[0], 230.0) << "frame 0's camera pane is blank";
  const cv::Rect caption(0, 0, first.cols / 2, 24);
  EXPECT_GT(cv::norm(first(caption), frames.back()(caption), cv::NORM_L1), 0.0)
      << "the caption does not change over the run";
}

TEST(Marathon, AnUnknownTrackIsABadInputNotACrash) {
  EXPECT_THROW(run_marathon(shipped_marathon_options("no-such-track")), host::Error);
}

TEST(Marathon, AMissingMotionLibraryIsABadInput) {
  MarathonOptions o = shipped_marathon_options("straight");
  o.motions = "/nonexistent/motions.yaml";
  EXPECT_THROW(run_marathon(o), host::Error);
}

}  // namespace
}  // namespace stride::sim
