#include "marathon/marathon.h"

#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "stride/host/camera_config.h"
#include "stride/host/cli.h"
#include "marathon/top_view.h"
#include "stride/host/marathon_setup.h"
#include "stride/host/marathon_telemetry.h"
#include "stride/host/motion_library.h"
#include "render/render.h"
#include "robot/urdf_loader.h"
#include "stride/host/robot_model_urdf.h"
#include "stride/gait/energy.h"
#include "stride/hal/linux/monotonic_clock.h"
#include "stride/marathon/marathon_loop.h"
#include "stride/imu_t.hpp"
#include "stride/servo_cmd_t.hpp"
#include "stride/truth_t.hpp"
#include "stride/host/telemetry.h"
#include "world/sim_hal.h"
#include "world/simulation.h"

namespace stride::sim {
namespace {

using host::Error;
constexpr double kPi = 3.14159265358979323846;
constexpr float kControlPeriodS = 0.01f;                     // the gait player's rate (100 Hz)
constexpr double kLeaveTrackM = ProgressTracker::kOnTrackM;  // docs/method.md §9 / §11
constexpr double kPlayOutS = 6.0;   // longest wait for the last motion after the decision stops
constexpr double kWarningM = 0.30;  // the paper's yellow band, for the referee's marks

double yaw_of(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d x = pose.linear().col(0);
  return std::atan2(x.y(), x.x());
}

std::int64_t utime(const Simulation& sim) { return std::llround(sim.time_s() * 1e6); }

// The camera's pose in the robot's ground frame (pelvis projection, pelvis yaw): what a team
// measures once when it calibrates the head camera on the standing robot.
vision::CameraPose calibrate_camera(const Simulation& sim, int camera_frame) {
  const vision::CameraPose world = camera_pose(sim, camera_frame);
  const Eigen::Isometry3d pelvis = sim.body_pose(0);
  const float yaw = static_cast<float>(yaw_of(pelvis));
  const Eigen::Matrix3f to_robot = Eigen::AngleAxisf(-yaw, Eigen::Vector3f::UnitZ()).matrix();
  vision::CameraPose robot;
  Eigen::Vector3f offset = world.position_m;
  offset.x() -= static_cast<float>(pelvis.translation().x());
  offset.y() -= static_cast<float>(pelvis.translation().y());
  robot.position_m = to_robot * offset;
  robot.optical_to_ground = to_robot * world.optical_to_ground;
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

}  // namespace

MarathonResult run_marathon(const MarathonOptions& options) {
  if (!(options.max_seconds > 0.0 && options.max_seconds <= 36000.0)) {
    throw Error("--max-seconds: must be in (0, 36000]");
  }
  MarathonResult result;
  const Track track = Track::load(options.track, options.strict, &result.track_warnings);
  const RobotModel model = load_urdf(options.robot);
  const gait::RobotModel gait_model = host::load_robot_model_urdf(options.robot);
  const auto joint_map = map_joints(model);
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    if (joint_map[i] < 0) {
      throw Error(options.robot + ": has no joint '" + kJointNames[i] + "'");
    }
  }
  const int camera_frame = model.find_frame("camera_link");
  if (camera_frame < 0) throw Error(options.robot + ": has no camera_link");
  const host::MarathonLibrary lib = host::load_marathon_library(options.motions);
  const decision::ControllerConfig controller =
      host::make_marathon_controller(lib, options.use_planner, options.motions);
  result.measured_energies = lib.energies;
  const host::CameraConfig camera = host::load_camera_config(options.camera);
  const vision::CameraIntrinsics intrinsics =
      camera.scaled_to(options.camera_width_px, options.camera_height_px);

  // The world, the robot standing at the start in the first pose of its forward motion.
  WorldConfig world;
  world.seed = options.seed;
  world.servo.command_period_s = options.command_period_s;
  Simulation sim(model, world);
  const gait::Motion& forward =
      lib.motion(controller.intent_motion[static_cast<std::size_t>(decision::Intent::kForward)]);
  JointArray<float> pose0 = forward.keyframes[0].angle_rad;
  std::vector<double> q0(model.joints.size(), 0.0);
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    q0[static_cast<std::size_t>(joint_map[i])] = static_cast<double>(pose0[i]);
  }
  const Pose2& start = track.start();
  sim.place(q0, start.x_m, start.y_m, start.heading_rad);
  sim.run(0.5);  // settle on the floor before the start

