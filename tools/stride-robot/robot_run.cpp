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

#include "image_sequence_camera.h"
#include "robot_telemetry.h"
#include "stride/decision/marathon_decision.h"
#include "stride/gait/keyframe_player.h"
#include "stride/hal/c3024/c3024_bus.h"
#include "stride/hal/linux/iio_gyro.h"
#include "stride/hal/linux/monotonic_clock.h"
#include "stride/hal/linux/termios_serial_port.h"
#include "stride/hal/linux/v4l2_camera.h"
#include "stride/host/c3024_config.h"
#include "stride/host/camera_config.h"
#include "stride/host/cli.h"
#include "stride/host/marathon_params.h"
#include "stride/host/marathon_setup.h"
#include "stride/host/robot_model_urdf.h"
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

// The flags that cannot go together, or are missing, before anything is opened.
void check_options(const RobotOptions& o) {
  if (!(o.rate_hz >= 1.0 && o.rate_hz <= 200.0)) throw Error("--rate-hz: must be 1..200");
  if (!o.images.empty() && !o.camera_device.empty()) {
    throw Error("--images: give either --camera DEVICE or --images DIR, not both");
  }
  const bool replay = !o.replay_motion.empty();
  if (replay && (!o.images.empty() || !o.camera_device.empty())) {
    throw Error("--motion: replays one motion without a camera (drop --camera/--images)");
  }
  if (!replay && o.images.empty() && o.camera_device.empty()) {
    throw Error(
        "--camera: the marathon needs --camera DEVICE (V4L2) or --images DIR "
        "(or --motion NAME to replay one motion without a camera)");
  }
}

// An unwritable --record or --summary is found out now, not after the run.
void check_outputs(const RobotOptions& o) {
  if (!o.record_dir.empty() && !is_writable_directory(o.record_dir)) {
    throw Error("--record: " + o.record_dir + ": not a writable directory");
  }
  if (o.summary_path.empty()) return;
  const std::string probe = o.summary_path + ".tmp";
  std::FILE* f = std::fopen(probe.c_str(), "w");
  if (f == nullptr) throw Error(o.summary_path + ": cannot open for writing");
  std::fclose(f);
  std::remove(probe.c_str());
}

// The parameter file, then the tuning flags given over it.
marathon::MarathonParams marathon_params(const RobotOptions& o) {
  marathon::MarathonParams params = host::load_marathon_params(o.params_path);
  if (o.use_planner) params.plan.use_planner = *o.use_planner;
  if (o.look_ahead_s) params.loop.look_ahead_s = static_cast<float>(*o.look_ahead_s);
  if (o.settle_s) params.loop.settle_s = static_cast<float>(*o.settle_s);
  if (o.tilt_gain) {
    params.loop.tilt_correction.gain_pitch = params.loop.tilt_correction.gain_roll =
        static_cast<float>(*o.tilt_gain);
  }
  host::check_marathon_params(params, o.params_path + " and the flags");
  return params;
}

// Everything the run is configured from: the same files as the simulator, loaded by the same
// code, and the loop over the devices (none in replay mode).
struct RobotSetup {
  host::MarathonLibrary lib;
  gait::RobotModel model;
  std::unique_ptr<host::MarathonVision> vision;
  marathon::MarathonLoopConfig loop_config;
  std::unique_ptr<decision::PerceptionWork> work = std::make_unique<decision::PerceptionWork>();
  std::vector<std::uint8_t> frame_bytes;
  const gait::Motion* replay_motion = nullptr;  // replay mode: the motion played over and over
  JointArray<float> pose0{};                    // the start pose
  float period_s = 0.0f;
};

