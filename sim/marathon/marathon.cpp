#include "marathon/marathon.h"

#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "faults/fault_injector.h"
#include "marathon/auto_colors.h"
#include "marathon/top_view.h"
#include "render/render.h"
#include "robot/urdf_loader.h"
#include "stride/gait/energy.h"
#include "stride/hal/linux/monotonic_clock.h"
#include "stride/heading_t.hpp"
#include "stride/host/camera_config.h"
#include "stride/host/cli.h"
#include "stride/host/joint_map.h"
#include "stride/host/marathon_params.h"
#include "stride/host/marathon_setup.h"
#include "stride/host/marathon_telemetry.h"
#include "stride/host/motion_library.h"
#include "stride/host/robot_model_urdf.h"
#include "stride/host/telemetry.h"
#include "stride/imu_t.hpp"
#include "stride/marathon/marathon_loop.h"
#include "stride/servo_cmd_t.hpp"
#include "stride/truth_t.hpp"
#include "world/gyro_model.h"
#include "world/sim_hal.h"
#include "world/simulation.h"

namespace stride::sim {
namespace {

using host::Error;
constexpr float kControlPeriodS = 0.01f;                     // the gait player's rate (100 Hz)
constexpr double kLeaveTrackM = ProgressTracker::kOnTrackM;  // docs/method.md §9 / §11
constexpr double kPlayOutS = 6.0;   // longest wait for the last motion after the decision stops
constexpr double kWarningM = 0.30;  // the paper's yellow band, for the referee's marks
constexpr double kDegPerRad = 180.0 / math::kPiDouble;

double yaw_of(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d x = pose.linear().col(0);
  return std::atan2(x.y(), x.x());
}

std::int64_t utime(const Simulation& sim) { return std::llround(sim.time_s() * 1e6); }

// The camera's pose in the robot's ground frame (pelvis projection, pelvis yaw): what a team
// measures once when it calibrates the head camera on the standing robot, missing by `error`.
vision::CameraPose calibrate_camera(const Simulation& sim, int camera_frame,
                                    const CalibrationError& error) {
  const vision::CameraPose world = camera_pose(sim, camera_frame);
  const Eigen::Isometry3d pelvis = sim.body_pose(0);
  const float yaw = static_cast<float>(yaw_of(pelvis));
  const Eigen::Matrix3f to_robot = Eigen::AngleAxisf(-yaw, Eigen::Vector3f::UnitZ()).matrix();
  vision::CameraPose robot;
  Eigen::Vector3f offset = world.position_m;
  offset.x() -= static_cast<float>(pelvis.translation().x());
  offset.y() -= static_cast<float>(pelvis.translation().y());
  robot.position_m = to_robot * offset + error.offset_m.cast<float>();
  const Eigen::Matrix3f miss =
      (Eigen::AngleAxisf(static_cast<float>(error.pitch_rad), Eigen::Vector3f::UnitY()) *
       Eigen::AngleAxisf(static_cast<float>(error.roll_rad), Eigen::Vector3f::UnitX()))
          .matrix();
  robot.optical_to_ground = miss * to_robot * world.optical_to_ground;
  return robot;
}

// Bodies of the feet: the children of the ankle-roll joints.
std::array<int, 2> foot_bodies(const RobotModel& model) {
  std::array<int, 2> feet{-1, -1};
  for (const JointSpec& j : model.joints) {
    if (j.name == "r_ankle_roll") feet[0] = j.child;
    if (j.name == "l_ankle_roll") feet[1] = j.child;
  }
  return feet;
}

std::string default_url(const std::string& out_dir) {
  return "file://" + out_dir + "/telemetry.lcm?mode=w";
}

void make_directory(const std::string& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw Error(dir + ": cannot create (" + error.message() + ")");
}

// The robot's model, as the simulator and as the core's gait read it, with the joints the
// motion library drives and the camera's frame.
struct RobotFiles {
  RobotModel model;
  gait::RobotModel gait;
  std::array<int, kNumJoints> joint_map{};
  int camera_frame = -1;
};

RobotFiles load_robot(const std::string& path) {
  RobotFiles robot{load_urdf(path), host::load_robot_model_urdf(path)};
  robot.joint_map = map_joints(robot.model);
  robot.camera_frame = robot.model.find_frame("camera_link");
  if (robot.camera_frame < 0) throw Error(path + ": has no camera_link");
  return robot;
}

// The parameter file (or the core's defaults), then the tuning flags given over it.
marathon::MarathonParams marathon_params(const MarathonOptions& options) {
  marathon::MarathonParams params;
  if (!options.params.empty()) params = host::load_marathon_params(options.params);
  if (options.use_planner) params.plan.use_planner = *options.use_planner;
  if (options.look_ahead_s) params.loop.look_ahead_s = static_cast<float>(*options.look_ahead_s);
  if (options.settle_s) params.loop.settle_s = static_cast<float>(*options.settle_s);
  if (options.watch_period_s) {
    params.loop.watch_period_s = static_cast<float>(*options.watch_period_s);
  }
  if (options.tilt_gain) {
    params.loop.tilt_correction.gain_pitch = params.loop.tilt_correction.gain_roll =
        static_cast<float>(*options.tilt_gain);
  }
  host::check_marathon_params(params, options.params.empty() ? "the marathon's parameters"
                                                             : options.params + " and the flags");
  return params;
}

// The robot standing at the start in `pose`, settled on the floor.
void stand_at_start(Simulation& sim, const RobotFiles& robot, const Pose2& start,
                    const JointArray<float>& pose) {
  std::vector<double> q0(robot.model.joints.size(), 0.0);
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    if (robot.joint_map[i] < 0) continue;  // a joint the robot lacks
    q0[static_cast<std::size_t>(robot.joint_map[i])] = static_cast<double>(pose[i]);
  }
  sim.place(q0, start.x_m, start.y_m, start.heading_rad);
  sim.run(0.5);
}

// What the head camera sees at the start, for the video's camera pane before the first look (a
// camera of its own, so the run's frames and their noise stay as they are).
cv::Mat first_view(const Simulation& sim, const FloorRenderer& renderer,
                   const vision::CameraIntrinsics& intrinsics) {
  SimCamera camera(sim, renderer, intrinsics);
  std::vector<std::uint8_t> bytes(
      static_cast<std::size_t>(intrinsics.width_px * intrinsics.height_px * 3));
  hal::FrameBuffer frame{bytes.data(), bytes.size()};
  if (camera.grab(frame) != Status::kOk) throw Error("--video: the camera cannot render");
  return camera.last_image().clone();
}

// The walk from the start to the stop: each control period the referee judges the ground
// truth, the loop ticks, and the period's command, energy, tilt, truth and footprints are
// recorded.
class Walk {
 public:
  Walk(const MarathonOptions& options, const Track& track, const RobotFiles& robot, Simulation& sim,
       marathon::MarathonLoop& loop, const marathon::MarathonLoopConfig& loop_config,
       const decision::PerceptionWork& work, const SimCamera& camera, const SimGyro& gyro,
       host::Telemetry& telemetry, VideoRecorder& video, MarathonResult& result)
      : options_(options),
        track_(track),
        robot_(robot),
        sim_(sim),
        loop_(loop),
        loop_config_(loop_config),
        work_(work),
        camera_(camera),
        gyro_(gyro),
        telemetry_(telemetry),
        video_(video),
        result_(result),
        referee_(track),
        feet_(foot_bodies(robot.model)),
        weight_n_(9.81 * robot.model.total_mass_kg()) {}