  RenderOptions render_options;
  render_options.light_seed = options.light_seed;
  const FloorRenderer renderer(track, render_options);
  SimServoBus servos(sim);
  SimTiltSensor tilt_sensor(sim);
  SimCamera head_camera(sim, renderer, intrinsics);

  const auto vision_setup =
      host::make_marathon_vision(options.colors, intrinsics, calibrate_camera(sim, camera_frame),
                                 !track.markers().empty(), options.camera);
  marathon::MarathonLoopConfig loop_config = host::make_marathon_loop_config(
      lib, controller, *vision_setup, kControlPeriodS, options.motions);
  loop_config.settle_s = static_cast<float>(options.settle_s);
  loop_config.look_ahead_s = static_cast<float>(options.look_ahead_s);
  loop_config.watch_period_s = static_cast<float>(options.watch_period_s);
  loop_config.tilt_correction.gain_pitch = loop_config.tilt_correction.gain_roll =
      static_cast<float>(options.tilt_gain);
  auto work = std::make_unique<decision::PerceptionWork>();
  std::vector<std::uint8_t> frame_bytes(
      static_cast<std::size_t>(intrinsics.width_px * intrinsics.height_px * 3));
  const hal::FrameBuffer frame_buffer{frame_bytes.data(), frame_bytes.size()};
  hal::MonotonicClock wall_clock;
  marathon::MarathonLoop loop(gait_model, loop_config, head_camera, tilt_sensor, servos, wall_clock,
                         frame_buffer, *work);
  if (loop.validate() != Status::kOk) {
    throw Error(options.motions + ": motions unusable by the marathon loop");
  }
  loop.reset(pose0);

  make_directory(options.out_dir);
  host::Telemetry telemetry(options.lcm_url.empty() ? default_url(options.out_dir)
                                                    : options.lcm_url);
  VideoRecorder video(options.video, track, intrinsics);

  gait::EnergyMeter meter;
  ProgressTracker referee(track);
  const auto feet = foot_bodies(model);
  std::array<bool, 2> foot_down{true, true};
  const double weight_n = 9.81 * model.total_mass_kg();

