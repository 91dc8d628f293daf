// stride-robot as a child process against the C3024 emulator on a pty, seeing rendered frames of
// the circle (tests/data/robot): the marathon loop runs, its commands reach the emulated servos
// (streaming link: the executed targets; motion-code link: the codes the board played), and its
// looks are published (the LCM file log read back with LCM's own event-log reader). Bad
// configuration, devices and frames give one line on stderr and a non-zero exit.
#include <gtest/gtest.h>
#include <lcm/eventlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

#include <yaml-cpp/yaml.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "c3024/emulator.h"
#include "stride/decision_t.hpp"
#include "stride/host/motion_library.h"
#include "stride/servo_cmd_t.hpp"
#include "stride/vision_t.hpp"
#include "tool_run.h"

namespace {

using stride::emu::C3024Emulator;
using stride::hal::c3024::LinkKind;
using stride::test::ToolRun;

const std::string kFrames = std::string(STRIDE_TEST_DATA_DIR) + "/robot/circle";

ToolRun run_robot(const std::string& args) {
  return stride::test::run_command(std::string("cd ") + STRIDE_SOURCE_DIR + " && timeout 30 " +
                                   STRIDE_ROBOT_BIN + " " + args);
}

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "stride_robot_" + std::to_string(getpid()) + "_" + name;
}

std::size_t lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// Every event of an LCM log, by channel (LCM's own reader).
std::map<std::string, std::vector<std::vector<std::uint8_t>>> read_log(const std::string& path) {
  std::map<std::string, std::vector<std::vector<std::uint8_t>>> events;
  lcm_eventlog_t* file = lcm_eventlog_create(path.c_str(), "r");
  if (file == nullptr) return events;
  while (lcm_eventlog_event_t* e = lcm_eventlog_read_next_event(file)) {
    const auto* data = static_cast<const std::uint8_t*>(e->data);
    events[e->channel].emplace_back(data, data + e->datalen);
    lcm_eventlog_free_event(e);
  }
  lcm_eventlog_destroy(file);
  return events;
}

template <typename Message>
Message decode(const std::vector<std::uint8_t>& bytes) {
  Message m{};
  EXPECT_EQ(m.decode(bytes.data(), 0, static_cast<int>(bytes.size())),
            static_cast<int>(bytes.size()));
  return m;
}

// data/motions/hit2_standing.yaml without its motions longer than 2 s, its short step_forward
// standing in for forward (turns stand in for the curves), so a walk of two motions takes a few
// seconds.
std::string short_library() {
  static const std::string path = [] {
    YAML::Node root =
        YAML::LoadFile(std::string(STRIDE_SOURCE_DIR) + "/data/motions/hit2_standing.yaml");
    YAML::Node motions(YAML::NodeType::Sequence);
    for (YAML::Node m : root["motions"]) {
      const std::string name = m["name"].as<std::string>();
      if (m["duration_s"].as<double>() > 2.0) continue;  // forward, the curves, the long ones
      if (name == "step_forward") m["name"] = "forward";
      motions.push_back(m);
    }
    root["motions"] = motions;
    const std::string file = temp_path("short_library.yaml");
    YAML::Emitter out;
    out << root;
    std::ofstream(file) << out.c_str() << "\n";
    return file;
  }();
  return path;
}

// The library's motions as the board's stored motions (code k = motions[k - 1]), one keyframe
// each lasting the motion's duration, so the board is busy exactly as long as it walks.
void store_library(C3024Emulator& emulator, const stride::gait::MotionLibrary& library) {
  for (std::size_t m = 0; m < library.count; ++m) {
    const stride::gait::Motion& motion = library.motions[m];
    stride::emu::Keyframe last;
    last.angle_rad = motion.keyframes[motion.keyframe_count - 1].angle_rad;
    last.duration_ms = static_cast<std::uint32_t>(std::lround(motion.duration_s * 1000.0f));
    emulator.set_motion(static_cast<std::uint8_t>(m + 1), {last});
  }
}