void load_setup(const RobotOptions& o, const CameraSource& camera, RobotSetup& setup) {
  const bool replay = !o.replay_motion.empty();
  const host::CameraConfig camera_model = host::load_camera_config(o.camera_model_path);
  const marathon::MarathonParams params = marathon_params(o);
  if (!replay) {
    setup.vision = host::make_marathon_vision(
        o.colors_path, camera_model.scaled_to(camera.width, camera.height), camera_model.pose(),
        o.markers, params.perception, o.camera_model_path);
  }
  setup.lib = host::load_marathon_library(o.motions_path);
  const decision::ControllerConfig controller =
      host::make_marathon_controller(setup.lib, params, o.motions_path);
  setup.model = host::load_robot_model_urdf(o.urdf_path);
  setup.period_s = static_cast<float>(1.0 / o.rate_hz);
  if (replay) {
    std::size_t index = 0;
    if (gait::find_motion_index(*setup.lib.motions, o.replay_motion.c_str(), index) !=
        Status::kOk) {
      throw Error("--motion: '" + o.replay_motion + "' is not in " + o.motions_path);
    }
    setup.replay_motion = &setup.lib.motions->motions[index];
  }
  setup.pose0 = (replay ? *setup.replay_motion : host::start_motion(setup.lib, controller))
                    .keyframes[0]
                    .angle_rad;
  if (replay) return;
  setup.loop_config = host::make_marathon_loop_config(setup.lib, controller, *setup.vision,
                                                      params.loop, setup.period_s, o.motions_path);
  // Recorded frames are the looks' (--record): watching while walking would take them out of
  // turn.
  if (camera.images) setup.loop_config.loop.watch_period_s = 0.0f;
  setup.frame_bytes.resize(static_cast<std::size_t>(camera.width) *
                           static_cast<std::size_t>(camera.height) * 3u);
}

// The run over the devices: each control period the loop (or the replay's player) ticks, its
// targets go to the board, and what happened is counted and published.
class RobotRun {
 public:
  RobotRun(const RobotOptions& o, const CameraSource& camera, RobotSetup& setup,
           c3024::C3024Bus& bus, c3024::C3024TiltSensor& tilt_sensor, hal::Clock& clock,
           RobotTelemetry& telemetry, hal::Gyro* gyro)
      : o_(o),
        camera_(camera),
        setup_(setup),
        bus_(bus),
        tilt_sensor_(tilt_sensor),
        telemetry_(telemetry),
        streaming_(bus.supports_targets()),
        move_ms_(
            static_cast<std::uint16_t>(std::lround(static_cast<double>(setup.period_s) * 1e3))),
        replay_player_(setup.model, player_params(setup.period_s)) {
    if (!o.replay_motion.empty()) {
      replay_player_.reset(setup.pose0);
      player_ = &replay_player_;
      return;
    }
    loop_ = std::make_unique<marathon::MarathonLoop>(
        setup.model, setup.loop_config, *camera.camera, tilt_sensor, bus, clock,
        hal::FrameBuffer{setup.frame_bytes.data(), setup.frame_bytes.size()}, *setup.work, gyro);
    if (loop_->validate() != Status::kOk) {
      throw Error(o.motions_path + ": the marathon loop refuses this configuration");
    }
    loop_->reset(setup.pose0);
    replay_player_.reset(setup.pose0);
    player_ = &loop_->player();
  }

  // Stand up: power the servos and move to the first pose slowly (streaming link). The stock
  // motion-code board program starts standing by itself.
  void stand_up(const std::string& device, const host::C3024Settings& settings) {
    if (!streaming_) return;
    const Status torque = bus_.set_torque(true);
    if (torque != Status::kOk) {
      throw Error(device + ": the C3024 board does not answer on the streaming link (" +
                  to_string(torque) + " at " + std::to_string(settings.link.baud) +
                  " baud; check --link and the board's firmware)");
    }
    if (o_.stand_s <= 0.0) return;
    const auto stand_ms = static_cast<std::uint16_t>(std::lround(std::min(o_.stand_s, 60.0) * 1e3));
    (bus_.set_targets(setup_.pose0, stand_ms) == Status::kOk ? tally_.commands_sent
                                                             : tally_.commands_failed)++;
    std::this_thread::sleep_for(std::chrono::duration<double>(o_.stand_s));
  }

  // Ticks until a signal, the duration, the image sequence's end or the decision's stop.
  void run() {
    const auto period = std::chrono::duration_cast<SteadyClock::duration>(
        std::chrono::duration<double>(static_cast<double>(setup_.period_s)));
    start_ = SteadyClock::now();
    auto next_tick = start_;
    while (true) {
      const auto tick_start = SteadyClock::now();
      const double t = std::chrono::duration<double>(tick_start - start_).count();
      if (g_stop != 0) {
        end_ = "signal";
        break;
      }
      if (o_.duration_s > 0.0 && t >= o_.duration_s) {
        end_ = "duration";
        break;
      }
      ServoSample sample;
      sample.utime = RobotTelemetry::now_utime();
      sample.move_time_ms = move_ms_;
      if (loop_) {
        tick_loop(t, sample);
      } else {
        tick_replay(sample);
      }
      note_motion_start(sample);
      if (streaming_) stream_status(sample);
      telemetry_.servo(sample, bus_);
      ++tally_.ticks;
      if (images_done_) break;
      if (loop_ && loop_->stopped() && !player_->busy()) {
        end_ = "decision_stopped";
        break;
      }
      const auto done = SteadyClock::now();
      tally_.max_tick_ms = std::max(
          tally_.max_tick_ms, std::chrono::duration<double, std::milli>(done - tick_start).count());
      next_tick += period;
      if (done > next_tick) {  // late: count it and restart the schedule from now
        ++tally_.overruns;
        next_tick = done;
      } else {
        std::this_thread::sleep_until(next_tick);
      }
    }
  }

