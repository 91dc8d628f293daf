// stride-log against a log with known rates and a known gap, written with LCM's own event-log
// writer: summary numbers, CSV rows, the PNG, and the one-line errors (nothing half-written).
#include <gtest/gtest.h>
#include <lcm/eventlog.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <sys/wait.h>
#include <unistd.h>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <string>

#include "stride/plan_t.hpp"
#include "stride/servo_cmd_t.hpp"
#include "stride/vision_t.hpp"
#include "tool_run.h"

namespace {

using stride::test::ToolRun;

ToolRun run(const std::string& args) {
  return stride::test::run_command(std::string(STRIDE_LOG_BIN) + " " + args);
}

template <typename T>
void write(lcm_eventlog_t* log, const char* channel, std::int64_t t_us, const T& m) {
  std::vector<std::uint8_t> data(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(data.data(), 0, m.getEncodedSize());
  lcm_eventlog_event_t e{};
  e.timestamp = t_us;
  e.channellen = static_cast<int32_t>(std::strlen(channel));
  e.datalen = static_cast<int32_t>(data.size());
  e.channel = const_cast<char*>(channel);
  e.data = data.data();
  ASSERT_EQ(lcm_eventlog_write_event(log, &e), 0);
}

class StrideLogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "stride_log_" + std::to_string(getpid()) + "/";
    ASSERT_EQ(std::system(("mkdir -p " + dir_).c_str()), 0);
    log_ = dir_ + "run.lcm";
    lcm_eventlog_t* log = lcm_eventlog_create(log_.c_str(), "w");
    ASSERT_NE(log, nullptr);
    const std::int64_t t0 = 1'700'000'000'000'000;
    // STRIDE_VISION at 30 Hz for 2 s, then silent for 0.5 s, then 1 s more: one gap.
    int frame = 0;
    for (int n = 0; n < 60; ++n, ++frame) {
      stride::vision_t v{};
      v.frame_number = frame;
      v.line_offset_m = 0.01f * static_cast<float>(n % 10);
      write(log, "STRIDE_VISION", t0 + n * 33'333, v);
    }
    for (int n = 0; n < 30; ++n, ++frame) {
      stride::vision_t v{};
      v.frame_number = frame;
      write(log, "STRIDE_VISION", t0 + 2'500'000 + n * 33'333, v);
    }
    // STRIDE_SERVO_CMD at 50 Hz for 3 s; STRIDE_PLAN at 2 Hz.
    for (int n = 0; n < 150; ++n) {
      stride::servo_cmd_t s{};
      s.utime = t0 + n * 20'000;
      s.target_rad[3] = 0.5f;
      s.retries = n;
      write(log, "STRIDE_SERVO_CMD", t0 + n * 20'000 + 1, s);
    }
    for (int n = 0; n < 6; ++n) {
      stride::plan_t p{};
      p.total_energy = 10.0f + static_cast<float>(n);
      write(log, "STRIDE_PLAN", t0 + n * 500'000 + 2, p);
    }
    lcm_eventlog_destroy(log);
  }
  void TearDown() override { std::system(("rm -rf " + dir_).c_str()); }

  std::string dir_;
  std::string log_;
};

TEST_F(StrideLogTest, SummaryGivesCountsRatesAndGaps) {
  const ToolRun r = run("summary " + log_);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["events"], 60 + 30 + 150 + 6);
  std::map<std::string, nlohmann::json> by;
  for (const auto& c : j["channels"]) by[c["channel"]] = c;
  ASSERT_EQ(by.size(), 3u);
  EXPECT_EQ(by["STRIDE_VISION"]["count"], 90);
  EXPECT_EQ(by["STRIDE_VISION"]["gaps"], 1);
  EXPECT_NEAR(by["STRIDE_VISION"]["max_gap_ms"].get<double>(), 2500.0 - 59 * 33.333, 0.01);
  EXPECT_NEAR(by["STRIDE_VISION"]["median_interval_ms"].get<double>(), 33.333, 0.001);
  EXPECT_EQ(by["STRIDE_SERVO_CMD"]["count"], 150);
  EXPECT_NEAR(by["STRIDE_SERVO_CMD"]["rate_hz"].get<double>(), 50.0, 0.01);
  EXPECT_EQ(by["STRIDE_SERVO_CMD"]["gaps"], 0);
  EXPECT_NEAR(by["STRIDE_PLAN"]["rate_hz"].get<double>(), 2.0, 1e-6);
}

TEST_F(StrideLogTest, CsvHasOneRowPerMessage) {
  const std::string csv = dir_ + "servo.csv";
  const ToolRun r = run("csv " + log_ + " --channel STRIDE_SERVO_CMD --out " + csv);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["rows"], 150);
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("log_time_us,utime,move_time_ms", 0), 0u) << header;
  EXPECT_NE(header.find("target_rad_3"), std::string::npos);
  std::string line;
  int rows = 0;
  std::string last;
  while (std::getline(in, line)) ++rows, last = line;
  EXPECT_EQ(rows, 150);
  EXPECT_NE(last.find(",149,"), std::string::npos) << last;  // retries of the last message
  // Times in microseconds come back whole, to the microsecond.
  const std::string utime = std::to_string(1'700'000'000'000'000 + 149 * 20'000);
  EXPECT_NE(last.find("," + utime + ","), std::string::npos) << last;
  EXPECT_NE(last.find(",0.5,"), std::string::npos) << last;
}

TEST_F(StrideLogTest, PlotWritesAPng) {
  const std::string png = dir_ + "plot.png";
  const ToolRun r = run("plot " + log_ + " --out " + png);
  ASSERT_EQ(r.status, 0) << r.err;
  const cv::Mat image = cv::imread(png);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 1000);
  EXPECT_EQ(image.rows, 620);
}

TEST_F(StrideLogTest, BadInputIsOneLineAndWritesNothing) {
  ToolRun r = run("summary " + dir_ + "missing.lcm");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("missing.lcm"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;

  const std::string junk = dir_ + "junk.lcm";
  std::ofstream(junk) << "this is not a log";
  r = run("summary " + junk);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("not an LCM event log"), std::string::npos) << r.err;

  const std::string csv = dir_ + "never.csv";
  r = run("csv " + log_ + " --channel NOPE --out " + csv);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--channel"), std::string::npos) << r.err;
  EXPECT_FALSE(std::ifstream(csv).good());
  r = run("csv " + log_ + " --channel STRIDE_IMU --out " + csv);  // known type, no events
  EXPECT_EQ(r.status, 1);
  EXPECT_FALSE(std::ifstream(csv).good());
}

}  // namespace