  // Walks until the loop stops and its last motion is played out, a fall, or the time limit.
  void run() {
    wall_start_ = std::chrono::steady_clock::now();
    cpu_start_ = std::clock();
    t0_ = sim_.time_s();
    true_yaw0_ = gyro_.true_yaw_rad();
    bool ended = false;
    while (!ended && sim_.time_s() - t0_ < options_.max_seconds) {
      const double t = sim_.time_s() - t0_;
      telemetry_.set_event_utime(utime(sim_));
      const double deviation = judge(t);
      if (sim_.fallen()) {
        ++result_.falls;
        ended = true;
        break;
      }
      // One control period of the loop: when a motion nears its end, look, decide, plan and
      // queue the next; the player's targets go through the HAL's servo bus.
      marathon::LoopTick tick;
      loop_.tick(static_cast<float>(t), referee_.finished(), tick);
      publish_heading(tick);
      if (tick.looked) record_look(tick);
      // Stopped: the motion under way is played out (a few seconds at most) before the end.
      if (loop_.stopped() && stopped_at_ < 0.0) stopped_at_ = t;
      if (loop_.stopped() && (!loop_.player().busy() || t - stopped_at_ > kPlayOutS)) {
        result_.finished = loop_.state().mode == decision::Mode::kFinished;
        ended = true;
        break;
      }
      publish_command(tick);
      sim_.run(static_cast<double>(kControlPeriodS));
      telemetry_.set_event_utime(utime(sim_));
      measure_energy();
      publish_tilt_and_truth(deviation);
      record_footprints();
      if (video_.enabled()) video_.add({t, referee_.s_m(), deviation}, result_, last_view_);
      show_progress(t, deviation);
    }
    if (options_.progress) std::fputc('\n', stderr);
    if (!ended) {
      // A finish crossed inside the limit counts, though the limit cuts the last motion short.
      result_.finished = finish_time_ >= 0.0;
      result_.end_mode =
          result_.finished ? decision::to_string(decision::Mode::kFinished) : "time_limit";
    }
    summarize();
  }