  const auto wall_start = std::chrono::steady_clock::now();
  const double t0 = sim.time_s();
  int frame = 0;
  double next_progress = 0.0, next_sample = 0.0, finish_time = -1.0, stopped_at = -1.0;
  bool running = true;
  cv::Mat last_view;
  while (running && sim.time_s() - t0 < options.max_seconds) {
    const double t = sim.time_s() - t0;
    const Eigen::Vector3d com = sim.com();
    referee.update(com.x(), com.y());
    // The rule: distance to the closest point of the whole centre line.
    const double deviation = track.project(com.x(), com.y()).distance_m;
    if (finish_time < 0.0 && referee.finished()) finish_time = t;
    result.max_deviation_m = std::max(result.max_deviation_m, deviation);
    if (deviation > kLeaveTrackM && !result.left_track) {
      result.left_track = true;
    }
    if (t >= next_sample) {
      const PathSample sample{t, com.x(), com.y(), deviation};
      result.path.push_back(sample);
      if (deviation > kLeaveTrackM) {
        result.violation_points.push_back(sample);
      } else if (deviation > kWarningM) {
        result.warning_points.push_back(sample);
      }
      next_sample += 0.1;
    }
    if (sim.fallen()) {
      ++result.falls;
      break;
    }

    // One control period of the loop: when a motion nears its end, look, decide, plan and
    // queue the next; the player's targets go through the HAL's servo bus.
    marathon::LoopTick tick;
    loop.tick(static_cast<float>(t), referee.finished(), tick);
    if (tick.looked) {
      host::publish_look(telemetry, utime(sim), frame, loop, loop_config, *work, tick);
      if (tick.step.decision.warning) ++result.warnings;
      if (!tick.seen.line.found) ++result.lost_cycles;
      if (tick.step.planned) ++result.planned_cycles;
      if (tick.queued) ++result.steps;
      result.end_mode = decision::to_string(tick.step.decision.mode);
      if (video.enabled()) last_view = head_camera.last_image().clone();
      ++frame;
    }
    // Stopped: the motion under way is played out (a few seconds at most) before the end.
    if (loop.stopped() && stopped_at < 0.0) stopped_at = t;
    if (loop.stopped() && (!loop.player().busy() || t - stopped_at > kPlayOutS)) {
      result.finished = loop.state().mode == decision::Mode::kFinished;
      break;
    }
    servo_cmd_t cmd{};
    cmd.utime = utime(sim);
    for (std::size_t i = 0; i < kNumJoints; ++i) {
      cmd.target_rad[i] = tick.targets_rad[i];
      cmd.measured_rad[i] =
          static_cast<float>(sim.joint_angle(static_cast<std::size_t>(joint_map[i])));
      cmd.responding[i] = true;
    }
    cmd.move_time_ms = static_cast<std::int16_t>(kControlPeriodS * 1000.0f);
    cmd.motion_code = -1;
    cmd.link = servo_cmd_t::LINK_SIM;
    telemetry.publish(host::kChannelServoCmd, cmd);
    sim.run(static_cast<double>(kControlPeriodS));

    JointArray<float> torque{}, velocity{};
    for (std::size_t i = 0; i < kNumJoints; ++i) {
      const auto j = static_cast<std::size_t>(joint_map[i]);
      torque[i] = static_cast<float>(sim.joint_torque(j));
      velocity[i] = static_cast<float>(sim.joint_velocity(j));
    }
    (void)meter.add(torque, velocity);

    const TiltReading tilt_now = sim.tilt();
    imu_t imu{};
    imu.utime = utime(sim);
    imu.roll_rad = static_cast<float>(tilt_now.roll_rad);
    imu.pitch_rad = static_cast<float>(tilt_now.pitch_rad);
    telemetry.publish(host::kChannelImu, imu);
    const Eigen::Isometry3d pelvis = sim.body_pose(0);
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
    truth.distance_along_m = static_cast<float>(referee.s_m());
    truth.off_track = deviation > kLeaveTrackM;
    truth.fallen = sim.fallen();
    telemetry.publish(host::kChannelTruth, truth);

    for (std::size_t f = 0; f < 2; ++f) {
      if (feet[f] < 0) continue;
      const bool down = sim.floor_force_n(static_cast<std::size_t>(feet[f])) > 0.3 * weight_n;
      if (down && !foot_down[f]) {
        const Eigen::Isometry3d foot = sim.body_pose(static_cast<std::size_t>(feet[f]));
        result.footprints.push_back(
            {foot.translation().x(), foot.translation().y(), yaw_of(foot), f == 0});
      }
      foot_down[f] = down;
    }
    if (video.enabled()) video.add(sim.time_s() - t0, result, last_view);
    if (options.progress && t >= next_progress) {
      std::fprintf(stderr,
                   "\rstride-sim marathon: t %6.1f s  along %6.2f / %.2f m  dev %.2f m  %-9s", t,
                   referee.s_m(), track.finish_s_m(), deviation, result.end_mode.c_str());
      next_progress += 1.0;
    }
  }
  if (options.progress) std::fputc('\n', stderr);

  result.time_s = result.finished && finish_time >= 0.0 ? finish_time : sim.time_s() - t0;
  const double run_s = sim.time_s() - t0;
  result.distance_m = referee.s_m();
  result.finished = result.finished && result.falls == 0;
  gait::EnergyMeasures energy;
  if (meter.result(kControlPeriodS, energy) == Status::kOk) {
    result.energy = static_cast<double>(energy.e);
    result.p_av_w = static_cast<double>(energy.p_av_w);
    result.work_j = static_cast<double>(energy.p_av_w) * run_s;
  }
  result.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.realtime_factor = result.wall_s > 0.0 ? run_s / result.wall_s : 0.0;
  host::write_file_atomically(options.out_dir + "/summary.json", summary_json(result) + "\n");
  write_png(options.out_dir + "/trajectory.png", draw_top_view(track, result));
  return result;
}

std::string summary_json(const MarathonResult& r) {
  nlohmann::ordered_json j;
  j["finished"] = r.finished;
  j["time_s"] = r.time_s;
  j["distance_m"] = r.distance_m;
  j["max_deviation_m"] = r.max_deviation_m;
  j["left_track"] = r.left_track;
  j["falls"] = r.falls;
  j["steps"] = r.steps;
  j["energy"] = r.energy;
  j["wall_s"] = r.wall_s;
  j["realtime_factor"] = r.realtime_factor;
  j["p_av_w"] = r.p_av_w;
  j["work_j"] = r.work_j;
  j["warnings"] = r.warnings;
  j["lost_cycles"] = r.lost_cycles;
  j["planned_cycles"] = r.planned_cycles;
  j["end_mode"] = r.end_mode;
  j["cost"] = r.measured_energies ? "energy" : "duration";
  j["track_warnings"] = r.track_warnings;
  return j.dump();
}

}  // namespace stride::sim
