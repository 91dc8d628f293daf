#include "robot_run.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <thread>
#include <vector>

#include "stride/host/c3024_config.h"
#include "stride/host/camera_config.h"
#include "stride/host/cli.h"
#include "image_sequence_camera.h"
#include "stride/host/marathon_setup.h"
#include "stride/host/robot_model_urdf.h"
#include "robot_telemetry.h"
#include "stride/decision/marathon_decision.h"
#include "stride/gait/keyframe_player.h"
#include "stride/hal/c3024/c3024_bus.h"
#include "stride/hal/linux/monotonic_clock.h"
#include "stride/hal/linux/termios_serial_port.h"
#include "stride/hal/linux/v4l2_camera.h"
#include "stride/marathon/marathon_loop.h"

namespace stride::robot {
namespace {

using host::Error;
using SteadyClock = std::chrono::steady_clock;
namespace c3024 = hal::c3024;

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

bool is_writable_directory(const std::string& dir) {
  struct stat st {};
  return ::stat(dir.c_str(), &st) == 0 && S_ISDIR(st.st_mode) && ::access(dir.c_str(), W_OK) == 0;
}

// Parses "WIDTHxHEIGHT" for --frame-size.
void parse_frame_size(const std::string& text, int& width, int& height) {
  int w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X') ||
      w < 16 || h < 16 || w > static_cast<int>(config::kMaxImageWidth) ||
      h > static_cast<int>(config::kMaxImageHeight) || w % 2 != 0) {
    throw Error("--frame-size: '" + text + "' is not WIDTHxHEIGHT (even width, 16x16 to " +
                     std::to_string(config::kMaxImageWidth) + "x" +
                     std::to_string(config::kMaxImageHeight) + ")");
  }
  width = w;
  height = h;
}

// The camera stride-robot reads: the webcam, an image sequence, or none (replay mode).
struct CameraSource {
  hal::V4l2Camera v4l2;
  std::unique_ptr<ImageSequenceCamera> images;
  hal::Camera* camera = nullptr;
  int width = 0, height = 0;
  std::string name = "none";
};

void open_camera(const RobotOptions& o, CameraSource& source) {
  if (!o.images.empty()) {
    source.images = std::make_unique<ImageSequenceCamera>(o.images, o.images_loop, "--images");
    source.camera = source.images.get();
    source.width = source.images->width();
    source.height = source.images->height();
    source.name = "images:" + o.images;
    return;
  }
  parse_frame_size(o.frame_size, source.width, source.height);
  if (source.v4l2.open(o.camera_device.c_str(), static_cast<std::uint16_t>(source.width),
                       static_cast<std::uint16_t>(source.height)) != Status::kOk) {
    throw Error("--camera: " + o.camera_device + ": " + source.v4l2.last_error() +
                     (source.v4l2.last_errno() != 0
                          ? std::string(" (") + std::strerror(source.v4l2.last_errno()) + ")"
                          : std::string()));
  }
  source.camera = &source.v4l2;
  source.name = "v4l2:" + o.camera_device;
}

// Writes the frame the loop just looked at (in `bytes`, as the camera delivers it) to
// DIR/frame_NNNNN.ppm. A failed write is reported and the run goes on (the robot keeps walking).
void record_frame(const std::string& dir, std::int32_t number, const CameraSource& camera,
                  std::vector<std::uint8_t>& bytes) {
  hal::FrameBuffer frame{bytes.data(), bytes.size()};
  frame.width = static_cast<std::uint16_t>(camera.width);
  frame.height = static_cast<std::uint16_t>(camera.height);
  frame.format = camera.images ? hal::PixelFormat::kRgb24 : hal::PixelFormat::kYuyv;
  char name[32];
  std::snprintf(name, sizeof name, "/frame_%05d.ppm", static_cast<int>(number));
  try {
    host::write_file_atomically(dir + name, encode_ppm(frame));
  } catch (const Error& e) {
    std::fprintf(stderr, "stride-robot: --record: %s\n", e.what());
  }
}

// Per-look and per-tick tallies for the summary.
struct Tally {
  std::uint64_t ticks = 0, looks = 0, frames = 0, camera_errors = 0, lines_seen = 0;
  std::uint64_t planned = 0, plan_errors = 0, warnings = 0, motions_started = 0;
  std::uint64_t commands_sent = 0, commands_failed = 0, codes_sent = 0, codes_failed = 0;
  std::uint64_t status_reads = 0, tilt_reads = 0, overruns = 0, recorded = 0;
  double max_tick_ms = 0.0, perception_ms_sum = 0.0, perception_ms_max = 0.0;
  std::map<std::string, std::uint64_t> motions;  // motions started, by name
  std::string end_mode = "none";
};

nlohmann::ordered_json link_counters(const c3024::C3024Bus& bus) {
  if (bus.supports_targets()) {
    const auto c = bus.streaming().counters();
    return {{"requests", c.requests}, {"completed", c.completed},
            {"timeouts", c.timeouts}, {"retries", c.retries},
            {"failures", c.failures}, {"crc_errors", c.crc_errors},
            {"resyncs", c.resyncs},   {"stale_replies", c.stale_replies}};
  }
  const auto& c = bus.motion_code().counters();
  return {{"sent", c.sent},
          {"timeouts", c.timeouts},
          {"retries", c.retries},
          {"failures", c.failures},
          {"wrong_echo", c.wrong_echo}};
}

}  // namespace