 private:
  // The referee's view of this instant: progress, the finish, the deviation from the line
  // (the rule: distance to the closest point of the whole centre line) and its marks.
  double judge(double t) {
    const Eigen::Vector3d com = sim_.com();
    referee_.update(com.x(), com.y());
    const double deviation = track_.project(com.x(), com.y()).distance_m;
    if (finish_time_ < 0.0 && referee_.finished()) finish_time_ = t;
    result_.max_deviation_m = std::max(result_.max_deviation_m, deviation);
    if (deviation > kLeaveTrackM) result_.left_track = true;
    if (t >= next_sample_) {
      const PathSample sample{t, com.x(), com.y(), deviation, referee_.s_m()};
      result_.path.push_back(sample);
      if (deviation > kLeaveTrackM) {
        result_.violation_points.push_back(sample);
      } else if (deviation > kWarningM) {
        result_.warning_points.push_back(sample);
      }
      next_sample_ += 0.1;
    }
    return deviation;
  }

  void record_look(const marathon::LoopTick& tick) {
    host::publish_look(telemetry_, utime(sim_), frame_, loop_, loop_config_, work_, tick);
    if (tick.step.decision.warning) ++result_.warnings;
    if (!tick.seen.line.found) ++result_.lost_cycles;
    result_.gaps_crossed = static_cast<int>(loop_.state().gaps_crossed);
    result_.lines_refused = static_cast<int>(loop_.state().lines_refused);
    if (tick.step.planned) ++result_.planned_cycles;
    if (tick.queued) ++result_.motions;
    result_.end_mode = decision::to_string(tick.step.decision.mode);
    measure_gap_turn(tick);
    if (video_.enabled()) last_view_ = camera_.last_image().clone();
    ++frame_;
  }

  // The heading's error over a gap: from the first decision crossing it to the first one
  // with the line again, the integrated heading's turn against the true turn.
  void measure_gap_turn(const marathon::LoopTick& tick) {
    const bool crossing = tick.step.decision.mode == decision::Mode::kCrossGap;
    const double true_yaw = gyro_.true_yaw_rad();
    const double heading = static_cast<double>(tick.integrated_heading.heading_rad);
    if (crossing && !in_gap_) {
      in_gap_ = true;
      gap_marker_ = vision::to_string(loop_.state().marker);
      gap_true_yaw0_ = true_yaw;
      gap_heading0_ = heading;
    } else if (!crossing && in_gap_) {
      in_gap_ = false;
      if (tick.step.decision.mode != decision::Mode::kSearch) {
        const double turned = wrap_rad(true_yaw - gap_true_yaw0_);
        const double error = wrap_rad(heading - gap_heading0_ - turned);
        result_.gap_turns.push_back(
            {sim_.time_s() - t0_, gap_marker_, turned * kDegPerRad, error * kDegPerRad});
      }
    }
    result_.heading_error_deg = wrap_rad(heading - (true_yaw - true_yaw0_)) * kDegPerRad;
  }

  static double wrap_rad(double angle_rad) {
    return std::remainder(angle_rad, 2.0 * math::kPiDouble);
  }

  void publish_heading(const marathon::LoopTick& tick) {
    heading_t m{};
    m.utime = utime(sim_);
    m.yaw_rate_rad_s = tick.yaw_rate_rad_s;
    m.bias_rad_s = tick.gyro_bias_rad_s;
    m.heading_rad = tick.integrated_heading.heading_rad;
    m.valid = tick.integrated_heading.valid;
    m.status = static_cast<std::int8_t>(tick.gyro_status);
    telemetry_.publish(host::kChannelHeading, m);
  }