TEST(StrideRobot, StreamingLinkWalksOnTheFrames) {
  const auto library = stride::host::load_motion_library(short_library());
  C3024Emulator emulator(LinkKind::kStreaming, 115200, true, {});
  emulator.start();
  const std::string log = temp_path("streaming.lcm");
  const std::string summary = temp_path("summary.json");
  const std::string record = temp_path("record");
  ASSERT_EQ(std::system(("rm -rf " + record + " && mkdir -p " + record).c_str()), 0);
  const ToolRun r = run_robot(
      "--device " + emulator.device_path() + " --link streaming --images '" + kFrames +
      "/frame_0[0-1].png' --stand-s 0.2 --settle 0.1 --motions " + short_library() + " --summary " +
      summary + " --record " + record + " --lcm-url 'file://" + log + "?mode=w'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["mode"], "marathon");
  EXPECT_EQ(j["end"], "images_done");  // both frames seen, then the sequence ran out
  EXPECT_EQ(j["looks"], 2);
  EXPECT_EQ(j["frames"], 2);
  EXPECT_EQ(j["lines_seen"], 2);  // stride-vision finds the line in each (tests/data/robot)
  EXPECT_EQ(j["motions_started"], 2);
  EXPECT_EQ(j["commands_failed"], 0);
  EXPECT_GT(j["ticks"].get<int>(), 100);  // two 1.4-1.6 s motions at 50 Hz

  // Every command reported as sent was executed by the board, and nothing else.
  const std::vector<stride::emu::Executed> executed = emulator.executed();
  EXPECT_EQ(static_cast<int>(executed.size()), j["commands_sent"].get<int>());
  EXPECT_FALSE(emulator.torque_on());  // switched off at the end
  emulator.stop();

  // The servos walked the motions the decision chose: each joint's executed targets span the
  // range of those motions' keyframes (the raised-cosine joins stay inside it), to 5 %.
  std::vector<const stride::gait::Motion*> chosen;
  for (const auto& [name, count] : j["motions"].items()) {
    std::size_t index = 0;
    ASSERT_EQ(stride::gait::find_motion_index(*library, name.c_str(), index), stride::Status::kOk)
        << name;
    chosen.push_back(&library->motions[index]);
  }
  ASSERT_FALSE(chosen.empty());
  for (const std::size_t joint : {2u, 3u, 4u, 8u, 9u, 10u}) {  // hips, knees, ankles (pitch)
    float lo = 1e9f, hi = -1e9f;
    for (const auto* m : chosen) {
      for (std::size_t k = 0; k < m->keyframe_count; ++k) {
        lo = std::min(lo, m->keyframes[k].angle_rad[joint]);
        hi = std::max(hi, m->keyframes[k].angle_rad[joint]);
      }
    }
    float got_lo = 1e9f, got_hi = -1e9f;
    for (const auto& e : executed) {
      got_lo = std::min(got_lo, e.target_rad[joint]);
      got_hi = std::max(got_hi, e.target_rad[joint]);
    }
    const float slack = 0.05f * (hi - lo) + 1e-3f;
    EXPECT_GT(hi - lo, 0.05f) << "joint " << joint;
    EXPECT_NEAR(got_lo, lo, slack) << "joint " << joint;
    EXPECT_NEAR(got_hi, hi, slack) << "joint " << joint;
  }

  // The telemetry: one vision and one decision message per look, a servo command per tick, a
  // tilt reading per look and per status read.
  auto events = read_log(log);
  ASSERT_EQ(events["STRIDE_VISION"].size(), 2u);
  ASSERT_EQ(events["STRIDE_DECISION"].size(), 2u);
  EXPECT_EQ(events["STRIDE_SERVO_CMD"].size(), j["ticks"].get<std::size_t>());
  EXPECT_EQ(events["STRIDE_IMU"].size(), j["tilt_reads"].get<std::size_t>());
  EXPECT_EQ(events["STRIDE_PLAN"].size(), j["planned"].get<std::size_t>());
  for (std::size_t k = 0; k < 2; ++k) {
    const auto v = decode<stride::vision_t>(events["STRIDE_VISION"][k]);
    const auto d = decode<stride::decision_t>(events["STRIDE_DECISION"][k]);
    EXPECT_EQ(v.frame_number, static_cast<int>(k));
    EXPECT_TRUE(v.line_found);
    EXPECT_GT(v.blob_count, 0);
    EXPECT_EQ(d.cycle, static_cast<int>(k + 1));
    EXPECT_FALSE(d.line_lost);
    EXPECT_FLOAT_EQ(d.line_offset_m, v.line_offset_m);
    EXPECT_LT(std::fabs(v.line_offset_m), 0.5f);  // the frames are within 5 cm of the line
  }
  const auto last = decode<stride::servo_cmd_t>(events["STRIDE_SERVO_CMD"].back());
  EXPECT_EQ(last.link, stride::servo_cmd_t::LINK_STREAMING);
  EXPECT_EQ(last.failures, 0);

  // --record wrote the frames it looked at, exactly as they were (OpenCV's decode of the PNGs).
  EXPECT_EQ(j["recorded"], 2);
  for (int k = 0; k < 2; ++k) {
    const cv::Mat png = cv::imread(kFrames + "/frame_0" + std::to_string(k) + ".png");
    const cv::Mat ppm = cv::imread(record + "/frame_0000" + std::to_string(k) + ".ppm");
    ASSERT_FALSE(png.empty());
    ASSERT_FALSE(ppm.empty()) << k;
    EXPECT_EQ(cv::norm(png, ppm, cv::NORM_INF), 0.0) << k;
  }
  (void)std::system(("rm -rf " + record).c_str());

  // --summary holds what stdout printed.
  std::ifstream in(summary);
  const auto written = nlohmann::json::parse(in);
  EXPECT_EQ(written, j);
  std::remove(log.c_str());
  std::remove(summary.c_str());
}

TEST(StrideRobot, MotionCodeLinkSendsTheChosenMotions) {
  const auto library = stride::host::load_motion_library(short_library());
  C3024Emulator emulator(LinkKind::kMotionCode, 9600, true, {});
  store_library(emulator, *library);
  emulator.start();
  const ToolRun r = run_robot("--device " + emulator.device_path() + " --link motion_code " +
                              "--images " + kFrames + "/frame_03.png --settle 0.1 --motions " +
                              short_library() + " --lcm-url memq://");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["end"], "images_done");
  EXPECT_EQ(j["looks"], 1);
  EXPECT_EQ(j["codes_failed"], 0);
  ASSERT_EQ(j["codes_sent"], 1);
  const auto stats = emulator.stats();
  EXPECT_EQ(stats.codes_received, 1u);
  EXPECT_EQ(stats.codes_ignored_busy, 0u);
  EXPECT_EQ(stats.unknown_codes, 0u);
  // The board played the motion the robot says it chose: code k is the library's motion k - 1.
  const std::vector<std::uint8_t> played = emulator.motions_played();
  ASSERT_EQ(played.size(), 1u);
  ASSERT_GE(played[0], 1);
  const std::string name = library->motions[played[0] - 1u].name.data();
  EXPECT_EQ(j["motions"][name], 1) << r.out;
  emulator.stop();
}

