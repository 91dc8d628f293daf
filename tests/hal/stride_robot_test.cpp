// stride-robot (skeleton) against the emulator on a pty for a few seconds, both links: it runs,
// its commands reach the emulated servos, telemetry is logged; a missing device is one line.
#include <gtest/gtest.h>

#include <lcm/eventlog.h>
#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>
#include "tool_run.h"

#include <cstdio>
#include <fstream>
#include <string>

#include "emulator.h"
#include "tool_run.h"

namespace {

using stride::emu::C3024Emulator;
using stride::hal::c3024::LinkKind;

using stride::test::ToolRun;

ToolRun run_robot(const std::string& args) {
  return stride::test::run_command(std::string("cd ") + STRIDE_SOURCE_DIR + " && timeout 20 " +
                                   STRIDE_ROBOT_BIN + " " + args);
}

TEST(StrideRobot, StreamingLinkDrivesTheEmulatedServos) {
  C3024Emulator emulator(LinkKind::kStreaming, 115200, true, {});
  emulator.start();
  const std::string log =
      ::testing::TempDir() + "stride_robot_" + std::to_string(getpid()) + ".lcm";
  const ToolRun r = run_robot("--device " + emulator.device_path() +
                              " --link streaming --duration-s 1.5 --rate-hz 50 --lcm-url 'file://" +
                              log + "?mode=w'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["ticks"].get<int>(), 50);
  EXPECT_EQ(j["commands_failed"], 0);
  const std::size_t executed = emulator.executed().size();
  EXPECT_EQ(static_cast<int>(executed), j["commands_sent"].get<int>());
  EXPECT_FALSE(emulator.torque_on());  // switched off at the end
  // The forward motion moved the legs away from zero.
  float moved = 0.0f;
  for (const auto& e : emulator.executed()) moved = std::max(moved, std::fabs(e.target_rad[3]));
  EXPECT_GT(moved, 0.05f);
  emulator.stop();

  lcm_eventlog_t* file = lcm_eventlog_create(log.c_str(), "r");
  ASSERT_NE(file, nullptr);
  int servo_events = 0;
  int imu_events = 0;
  while (lcm_eventlog_event_t* e = lcm_eventlog_read_next_event(file)) {
    const std::string channel(e->channel);
    servo_events += channel == "STRIDE_SERVO_CMD" ? 1 : 0;
    imu_events += channel == "STRIDE_IMU" ? 1 : 0;
    lcm_eventlog_free_event(e);
  }
  lcm_eventlog_destroy(file);
  EXPECT_EQ(servo_events, j["ticks"].get<int>());
  EXPECT_EQ(imu_events, j["tilt_reads"].get<int>());
  EXPECT_GT(imu_events, 0);
  std::remove(log.c_str());
}

TEST(StrideRobot, MotionCodeLinkPlaysStoredMotions) {
  C3024Emulator emulator(LinkKind::kMotionCode, 9600, true, {});
  emulator.start();
  const ToolRun r = run_robot("--device " + emulator.device_path() +
                              " --link motion_code --motion step_forward --duration-s 1 "
                              "--rate-hz 20 --lcm-url memq://");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GE(j["motions_started"].get<int>(), 1);
  EXPECT_EQ(j["commands_failed"], 0);
  EXPECT_GE(emulator.stats().codes_received, 1u);
  emulator.stop();
}

TEST(StrideRobot, MissingDeviceIsOneLine) {
  const ToolRun r = run_robot("--device /dev/stride-no-such-tty --duration-s 1");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("stride-robot: /dev/stride-no-such-tty: cannot open serial port"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
}

TEST(StrideRobot, MissingCameraIsOneLine) {
  C3024Emulator emulator(LinkKind::kStreaming, 115200, false, {});
  emulator.start();
  const ToolRun r =
      run_robot("--device " + emulator.device_path() +
                " --link streaming --camera /dev/stride-no-such-video --duration-s 1");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--camera: /dev/stride-no-such-video"), std::string::npos) << r.err;
  emulator.stop();
}

}  // namespace