  void publish_command(const marathon::LoopTick& tick) {
    servo_cmd_t cmd{};
    cmd.utime = utime(sim_);
    for (std::size_t i = 0; i < kNumJoints; ++i) {
      cmd.target_rad[i] = tick.targets_rad[i];
      if (robot_.joint_map[i] < 0) continue;
      cmd.measured_rad[i] =
          static_cast<float>(sim_.joint_angle(static_cast<std::size_t>(robot_.joint_map[i])));
      cmd.responding[i] = true;
    }
    cmd.move_time_ms = static_cast<std::int16_t>(kControlPeriodS * 1000.0f);
    cmd.motion_code = -1;
    cmd.link = servo_cmd_t::LINK_SIM;
    telemetry_.publish(host::kChannelServoCmd, cmd);
  }

  void measure_energy() {
    JointArray<float> torque{}, velocity{};
    for (std::size_t i = 0; i < kNumJoints; ++i) {
      if (robot_.joint_map[i] < 0) continue;
      const auto j = static_cast<std::size_t>(robot_.joint_map[i]);
      torque[i] = static_cast<float>(sim_.joint_torque(j));
      velocity[i] = static_cast<float>(sim_.joint_velocity(j));
    }
    (void)meter_.add(torque, velocity);
  }

  void publish_tilt_and_truth(double deviation) {
    const TiltReading tilt_now = sim_.tilt();
    imu_t imu{};
    imu.utime = utime(sim_);
    imu.roll_rad = static_cast<float>(tilt_now.roll_rad);
    imu.pitch_rad = static_cast<float>(tilt_now.pitch_rad);
    telemetry_.publish(host::kChannelImu, imu);
    const Eigen::Isometry3d pelvis = sim_.body_pose(0);
    // Z-Y-X angles of the pelvis, each in its principal range (Eigen's eulerAngles may flip).
    const Eigen::Matrix3d r = pelvis.linear();
    truth_t truth{};
    truth.utime = imu.utime;
    truth.x_m = pelvis.translation().x();
    truth.y_m = pelvis.translation().y();
    truth.z_m = pelvis.translation().z();
    truth.yaw_rad = yaw_of(pelvis);
    truth.pitch_rad = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
    truth.roll_rad = std::atan2(r(2, 1), r(2, 2));
    truth.line_distance_m = static_cast<float>(deviation);
    truth.distance_along_m = static_cast<float>(referee_.s_m());
    truth.off_track = deviation > kLeaveTrackM;
    truth.fallen = sim_.fallen();
    telemetry_.publish(host::kChannelTruth, truth);
  }

  void record_footprints() {
    for (std::size_t f = 0; f < 2; ++f) {
      if (feet_[f] < 0) continue;
      // A touchdown takes 30 % of the weight; the foot is lifted again only below 5 %, so the
      // contact's flicker while it loads and unloads is not counted as steps.
      const double force_n = sim_.floor_force_n(static_cast<std::size_t>(feet_[f]));
      if (!foot_down_[f] && force_n > 0.3 * weight_n_) {
        const Eigen::Isometry3d foot = sim_.body_pose(static_cast<std::size_t>(feet_[f]));
        result_.footprints.push_back(
            {foot.translation().x(), foot.translation().y(), yaw_of(foot), f == 0});
        ++result_.steps;
        foot_down_[f] = true;
      } else if (foot_down_[f] && force_n < 0.05 * weight_n_) {
        foot_down_[f] = false;
      }
    }
  }

  // The progress line: simulated time, progress, deviation, mode, wall time and the wall time
  // left, estimated from the larger of the distance's and the time limit's fractions done.
  void show_progress(double t, double deviation) {
    if (!options_.progress || t < next_progress_) return;
    const double wall_s = wall_elapsed_s();
    const double done = std::max(referee_.s_m() / track_.finish_s_m(), t / options_.max_seconds);
    const double eta_s = done > 0.0 ? wall_s * (1.0 - std::min(done, 1.0)) / done : 0.0;
    std::fprintf(stderr,
                 "\rstride-sim marathon: t %6.1f s  along %6.2f / %.2f m  dev %.2f m  %-9s  "
                 "wall %5.0f s  eta %5.0f s",
                 t, referee_.s_m(), track_.finish_s_m(), deviation, result_.end_mode.c_str(),
                 wall_s, eta_s);
    next_progress_ += 1.0;
  }

  double wall_elapsed_s() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  }