  // Leaves the servos powered only with --keep-torque (streaming link).
  void power_down() {
    if (streaming_ && !o_.keep_torque && bus_.set_torque(false) != Status::kOk) {
      ++tally_.commands_failed;
    }
  }

  double elapsed_s() const {
    return std::chrono::duration<double>(SteadyClock::now() - start_).count();
  }
  const Tally& tally() const { return tally_; }
  const std::string& end() const { return end_; }

 private:
  static gait::PlayerParams player_params(float period_s) {
    gait::PlayerParams params;
    params.control_period_s = period_s;
    return params;
  }

  void tick_replay(ServoSample& sample) {
    if (!replay_player_.busy() && replay_player_.enqueue(*setup_.replay_motion) != Status::kOk) {
      throw Error(o_.motions_path + ": '" + o_.replay_motion + "' refused by the player");
    }
    replay_player_.tick(sample.target_rad);
    sample.status = bus_.set_targets(sample.target_rad, move_ms_);
  }

  void tick_loop(double t, ServoSample& sample) {
    marathon::LoopTick tick;
    loop_->tick(static_cast<float>(t), false, tick);
    if (tick.looked && !tick.frame_ok && camera_.images && camera_.images->exhausted()) {
      // The sequence is over: this look saw nothing and is not kept; the tick's servo
      // command has gone out, so it is counted, and the run ends after it.
      end_ = "images_done";
      images_done_ = true;
    } else if (tick.looked) {
      count_look(tick);
      if (!o_.record_dir.empty() && tick.frame_ok) {
        record_frame(o_.record_dir, frame_number_, camera_, setup_.frame_bytes);
        ++tally_.recorded;
      }
      telemetry_.look(sample.utime, frame_number_++, *loop_, setup_.loop_config, *setup_.work,
                      tick);
      if (streaming_) {
        telemetry_.imu(sample.utime, tick.tilt);
        ++tally_.tilt_reads;
      }
    }
    sample.target_rad = tick.targets_rad;
    sample.status = tick.servo_status;
  }

  void count_look(const marathon::LoopTick& tick) {
    ++tally_.looks;
    tally_.frames += tick.frame_ok ? 1u : 0u;
    tally_.camera_errors += tick.frame_ok ? 0u : 1u;
    tally_.lines_seen += tick.seen.line.found ? 1u : 0u;
    tally_.planned += tick.step.planned ? 1u : 0u;
    tally_.plan_errors += tick.plan_status != Status::kOk ? 1u : 0u;
    tally_.warnings += tick.step.decision.warning ? 1u : 0u;
    const double ms = static_cast<double>(tick.perception_us) * 1e-3;
    tally_.perception_ms_sum += ms;
    tally_.perception_ms_max = std::max(tally_.perception_ms_max, ms);
    tally_.end_mode = decision::to_string(tick.step.decision.mode);
  }

  // A new basic motion began in the player: count it; on the motion-code link the board
  // plays it, so its number goes out now (the board is deaf while it plays the last one).
  // (Not on the tick the image sequence ran out: that look's motion is not walked.)
  void note_motion_start(ServoSample& sample) {
    const gait::Motion* current = player_->current();
    if (!images_done_ && current != nullptr &&
        (current != last_current_ || player_->motions_completed() != last_completed_)) {
      ++tally_.motions_started;
      ++tally_.motions[current->name.data()];
      if (!streaming_) {
        const auto index = static_cast<std::size_t>(current - setup_.lib.motions->motions.data());
        sample.motion_code = static_cast<std::int16_t>(index + 1);  // code k = motions[k - 1]
        const Status sent = bus_.play_motion(static_cast<std::uint8_t>(index + 1));
        sample.status = sent;
        (sent == Status::kOk ? tally_.codes_sent : tally_.codes_failed)++;
      }
    }
    last_current_ = current;
    last_completed_ = player_->motions_completed();
  }