// --motion replays one motion without camera or decision (servo bring-up); Ctrl-C ends it.
TEST(StrideRobot, ReplayDrivesTheServosUntilCtrlC) {
  C3024Emulator emulator(LinkKind::kStreaming, 115200, true, {});
  emulator.start();
  // SIGINT once the servos are being driven, as Ctrl-C on the robot's console; --duration-s
  // only as a safety net.
  int out[2];
  ASSERT_EQ(pipe(out), 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    dup2(out[1], 1);
    close(out[0]);
    close(out[1]);
    if (chdir(STRIDE_SOURCE_DIR) != 0) _exit(126);
    const std::string device = emulator.device_path();
    execl(STRIDE_ROBOT_BIN, STRIDE_ROBOT_BIN, "--device", device.c_str(), "--link", "streaming",
          "--motion", "left", "--stand-s", "0", "--duration-s", "20", "--lcm-url", "memq://",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  close(out[1]);
  for (int k = 0; k < 1000 && emulator.executed().size() < 20; ++k) usleep(10000);
  EXPECT_GE(emulator.executed().size(), 20u);
  kill(pid, SIGINT);
  std::string text;
  char buffer[4096];
  for (ssize_t n; (n = read(out[0], buffer, sizeof buffer)) > 0;) {
    text.append(buffer, static_cast<std::size_t>(n));
  }
  close(out[0]);
  int status = -1;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j["mode"], "replay");
  EXPECT_EQ(j["camera"], "none");
  EXPECT_EQ(j["end"], "signal");
  EXPECT_LT(j["elapsed_s"].get<double>(), 10.0);
  EXPECT_GE(j["commands_sent"].get<int>(), 20);
  EXPECT_EQ(j["commands_failed"], 0);
  EXPECT_GE(j["motions_started"].get<int>(), 1);
  EXPECT_EQ(static_cast<int>(emulator.executed().size()), j["commands_sent"].get<int>());
  EXPECT_FALSE(emulator.torque_on());  // the servos are switched off on the way out
  emulator.stop();
}

// One line on stderr naming `what`, and a non-zero exit.
void expect_one_line_error(const ToolRun& r, const std::string& what) {
  EXPECT_NE(r.status, 0) << r.out;
  EXPECT_NE(r.err.find("stride-robot: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(StrideRobot, BadDevicesAreOneLine) {
  expect_one_line_error(
      run_robot("--device /dev/stride-no-such-tty --images " + kFrames + " --duration-s 1"),
      "/dev/stride-no-such-tty: cannot open serial port");
  expect_one_line_error(run_robot("--device /dev/stride-no-such-tty --camera "
                                  "/dev/stride-no-such-video --duration-s 1"),
                        "--camera: /dev/stride-no-such-video");
  expect_one_line_error(run_robot("--device /dev/stride-no-such-tty --images " + kFrames +
                                  " --gyro /sys/bus/iio/devices/iio:device99 --duration-s 1"),
                        "--gyro: /sys/bus/iio/devices/iio:device99: no IIO gyro");
  // A pty with no board behind it: the streaming link's first command times out.
  C3024Emulator silent(LinkKind::kMotionCode, 9600, false, {});  // speaks the other link
  silent.start();
  expect_one_line_error(run_robot("--device " + silent.device_path() +
                                  " --link streaming --motion forward --duration-s 1"),
                        "does not answer on the streaming link");
  silent.stop();
}

TEST(StrideRobot, BadFramesAreOneLine) {
  expect_one_line_error(run_robot("--images /no/such/frames --device /dev/null"),
                        "--images: /no/such/frames: no such file or directory");
  expect_one_line_error(run_robot("--images '/no/such/*.ppm' --device /dev/null"),
                        "--images: /no/such/*.ppm: no file matches");
  const std::string dir = temp_path("frames");
  ASSERT_EQ(std::system(("mkdir -p " + dir).c_str()), 0);
  {
    std::ofstream(dir + "/a.ppm") << "P6\n4 2\n255\n" << std::string(24, '\x80');
    std::ofstream(dir + "/b.ppm") << "P6\n4 2\n255\n" << std::string(5, '\x80');  // truncated
  }
  expect_one_line_error(run_robot("--images " + dir + " --device /dev/null"),
                        dir + "/b.ppm: PPM truncated");
  {
    std::ofstream(dir + "/b.ppm") << "P6\n2 2\n255\n" << std::string(12, '\x80');  // other size
  }
  expect_one_line_error(run_robot("--images " + dir + " --device /dev/null"),
                        "(one size per sequence)");
  std::remove((dir + "/a.ppm").c_str());
  std::remove((dir + "/b.ppm").c_str());
  expect_one_line_error(run_robot("--images " + dir + " --device /dev/null"),
                        "no .ppm, .png or .jpg frames");
  std::remove(dir.c_str());
  expect_one_line_error(run_robot("--device /dev/null"), "--camera: the marathon needs");
}

TEST(StrideRobot, BadConfigIsOneLine) {
  // A pty for the device (the port opens before the configs load; nothing is sent before they
  // have all loaded).
  C3024Emulator board(LinkKind::kStreaming, 115200, false, {});
  board.start();
  const std::string device = " --device " + board.device_path();
  const std::string colors = temp_path("colors.yaml");
  std::ofstream(colors) << "colors:\n  - name: floor\n    box: {h: [0, 255], s: [0, 40], "
                           "i: [0, 255]}\n";
  expect_one_line_error(run_robot("--colors " + colors + " --images " + kFrames + device), "line");
  std::remove(colors.c_str());
  const std::string c3024 = temp_path("c3024.yaml");
  std::ofstream(c3024) << "device: /dev/ttyUSB0\nlink: carrier_pigeon\n";
  expect_one_line_error(run_robot("--c3024 " + c3024 + " --images " + kFrames), c3024);
  std::remove(c3024.c_str());
  expect_one_line_error(run_robot("--motions " + std::string(STRIDE_TEST_DATA_DIR) +
                                  "/planner/malformed.yaml" + " --images " + kFrames + device),
                        "malformed.yaml");
  expect_one_line_error(run_robot("--images " + kFrames + " --summary /no/such/dir/s.json"),
                        "/no/such/dir/s.json");
  expect_one_line_error(run_robot("--motion moonwalk" + device), "--motion: 'moonwalk' is not in");
  const std::string params = temp_path("marathon.yaml");
  std::ofstream(params) << "loop:\n  settle_s: .nan\n";
  expect_one_line_error(run_robot("--params " + params + " --images " + kFrames + device),
                        params + ": loop.settle_s: nan is not a finite number (range [0, 2])");
  std::remove(params.c_str());
  expect_one_line_error(run_robot("--params /no/such/marathon.yaml --images " + kFrames + device),
                        "/no/such/marathon.yaml: cannot open");
  const ToolRun range = run_robot("--rate-hz 0 --images " + kFrames);
  EXPECT_NE(range.status, 0);
  EXPECT_NE(range.err.find("--rate-hz"), std::string::npos) << range.err;
  EXPECT_EQ(lines(range.err), 1u) << range.err;
  EXPECT_EQ(board.stats().requests, 0u);  // nothing reached the board
  board.stop();
}

}  // namespace