  void summarize() {
    const double run_s = sim_.time_s() - t0_;
    result_.time_s = result_.finished && finish_time_ >= 0.0 ? finish_time_ : run_s;
    result_.distance_m = referee_.s_m();
    result_.finished = result_.finished && result_.falls == 0;
    gait::EnergyMeasures energy;
    if (meter_.result(kControlPeriodS, energy) == Status::kOk) {
      result_.energy = static_cast<double>(energy.e);
      result_.p_av_w = static_cast<double>(energy.p_av_w);
      result_.work_j = static_cast<double>(energy.p_av_w) * run_s;
    }
    result_.wall_s = wall_elapsed_s();
    result_.realtime_factor = result_.wall_s > 0.0 ? run_s / result_.wall_s : 0.0;
    result_.loop_cpu_s = static_cast<double>(std::clock() - cpu_start_) / CLOCKS_PER_SEC;
  }

  const MarathonOptions& options_;
  const Track& track_;
  const RobotFiles& robot_;
  Simulation& sim_;
  marathon::MarathonLoop& loop_;
  const marathon::MarathonLoopConfig& loop_config_;
  const decision::PerceptionWork& work_;
  const SimCamera& camera_;
  const SimGyro& gyro_;
  host::Telemetry& telemetry_;
  VideoRecorder& video_;
  MarathonResult& result_;
  ProgressTracker referee_;
  gait::EnergyMeter meter_;
  const std::array<int, 2> feet_;
  std::array<bool, 2> foot_down_{true, true};
  const double weight_n_;
  double t0_ = 0.0, next_progress_ = 0.0, next_sample_ = 0.0, finish_time_ = -1.0;
  double stopped_at_ = -1.0;
  std::chrono::steady_clock::time_point wall_start_;
  std::clock_t cpu_start_ = 0;
  int frame_ = 0;
  // The gap being crossed, for measure_gap_turn().
  double true_yaw0_ = 0.0, gap_true_yaw0_ = 0.0, gap_heading0_ = 0.0;
  bool in_gap_ = false;
  std::string gap_marker_;
  cv::Mat last_view_;
};

}  // namespace

MarathonResult run_marathon(const MarathonOptions& options) {
  if (!(options.max_seconds > 0.0 && options.max_seconds <= 36000.0)) {
    throw Error("--max-seconds: must be in (0, 36000]");
  }
  if (!(options.perception_ms >= 0.0 && options.perception_ms <= 2000.0)) {
    throw Error("--perception-ms: must be in [0, 2000]");
  }
  const FaultSpec fault_spec = parse_fault_spec(options.faults);
  MarathonResult result;
  const Track track = Track::load(options.track, options.strict, &result.track_warnings);
  RobotFiles robot = load_robot(options.robot);
  const host::MarathonLibrary lib = host::load_marathon_library(options.motions);
  host::check_library_robot(*lib.motions, options.motions, robot.gait, robot.model.name,
                            options.robot);
  const marathon::MarathonParams params = marathon_params(options);
  const decision::ControllerConfig controller =
      host::make_marathon_controller(lib, params, options.motions);
  result.measured_energies = lib.energies;
  const host::CameraConfig camera = host::load_camera_config(options.camera);
  const vision::CameraIntrinsics intrinsics =
      camera.scaled_to(options.camera_width_px, options.camera_height_px);
  // The lens the simulated camera has: the vision's model of it, unless --lens names another.
  const vision::CameraIntrinsics lens =
      options.lens.empty() ? intrinsics
                           : host::load_camera_config(options.lens)
                                 .scaled_to(options.camera_width_px, options.camera_height_px);

  // The world (randomised when asked; the controller knows only the nominal robot), the robot
  // standing at the start in the first pose of its forward motion.
  WorldConfig world = options.world;
  world.seed = options.seed;
  world.servo.command_period_s = options.command_period_s;
  load_robot_servos(robot.model, world.servo);
  RandomWorld drawn = draw_world(options.randomize, robot.model, world);
  if (options.calibration_error) {
    drawn.calibration = *options.calibration_error;
  } else if (options.randomize == 0) {
    drawn.calibration = draw_calibration_error(options.seed);
  }
  apply_world(drawn, robot.model, world);
  result.world = world_json(drawn, robot.model, world);
  result.perception_ms = options.perception_ms;
  Simulation sim(robot.model, world);
  const JointArray<float> pose0 = host::start_motion(lib, controller).keyframes[0].angle_rad;
  stand_at_start(sim, robot, track.start(), pose0);

  RenderOptions render_options;
  render_options.light_seed = options.light_seed;
  const FloorRenderer renderer(track, render_options);
  SimServoBus servos(sim);
  SimTiltSensor tilt_sensor(sim);
  SimGyro gyro(sim, GyroConfig{}, options.seed);
  SimCamera head_camera(sim, renderer, lens);
  const std::string colors = options.auto_colors
                                 ? calibrate_colors_on_the_spot(head_camera, options.colors,
                                                                options.out_dir, result.auto_colors)
                                 : options.colors;
  const auto vision_setup = host::make_marathon_vision(
      colors, intrinsics, calibrate_camera(sim, robot.camera_frame, drawn.calibration),
      !track.markers().empty(), params.perception, options.camera);
  marathon::MarathonLoopConfig loop_config = host::make_marathon_loop_config(
      lib, controller, *vision_setup, params.loop, kControlPeriodS, options.motions);
  loop_config.perception_delay_s = static_cast<float>(options.perception_ms * 1e-3);
  auto work = std::make_unique<decision::PerceptionWork>();
  std::vector<std::uint8_t> frame_bytes(
      static_cast<std::size_t>(intrinsics.width_px * intrinsics.height_px * 3));
  const hal::FrameBuffer frame_buffer{frame_bytes.data(), frame_bytes.size()};
  hal::MonotonicClock wall_clock;
  marathon::MarathonLoop loop(robot.gait, loop_config, head_camera, tilt_sensor, servos, wall_clock,
                              frame_buffer, *work, &gyro);
  if (loop.validate() != Status::kOk) {
    throw Error(options.motions + ": motions unusable by the marathon loop");
  }
  loop.reset(pose0);

  make_directory(options.out_dir);
  VideoRecorder video(options.video, track, intrinsics,
                      options.video.empty() ? cv::Mat() : first_view(sim, renderer, lens));
  host::Telemetry telemetry(
      options.lcm_url.empty() ? default_url(options.out_dir) : options.lcm_url,
      host::EventStamp::kCaller);
  const std::unique_ptr<FaultInjector> faults =
      attach_faults(fault_spec, options.seed, sim, robot.camera_frame, servos, tilt_sensor,
                    head_camera, telemetry);
  Walk(options, track, robot, sim, loop, loop_config, *work, head_camera, gyro, telemetry, video,
       result)
      .run();
  video.finish();
  if (faults) result.faults = faults->summary();
  host::write_file_atomically(options.out_dir + "/summary.json", summary_json(result) + "\n");
  write_png(options.out_dir + "/trajectory.png", draw_top_view(track, result));
  return result;
}