  // The streaming link's tick: the command counted, and every status_every ticks the servos'
  // status and the tilt read.
  void stream_status(ServoSample& sample) {
    (sample.status == Status::kOk ? tally_.commands_sent : tally_.commands_failed)++;
    if (o_.status_every <= 0 || tally_.ticks % static_cast<std::uint64_t>(o_.status_every) != 0) {
      return;
    }
    if (bus_.read_status(measured_) == Status::kOk) {
      sample.measured = &measured_;
      ++tally_.status_reads;
    }
    hal::Tilt tilt;
    if (tilt_sensor_.read(tilt) == Status::kOk) {
      telemetry_.imu(sample.utime, tilt);
      ++tally_.tilt_reads;
    }
  }

  const RobotOptions& o_;
  const CameraSource& camera_;
  RobotSetup& setup_;
  c3024::C3024Bus& bus_;
  c3024::C3024TiltSensor& tilt_sensor_;
  RobotTelemetry& telemetry_;
  const bool streaming_;
  const std::uint16_t move_ms_;
  gait::KeyframePlayer replay_player_;
  std::unique_ptr<marathon::MarathonLoop> loop_;
  const gait::KeyframePlayer* player_ = nullptr;
  Tally tally_;
  SteadyClock::time_point start_{};
  std::string end_ = "signal";
  const gait::Motion* last_current_ = nullptr;
  std::size_t last_completed_ = 0;
  std::int32_t frame_number_ = 0;
  JointArray<hal::ServoStatus> measured_{};
  bool images_done_ = false;
};

nlohmann::ordered_json summary(const RobotOptions& o, const RobotRun& run, double elapsed_s,
                               const std::string& device, const host::C3024Settings& settings,
                               const CameraSource& camera, const c3024::C3024Bus& bus,
                               const RobotTelemetry& telemetry) {
  const Tally& tally = run.tally();
  nlohmann::ordered_json motions = nlohmann::ordered_json::object();
  for (const auto& [name, count] : tally.motions) motions[name] = count;
  nlohmann::ordered_json j;
  j["mode"] = o.replay_motion.empty() ? "marathon" : "replay";
  j["end"] = run.end();
  j["elapsed_s"] = elapsed_s;
  j["ticks"] = tally.ticks;
  j["rate_hz"] = o.rate_hz;
  j["overruns"] = tally.overruns;
  j["max_tick_ms"] = tally.max_tick_ms;
  j["device"] = device;
  j["link"] = host::link_kind_name(settings.link.kind);
  j["camera"] = camera.name;
  if (!o.replay_motion.empty()) j["motion"] = o.replay_motion;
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
  return j;
}

}  // namespace

nlohmann::ordered_json run_robot(const RobotOptions& o) {
  check_options(o);
  // Ctrl-C (or SIGTERM) from here on ends the run at the next tick, with its summary.
  g_stop = 0;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  // Cheap checks and devices first, so a bad frame, device or path is reported before the
  // (slower) motion library and URDF load.
  CameraSource camera;
  if (o.replay_motion.empty()) open_camera(o, camera);
  check_outputs(o);
  hal::IioGyro gyro;
  if (!o.gyro_device.empty()) {
    const Status opened_gyro = gyro.open(o.gyro_device.c_str());
    if (opened_gyro != Status::kOk) {
      throw Error("--gyro: " + o.gyro_device +
                  ": no IIO gyro (in_anglvel_z_raw, in_anglvel_scale: " + to_string(opened_gyro) +
                  ", " + std::strerror(gyro.last_errno()) + ")");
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
  RobotSetup setup;
  load_setup(o, camera, setup);
  RobotTelemetry telemetry(o.lcm_url);
  c3024::C3024Bus bus(port, clock, settings.link);
  c3024::C3024TiltSensor tilt_sensor(bus);
  RobotRun run(o, camera, setup, bus, tilt_sensor, clock, telemetry,
               o.gyro_device.empty() ? nullptr : &gyro);
  run.stand_up(device, settings);
  run.run();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  run.power_down();
  const nlohmann::ordered_json j =
      summary(o, run, run.elapsed_s(), device, settings, camera, bus, telemetry);
  if (!o.summary_path.empty())
    host::write_file_atomically(o.summary_path, nlohmann::json(j).dump() + "\n");
  return j;
}

}  // namespace stride::robot
