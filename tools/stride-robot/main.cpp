// stride-robot: the on-robot loop. SKELETON (issue 7): config loading, the HAL wiring (C3024 over
// termios, V4L2 camera, monotonic clock), a fixed-rate loop that plays one motion of the motion
// library over either C3024 link, and STRIDE_SERVO_CMD (+ STRIDE_IMU on the streaming link)
// telemetry. Vision -> decision -> planner
// are not wired in yet: the loop walks the chosen motion over and over, it does not follow a line.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <limits>
#include <thread>
#include <vector>

#include "c3024_config.h"
#include "cli.h"
#include "motion_library.h"
#include "robot_model_urdf.h"
#include "stride/gait/keyframe_player.h"
#include "stride/hal/c3024/c3024_bus.h"
#include "stride/hal/linux/monotonic_clock.h"
#include "stride/hal/linux/termios_serial_port.h"
#include "stride/hal/linux/v4l2_camera.h"
#include "stride/imu_t.hpp"
#include "telemetry.h"

namespace {

using stride::host::UsageError;
namespace c3024 = stride::hal::c3024;

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

struct Options {
  std::string c3024_path = "data/hal/c3024.yaml";
  std::string device;
  std::string link;
  std::string motions_path = "data/motions/hit2.yaml";
  std::string urdf_path = "data/robots/hit2.urdf";
  std::string motion = "forward";
  std::string camera;
  std::string lcm_url;
  double rate_hz = 50.0;
  double duration_s = 0.0;
  int status_every = 10;
};

nlohmann::json run(const Options& o) {
  const auto settings = stride::host::load_c3024_settings(o.c3024_path, o.link);
  const std::string device = o.device.empty() ? settings.device : o.device;
  const auto library = stride::host::load_motion_library(o.motions_path);
  std::size_t motion_index = 0;
  if (stride::gait::find_motion_index(*library, o.motion.c_str(), motion_index) !=
      stride::Status::kOk) {
    throw UsageError("--motion: '" + o.motion + "' is not in " + o.motions_path);
  }
  const stride::gait::Motion& motion = library->motions[motion_index];
  const stride::gait::RobotModel model = stride::host::load_robot_model_urdf(o.urdf_path);

  stride::hal::MonotonicClock clock;
  stride::hal::TermiosSerialPort port;
  const stride::Status opened = port.open(device.c_str(), settings.link.baud);
  if (opened != stride::Status::kOk) {
    throw UsageError(device + ": cannot open serial port (" + stride::to_string(opened) + ", " +
                     std::strerror(port.last_errno()) + ")");
  }
  c3024::C3024Bus bus(port, clock, settings.link);
  c3024::C3024TiltSensor tilt_sensor(bus);

  stride::hal::V4l2Camera camera;
  std::vector<std::uint8_t> pixels;
  if (!o.camera.empty()) {
    if (camera.open(o.camera.c_str(), 640, 480) != stride::Status::kOk) {
      throw UsageError("--camera: " + o.camera + ": " + camera.last_error() +
                       (camera.last_errno() != 0
                            ? std::string(" (") + std::strerror(camera.last_errno()) + ")"
                            : std::string()));
    }
    pixels.resize(640 * 480 * 2);
  }

  stride::host::Telemetry telemetry(o.lcm_url);
  const double period_s = 1.0 / o.rate_hz;
  stride::gait::PlayerParams params;
  params.control_period_s = static_cast<float>(period_s);
  stride::gait::KeyframePlayer player(model, params);
  const auto move_time_ms = static_cast<std::uint16_t>(period_s * 1000.0 + 0.5);

  std::uint64_t ticks = 0, sent = 0, failed = 0, not_supported = 0, frames = 0, camera_errors = 0;
  std::uint64_t motions_started = 0, tilt_reads = 0;
  stride::Status last_status = stride::Status::kOk;
  if (bus.supports_targets()) {
    if (bus.set_torque(true) != stride::Status::kOk) ++failed;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const auto start = std::chrono::steady_clock::now();
  auto next_tick = start;
  auto motion_ends = start;
  stride::servo_cmd_t cmd{};
  for (auto& m : cmd.measured_rad) m = std::numeric_limits<float>::quiet_NaN();
  while (g_stop == 0) {
    const auto now = std::chrono::steady_clock::now();
    if (o.duration_s > 0.0 && now - start >= std::chrono::duration<double>(o.duration_s)) break;
    if (!o.camera.empty()) {  // vision is not wired in yet: the frame is only grabbed
      stride::hal::FrameBuffer frame;
      frame.data = pixels.data();
      frame.capacity_bytes = pixels.size();
      if (camera.grab(frame) == stride::Status::kOk) {
        ++frames;
      } else {
        ++camera_errors;
      }
    }
    cmd = stride::servo_cmd_t{};
    cmd.utime = stride::host::Telemetry::now_utime();
    cmd.motion_code = -1;
    if (bus.supports_targets()) {
      if (!player.busy()) {
        if (player.enqueue(motion) == stride::Status::kOk) ++motions_started;
      }
      stride::JointArray<float> targets{};
      player.tick(targets);
      last_status = bus.set_targets(targets, move_time_ms);
      for (std::size_t j = 0; j < stride::kNumJoints; ++j) cmd.target_rad[j] = targets[j];
      cmd.move_time_ms = static_cast<std::int16_t>(move_time_ms);
      cmd.link = stride::servo_cmd_t::LINK_STREAMING;
      if (o.status_every > 0 && ticks % static_cast<std::uint64_t>(o.status_every) == 0) {
        stride::JointArray<stride::hal::ServoStatus> status{};
        if (bus.read_status(status) == stride::Status::kOk) {
          for (std::size_t j = 0; j < stride::kNumJoints; ++j) {
            cmd.measured_rad[j] = status[j].position_rad;
            cmd.responding[j] = status[j].responding;
          }
        }
      }
      stride::hal::Tilt tilt;
      if (tilt_sensor.read(tilt) == stride::Status::kOk) {  // the tilt sensor on the board's AD
        stride::imu_t imu{};
        imu.utime = cmd.utime;
        imu.roll_rad = tilt.roll_rad;
        imu.pitch_rad = tilt.pitch_rad;
        telemetry.publish(stride::host::kChannelImu, imu);
        ++tilt_reads;
      }
      stride::host::fill_link_counters(bus.streaming().counters(), cmd);
    } else {
      cmd.link = stride::servo_cmd_t::LINK_MOTION_CODE;
      for (auto& m : cmd.measured_rad) m = std::numeric_limits<float>::quiet_NaN();
      last_status = stride::Status::kOk;
      if (now >= motion_ends) {  // the board is deaf while it plays: send only when it is done
        const auto code = static_cast<std::uint8_t>(motion_index + 1);
        last_status = bus.play_motion(code);
        cmd.motion_code = code;
        if (last_status == stride::Status::kOk) {
          ++motions_started;
          motion_ends = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(motion.duration_s));
        }
      }
      const auto& mc = bus.motion_code().counters();
      cmd.requests = static_cast<std::int32_t>(mc.sent + mc.failures);
      cmd.timeouts = static_cast<std::int32_t>(mc.timeouts);
      cmd.retries = static_cast<std::int32_t>(mc.retries);
      cmd.failures = static_cast<std::int32_t>(mc.failures);
    }
    cmd.status = static_cast<std::int8_t>(last_status);
    if (last_status == stride::Status::kOk) {
      if (bus.supports_targets() || cmd.motion_code >= 0) ++sent;
    } else if (last_status == stride::Status::kNotSupported) {
      ++not_supported;
    } else {
      ++failed;
    }
    telemetry.publish(stride::host::kChannelServoCmd, cmd);
    ++ticks;
    next_tick += std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(period_s));
    std::this_thread::sleep_until(next_tick);
  }
  if (bus.supports_targets()) {
    if (bus.set_torque(false) != stride::Status::kOk) ++failed;
  }
  const auto elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start);
  nlohmann::json link_counters;
  if (bus.supports_targets()) {
    const auto c = bus.streaming().counters();
    link_counters = {{"requests", c.requests}, {"completed", c.completed},
                     {"timeouts", c.timeouts}, {"retries", c.retries},
                     {"failures", c.failures}, {"crc_errors", c.crc_errors},
                     {"resyncs", c.resyncs},   {"stale_replies", c.stale_replies}};
  } else {
    const auto& c = bus.motion_code().counters();
    link_counters = {{"sent", c.sent},
                     {"timeouts", c.timeouts},
                     {"retries", c.retries},
                     {"failures", c.failures},
                     {"wrong_echo", c.wrong_echo}};
  }
  return {{"device", device},
          {"link", stride::host::link_kind_name(settings.link.kind)},
          {"motion", o.motion},
          {"elapsed_s", elapsed.count()},
          {"ticks", ticks},
          {"commands_sent", sent},
          {"commands_failed", failed},
          {"motions_started", motions_started},
          {"tilt_reads", tilt_reads},
          {"camera_frames", frames},
          {"camera_errors", camera_errors},
          {"telemetry_published", telemetry.published()},
          {"link_counters", link_counters},
          {"missing", "vision, decision and planner are not wired in: the loop replays --motion"}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Stride on the robot (skeleton): C3024 + V4L2 + telemetry, replaying one motion",
               "stride-robot"};
  Options o;
  app.add_option("--c3024", o.c3024_path, "C3024 link config (YAML)")->check(CLI::ExistingFile);
  app.add_option("--device", o.device, "serial device (overrides the config's device)");
  app.add_option("--link", o.link, "motion_code or streaming (overrides the config)");
  app.add_option("--motions", o.motions_path, "motion library (YAML)")->check(CLI::ExistingFile);
  app.add_option("--urdf", o.urdf_path, "robot model (URDF), for the servo limits")
      ->check(CLI::ExistingFile);
  app.add_option("--motion", o.motion, "the motion to replay (default forward)");
  app.add_option("--camera", o.camera, "V4L2 device, e.g. /dev/video0 (default: no camera)");
  app.add_option("--lcm-url", o.lcm_url, "LCM URL for telemetry (default $LCM_DEFAULT_URL)");
  app.add_option("--rate-hz", o.rate_hz, "control rate")->check(CLI::Range(1.0, 200.0));
  app.add_option("--duration-s", o.duration_s, "stop after this long (0: until SIGINT)")
      ->check(CLI::Range(0.0, 1e6));
  app.add_option("--status-every", o.status_every, "READ_STATUS every N ticks (0: never)")
      ->check(CLI::Range(0, 1000));
  app.callback([&] { stride::host::print_json(run(o)); });
  return stride::host::run_tool(app, argc, argv);
}