std::string summary_json(const MarathonResult& r) {
  nlohmann::ordered_json j;
  j["finished"] = r.finished;
  using host::round_to;  // each number to what it means: ms, mm, 0.01 deg
  j["time_s"] = round_to(r.time_s, 3);
  j["distance_m"] = round_to(r.distance_m, 3);
  j["max_deviation_m"] = round_to(r.max_deviation_m, 3);
  j["left_track"] = r.left_track;
  j["falls"] = r.falls;
  j["steps"] = r.steps;
  j["motions"] = r.motions;
  j["energy"] = round_to(r.energy, 4);
  j["wall_s"] = round_to(r.wall_s, 2);
  j["realtime_factor"] = round_to(r.realtime_factor, 2);
  j["p_av_w"] = round_to(r.p_av_w, 3);
  j["work_j"] = round_to(r.work_j, 2);
  j["warnings"] = r.warnings;
  j["lost_cycles"] = r.lost_cycles;
  j["gaps_crossed"] = r.gaps_crossed;
  j["lines_refused"] = r.lines_refused;
  j["planned_cycles"] = r.planned_cycles;
  j["end_mode"] = r.end_mode;
  j["cost"] = r.measured_energies ? "energy" : "duration";
  j["track_warnings"] = r.track_warnings;
  j["perception_ms"] = r.perception_ms;
  j["world"] = r.world;
  nlohmann::ordered_json gaps = nlohmann::ordered_json::array();
  for (const GapTurn& g : r.gap_turns) {
    gaps.push_back({{"t_s", round_to(g.t_s, 2)},
                    {"marker", g.marker},
                    {"turned_deg", round_to(g.turned_deg, 2)},
                    {"heading_error_deg", round_to(g.heading_error_deg, 2)}});
  }
  j["gyro"] = {{"part", "MPU-6050"},
               {"heading_error_deg", round_to(r.heading_error_deg, 2)},
               {"gap_turns", gaps}};
  if (!r.faults.is_null()) j["faults"] = r.faults;
  if (!r.auto_colors.is_null()) j["auto_colors"] = r.auto_colors;
  return nlohmann::json(j).dump();  // keys sorted, as every tool prints them (host::print_json)
}

}  // namespace stride::sim