nlohmann::ordered_json run_robot(const RobotOptions& o) {
  if (!(o.rate_hz >= 1.0 && o.rate_hz <= 200.0)) throw Error("--rate-hz: must be 1..200");
  if (!o.images.empty() && !o.camera_device.empty()) {
    throw Error("--images: give either --camera DEVICE or --images DIR, not both");
  }
  // Ctrl-C (or SIGTERM) from here on ends the run at the next tick, with its summary.
  g_stop = 0;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const bool replay = !o.replay_motion.empty();
  if (replay && (!o.images.empty() || !o.camera_device.empty())) {
    throw Error("--motion: replays one motion without a camera (drop --camera/--images)");
  }
  if (!replay && o.images.empty() && o.camera_device.empty()) {
    throw Error(
        "--camera: the marathon needs --camera DEVICE (V4L2) or --images DIR "
        "(or --motion NAME to replay one motion without a camera)");
  }

  // Cheap checks and devices first, so a bad frame, device or path is reported before the
  // (slower) motion library and URDF load.
  CameraSource camera;
  if (!replay) open_camera(o, camera);
  if (!o.record_dir.empty() && !is_writable_directory(o.record_dir)) {
    throw Error("--record: " + o.record_dir + ": not a writable directory");
  }
  if (!o.summary_path.empty()) {  // an unwritable --summary is found out now, not after the run
    const std::string probe = o.summary_path + ".tmp";
    if (std::FILE* f = std::fopen(probe.c_str(), "w")) {
      std::fclose(f);
      std::remove(probe.c_str());
    } else {
      throw Error(o.summary_path + ": cannot open for writing");
    }
  }
  const host::C3024Settings settings = host::load_c3024_settings(o.c3024_path, o.link);
  const std::string device = o.device.empty() ? settings.device : o.device;
  hal::MonotonicClock clock;
  hal::TermiosSerialPort port;
  const Status opened = port.open(device.c_str(), settings.link.baud);
  if (opened != Status::kOk) {
    throw Error(device + ": cannot open serial port (" + to_string(opened) + ", " +
                     std::strerror(port.last_errno()) + ")");
  }

  // Configuration: the same files as the simulator, loaded by the same code.
  const host::CameraConfig camera_model = host::load_camera_config(o.camera_model_path);
  std::unique_ptr<host::MarathonVision> vision;
  if (!replay) {
    vision = host::make_marathon_vision(o.colors_path,
                                        camera_model.scaled_to(camera.width, camera.height),
                                        camera_model.pose(), o.markers, o.camera_model_path);
  }
  const host::MarathonLibrary lib = host::load_marathon_library(o.motions_path);
  const decision::ControllerConfig controller =
      host::make_marathon_controller(lib, o.use_planner, o.motions_path);
  const gait::RobotModel model = host::load_robot_model_urdf(o.urdf_path);
  const float period_s = static_cast<float>(1.0 / o.rate_hz);
  const auto move_ms = static_cast<std::uint16_t>(std::lround(static_cast<double>(period_s) * 1e3));

  const gait::Motion* replay_motion = nullptr;
  if (replay) {
    std::size_t index = 0;
    if (gait::find_motion_index(*lib.motions, o.replay_motion.c_str(), index) != Status::kOk) {
      throw Error("--motion: '" + o.replay_motion + "' is not in " + o.motions_path);
    }
    replay_motion = &lib.motions->motions[index];
  }
  const gait::Motion& forward =
      lib.motion(controller.intent_motion[static_cast<std::size_t>(decision::Intent::kForward)]);
  const JointArray<float> pose0 = (replay ? *replay_motion : forward).keyframes[0].angle_rad;

  marathon::MarathonLoopConfig loop_config;
  auto work = std::make_unique<decision::PerceptionWork>();
  std::vector<std::uint8_t> frame_bytes;
  if (!replay) {
    loop_config =
        host::make_marathon_loop_config(lib, controller, *vision, period_s, o.motions_path);
    loop_config.tilt_correction.gain_pitch = static_cast<float>(o.tilt_gain);
    loop_config.tilt_correction.gain_roll = static_cast<float>(o.tilt_gain);
    loop_config.look_ahead_s = static_cast<float>(o.look_ahead_s);
    loop_config.settle_s = static_cast<float>(o.settle_s);
    // Recorded frames are the looks' (--record): watching while walking would take them out of
    // turn.
    if (camera.images) loop_config.watch_period_s = 0.0f;
    frame_bytes.resize(static_cast<std::size_t>(camera.width) *
                       static_cast<std::size_t>(camera.height) * 3u);
  }
  RobotTelemetry telemetry(o.lcm_url);

  // The C3024 board.
  c3024::C3024Bus bus(port, clock, settings.link);
  c3024::C3024TiltSensor tilt_sensor(bus);
  const bool streaming = bus.supports_targets();

  std::unique_ptr<marathon::MarathonLoop> loop;
  if (!replay) {
    loop = std::make_unique<marathon::MarathonLoop>(
        model, loop_config, *camera.camera, tilt_sensor, bus, clock,
        hal::FrameBuffer{frame_bytes.data(), frame_bytes.size()}, *work);
    if (loop->validate() != Status::kOk) {
      throw Error(o.motions_path + ": the marathon loop refuses this configuration");
    }
    loop->reset(pose0);
  }
  gait::PlayerParams replay_params;
  replay_params.control_period_s = period_s;
  gait::KeyframePlayer replay_player(model, replay_params);
  replay_player.reset(pose0);
  const gait::KeyframePlayer& player = replay ? replay_player : loop->player();

  Tally tally;
  // Stand up: power the servos and move to the first pose slowly (streaming link). The stock
  // motion-code board program starts standing by itself.
  if (streaming) {
    const Status torque = bus.set_torque(true);
    if (torque != Status::kOk) {
      throw Error(device + ": the C3024 board does not answer on the streaming link (" +
                       to_string(torque) + " at " + std::to_string(settings.link.baud) +
                       " baud; check --link and the board's firmware)");
    }
    if (o.stand_s > 0.0) {
      const auto stand_ms =
          static_cast<std::uint16_t>(std::lround(std::min(o.stand_s, 60.0) * 1e3));
      (bus.set_targets(pose0, stand_ms) == Status::kOk ? tally.commands_sent
                                                       : tally.commands_failed)++;
      std::this_thread::sleep_for(std::chrono::duration<double>(o.stand_s));
    }
  }

  const auto period = std::chrono::duration_cast<SteadyClock::duration>(
      std::chrono::duration<double>(static_cast<double>(period_s)));
  const auto start = SteadyClock::now();
  auto next_tick = start;
  std::string end = "signal";
  const gait::Motion* last_current = nullptr;
  std::size_t last_completed = 0;
  std::int32_t frame_number = 0;
  JointArray<hal::ServoStatus> measured{};
  bool images_done = false;

  while (true) {
    const auto tick_start = SteadyClock::now();
    const double t = std::chrono::duration<double>(tick_start - start).count();
    if (g_stop != 0) {
      end = "signal";
      break;
    }
    if (o.duration_s > 0.0 && t >= o.duration_s) {
      end = "duration";
      break;
    }
    ServoSample sample;
    sample.utime = RobotTelemetry::now_utime();
    sample.move_time_ms = move_ms;
    if (replay) {
      if (!replay_player.busy() && replay_player.enqueue(*replay_motion) != Status::kOk) {
        throw Error(o.motions_path + ": '" + o.replay_motion + "' refused by the player");
      }
      replay_player.tick(sample.target_rad);
      sample.status = bus.set_targets(sample.target_rad, move_ms);
    } else {
      marathon::LoopTick tick;
      loop->tick(static_cast<float>(t), false, tick);
      if (tick.looked && !tick.frame_ok && camera.images && camera.images->exhausted()) {
        // The sequence is over: this look saw nothing and is not kept; the tick's servo
        // command has gone out, so it is counted, and the run ends after it.
        end = "images_done";
        images_done = true;
      } else if (tick.looked) {
        ++tally.looks;
        tally.frames += tick.frame_ok ? 1u : 0u;
        tally.camera_errors += tick.frame_ok ? 0u : 1u;
        tally.lines_seen += tick.seen.line.found ? 1u : 0u;
        tally.planned += tick.step.planned ? 1u : 0u;
        tally.plan_errors += tick.plan_status != Status::kOk ? 1u : 0u;
        tally.warnings += tick.step.decision.warning ? 1u : 0u;
        const double ms = static_cast<double>(tick.perception_us) * 1e-3;
        tally.perception_ms_sum += ms;
        tally.perception_ms_max = std::max(tally.perception_ms_max, ms);
        tally.end_mode = decision::to_string(tick.step.decision.mode);
        if (!o.record_dir.empty() && tick.frame_ok) {
          record_frame(o.record_dir, frame_number, camera, frame_bytes);
          ++tally.recorded;
        }
        telemetry.look(sample.utime, frame_number++, *loop, loop_config, *work, tick);
        if (streaming) {
          telemetry.imu(sample.utime, tick.tilt);
          ++tally.tilt_reads;
        }
      }
      sample.target_rad = tick.targets_rad;
      sample.status = tick.servo_status;
    }

    // A new basic motion began in the player: count it; on the motion-code link the board
    // plays it, so its number goes out now (the board is deaf while it plays the last one).
    // (Not on the tick the image sequence ran out: that look's motion is not walked.)
    const gait::Motion* current = player.current();
    if (!images_done && current != nullptr &&
        (current != last_current || player.motions_completed() != last_completed)) {
      ++tally.motions_started;
      ++tally.motions[current->name.data()];
      if (!streaming) {
        const auto index = static_cast<std::size_t>(current - lib.motions->motions.data());
        sample.motion_code = static_cast<std::int16_t>(index + 1);  // code k = motions[k - 1]
        const Status sent = bus.play_motion(static_cast<std::uint8_t>(index + 1));
        sample.status = sent;
        (sent == Status::kOk ? tally.codes_sent : tally.codes_failed)++;
      }
    }
    last_current = current;
    last_completed = player.motions_completed();

    if (streaming) {
      (sample.status == Status::kOk ? tally.commands_sent : tally.commands_failed)++;
      if (o.status_every > 0 && tally.ticks % static_cast<std::uint64_t>(o.status_every) == 0) {
        if (bus.read_status(measured) == Status::kOk) {
          sample.measured = &measured;
          ++tally.status_reads;
        }
        hal::Tilt tilt;
        if (tilt_sensor.read(tilt) == Status::kOk) {
          telemetry.imu(sample.utime, tilt);
          ++tally.tilt_reads;
        }
      }
    }
    telemetry.servo(sample, bus);
    ++tally.ticks;

    if (images_done) break;
    if (!replay && loop->stopped() && !player.busy()) {
      end = "decision_stopped";
      break;
    }
    const auto done = SteadyClock::now();
    tally.max_tick_ms = std::max(
        tally.max_tick_ms, std::chrono::duration<double, std::milli>(done - tick_start).count());
    next_tick += period;
    if (done > next_tick) {  // late: count it and restart the schedule from now
      ++tally.overruns;
      next_tick = done;
    } else {
      std::this_thread::sleep_until(next_tick);
    }
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (streaming && !o.keep_torque && bus.set_torque(false) != Status::kOk) {
    ++tally.commands_failed;
  }
  const double elapsed = std::chrono::duration<double>(SteadyClock::now() - start).count();

  nlohmann::ordered_json motions = nlohmann::ordered_json::object();
  for (const auto& [name, count] : tally.motions) motions[name] = count;
  nlohmann::ordered_json j;
  j["mode"] = replay ? "replay" : "marathon";
  j["end"] = end;
  j["elapsed_s"] = elapsed;
  j["ticks"] = tally.ticks;
  j["rate_hz"] = o.rate_hz;
  j["overruns"] = tally.overruns;
  j["max_tick_ms"] = tally.max_tick_ms;
  j["device"] = device;
  j["link"] = host::link_kind_name(settings.link.kind);
  j["camera"] = camera.name;
  if (replay) j["motion"] = o.replay_motion;
  j["looks"] = tally.looks;
  j["frames"] = tally.frames;
  j["camera_errors"] = tally.camera_errors;
  if (!o.record_dir.empty()) j["recorded"] = tally.recorded;
  j["lines_seen"] = tally.lines_seen;
  j["planned"] = tally.planned;
  j["plan_errors"] = tally.plan_errors;
  j["warnings"] = tally.warnings;
  j["end_mode"] = tally.end_mode;
  j["perception_ms_mean"] =
      tally.looks > 0 ? tally.perception_ms_sum / static_cast<double>(tally.looks) : 0.0;
  j["perception_ms_max"] = tally.perception_ms_max;
  j["motions_started"] = tally.motions_started;
  j["motions"] = motions;
  j["commands_sent"] = tally.commands_sent;
  j["commands_failed"] = tally.commands_failed;
  j["codes_sent"] = tally.codes_sent;
  j["codes_failed"] = tally.codes_failed;
  j["status_reads"] = tally.status_reads;
  j["tilt_reads"] = tally.tilt_reads;
  j["telemetry"] = RobotTelemetry::enabled() ? "lcm" : "off";
  j["telemetry_published"] = telemetry.published();
  j["telemetry_errors"] = telemetry.errors();
  j["link_counters"] = link_counters(bus);
  if (!o.summary_path.empty()) host::write_file_atomically(o.summary_path, j.dump() + "\n");
  return j;
}

}  // namespace stride::robot
