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

#include "camera_config.h"
#include "cli.h"
#include "color_config.h"
#include "marathon/top_view.h"
#include "motion_library.h"
#include "render/render.h"
#include "robot/urdf_loader.h"
#include "robot_model_urdf.h"
#include "stride/decision/line_perception.h"
#include "stride/decision/marathon_controller.h"
#include "stride/decision_t.hpp"
#include "stride/gait/energy.h"
#include "stride/gait/keyframe_player.h"
#include "stride/imu_t.hpp"
#include "stride/plan_t.hpp"
#include "stride/servo_cmd_t.hpp"
#include "stride/truth_t.hpp"
#include "stride/vision_t.hpp"
#include "telemetry.h"
#include "world/sim_hal.h"
#include "world/simulation.h"

namespace stride::sim {
namespace {

using host::UsageError;
constexpr double kPi = 3.14159265358979323846;
constexpr float kControlPeriodS = 0.01f;                     // the gait player's rate (100 Hz)
constexpr double kLeaveTrackM = ProgressTracker::kOnTrackM;  // method.md §9 / §11
constexpr double kWarningM = 0.30;  // the paper's yellow band, for the referee's marks

// The intent each library motion name carries out (decision::Intent order).
struct IntentName {
  decision::Intent intent;
  const char* motion;
};
constexpr IntentName kIntentNames[] = {
    {decision::Intent::kForward, "forward"},        {decision::Intent::kTurnLeft, "turn_left"},
    {decision::Intent::kTurnRight, "turn_right"},   {decision::Intent::kSideLeft, "left"},
    {decision::Intent::kSideRight, "right"},        {decision::Intent::kCurveLeft, "curve_left"},
    {decision::Intent::kCurveRight, "curve_right"},
};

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

// The motions the marathon may play, as the planner's table. A motion whose energy has been
// measured by `stride-sim motion --update` has been walked in the simulator (it refuses to
// record a motion that fell): only those are played. A library with none measured is played
// whole, durations standing in for the energies, so the planner picks the quickest sequence.
struct Library {
  std::unique_ptr<gait::MotionLibrary> motions;
  std::vector<planner::BasicMotion> table;
  std::vector<std::size_t> library_index;  // table entry -> index in `motions`
  bool energies = false;                   // the table's costs are measured energies
  const gait::Motion& motion(std::int16_t entry) const {
    return motions->motions[library_index[static_cast<std::size_t>(entry)]];
  }
};

Library load_library(const std::string& path) {
  Library lib;
  lib.motions = host::load_motion_library(path);
  for (std::size_t k = 0; k < lib.motions->count; ++k) {
    lib.energies = lib.energies || lib.motions->motions[k].has_energy;
  }
  for (std::size_t k = 0; k < lib.motions->count; ++k) {
    const gait::Motion& m = lib.motions->motions[k];
    if (lib.energies && !m.has_energy) continue;
    lib.table.push_back({m.displacement.dx_m, m.displacement.dy_m, m.displacement.dtheta_rad,
                         m.duration_s, lib.energies ? m.energy : m.duration_s});
    lib.library_index.push_back(k);
  }
  return lib;
}

decision::ControllerConfig make_controller(const Library& lib, bool use_planner,
                                           const std::string& path) {
  decision::ControllerConfig config;
  config.intent_motion.fill(decision::kNoMotion);
  for (const IntentName& in : kIntentNames) {
    for (std::size_t entry = 0; entry < lib.table.size(); ++entry) {
      if (gait::name_equals(lib.motion(static_cast<std::int16_t>(entry)).name, in.motion)) {
        config.intent_motion[static_cast<std::size_t>(in.intent)] =
            static_cast<std::int16_t>(entry);
      }
    }
  }
  // Without curve steps the turns stand in for them.
  auto& slot = config.intent_motion;
  const auto at = [](decision::Intent i) { return static_cast<std::size_t>(i); };
  if (slot[at(decision::Intent::kCurveLeft)] == decision::kNoMotion) {
    slot[at(decision::Intent::kCurveLeft)] = slot[at(decision::Intent::kTurnLeft)];
  }
  if (slot[at(decision::Intent::kCurveRight)] == decision::kNoMotion) {
    slot[at(decision::Intent::kCurveRight)] = slot[at(decision::Intent::kTurnRight)];
  }
  const std::int16_t fwd = slot[at(decision::Intent::kForward)];
  if (fwd == decision::kNoMotion) {
    throw UsageError(path + ": has no (measured) 'forward' motion");
  }
  const std::int16_t turn = slot[at(decision::Intent::kTurnLeft)];
  config.decision.forward_step_m = std::max(0.01f, lib.table[static_cast<std::size_t>(fwd)].dx_m);
  if (turn != decision::kNoMotion) {
    const float dtheta = std::fabs(lib.table[static_cast<std::size_t>(turn)].dtheta_rad);
    if (dtheta > 0.01f) {
      config.decision.gap_turn_cycles =
          static_cast<std::uint16_t>(std::lround(0.5 * kPi / static_cast<double>(dtheta)));
      // A lost line is searched for over at most ~75 deg of turning: more, and the robot could
      // find the line again facing back the way it came.
      config.decision.search_cycles_max = static_cast<std::uint16_t>(
          std::max(1L, std::lround(75.0 * kPi / 180.0 / static_cast<double>(dtheta))));
    }
  }
  config.use_planner = use_planner;
  config.plan.horizon = 3;
  // Aim about one long motion ahead along the line.
  config.decision.lookahead_m = std::max(0.2f, lib.table[static_cast<std::size_t>(fwd)].dx_m);
  config.plan.pos_tol_m = 0.05f;
  config.plan.angle_tol_rad = static_cast<float>(12.0 * kPi / 180.0);
  return config;
}

std::int8_t lcm_action(decision::Intent intent, decision::Mode mode) {
  if (mode == decision::Mode::kSearch) return decision_t::ACTION_SEARCH;
  switch (intent) {
    case decision::Intent::kForward: return decision_t::ACTION_FORWARD;
    case decision::Intent::kTurnLeft: return decision_t::ACTION_TURN_LEFT;
    case decision::Intent::kTurnRight: return decision_t::ACTION_TURN_RIGHT;
    case decision::Intent::kSideLeft: return decision_t::ACTION_SIDE_LEFT;
    case decision::Intent::kSideRight: return decision_t::ACTION_SIDE_RIGHT;
    case decision::Intent::kCurveLeft: return decision_t::ACTION_CURVE_LEFT;
    case decision::Intent::kCurveRight: return decision_t::ACTION_CURVE_RIGHT;
    case decision::Intent::kStop: return decision_t::ACTION_STOP;
  }
  return decision_t::ACTION_STOP;
}

vision_t vision_message(const Simulation& sim, int frame, double process_ms,
                        const decision::Perception& p, const vision::BlobList& blobs) {
  vision_t m{};
  m.utime = utime(sim);
  m.frame_number = frame;
  m.process_time_ms = static_cast<float>(process_ms);
  m.line_found = p.line.found;
  m.line_offset_m = p.line.offset_m;
  m.line_angle_rad = p.line.heading_rad;
  m.curve_angle_rad = p.line.curve_rad;
  m.finish_seen = false;
  m.blob_count = static_cast<std::int16_t>(blobs.count);
  const std::size_t used = std::min<std::size_t>(blobs.count, 8);
  m.blob_used = static_cast<std::int16_t>(used);
  for (std::size_t k = 0; k < used; ++k) {
    const vision::Blob& b = blobs.blobs[k];
    m.blob_color[k] = static_cast<std::int8_t>(b.color);
    m.blob_n_high_px[k] = static_cast<std::int32_t>(b.n_high);
    m.blob_n_low_px[k] = static_cast<std::int32_t>(b.n_low);
    m.blob_lambda[k] = b.lambda;
    m.blob_accepted[k] = b.accepted;
    const std::int16_t box[4] = {static_cast<std::int16_t>(b.x0), static_cast<std::int16_t>(b.y0),
                                 static_cast<std::int16_t>(b.x1), static_cast<std::int16_t>(b.y1)};
    for (int c = 0; c < 4; ++c) m.blob_box_px[k][c] = box[c];
    m.blob_centroid_px[k][0] = b.cx_px;
    m.blob_centroid_px[k][1] = b.cy_px;
    m.blob_orientation_rad[k] = b.orientation_rad;
  }
  return m;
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
  if (error) throw UsageError(dir + ": cannot create (" + error.message() + ")");
}

}  // namespace

MarathonResult run_marathon(const MarathonOptions& options) {
  if (!(options.max_seconds > 0.0 && options.max_seconds <= 36000.0)) {
    throw UsageError("--max-seconds: must be in (0, 36000]");
  }
  MarathonResult result;
  const Track track = Track::load(options.track, options.strict, &result.track_warnings);
  const RobotModel model = load_urdf(options.robot);
  const gait::RobotModel gait_model = host::load_robot_model_urdf(options.robot);
  const auto joint_map = map_joints(model);
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    if (joint_map[i] < 0) {
      throw UsageError(options.robot + ": has no joint '" + kJointNames[i] + "'");
    }
  }
  const int camera_frame = model.find_frame("camera_link");
  if (camera_frame < 0) throw UsageError(options.robot + ": has no camera_link");
  const Library lib = load_library(options.motions);
  const decision::ControllerConfig controller =
      make_controller(lib, options.use_planner, options.motions);
  const planner::MotionTable table{lib.table.data(), lib.table.size()};
  result.measured_energies = lib.energies;
  if (decision::validate(controller, table) != Status::kOk) {
    throw UsageError(options.motions + ": motions unusable by the marathon controller");
  }
  const host::ColorConfigFile colors = host::load_color_config(options.colors);
  const std::size_t line_color = colors.index_of("line", "--colors");
  auto color_table = std::make_unique<vision::ColorTable>();
  if (vision::build_color_table(colors.config, *color_table) != Status::kOk) {
    throw UsageError(options.colors + ": colour configuration rejected by the core");
  }
  const host::CameraConfig camera = host::load_camera_config(options.camera);
  const vision::CameraIntrinsics intrinsics =
      camera.scaled_to(options.camera_width_px, options.camera_height_px);

  // The world, the robot standing at the start in the first pose of its forward motion.
  WorldConfig world;
  world.seed = options.seed;
  world.servo.command_period_s = options.command_period_s;
  Simulation sim(model, world);
  const gait::Motion& forward = lib.motion(controller.intent_motion[0]);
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

  decision::PerceptionConfig perception;
  perception.table = color_table.get();
  perception.colors = &colors.config;
  perception.line_color = static_cast<std::uint8_t>(line_color);
  perception.intrinsics = intrinsics;
  perception.camera = calibrate_camera(sim, camera_frame);
  perception.detect_markers = !track.markers().empty();
  if (perception.detect_markers) {
    perception.marker.dark_color =
        static_cast<std::uint8_t>(colors.index_of("marker_dark", "--colors"));
    perception.marker.light_color =
        static_cast<std::uint8_t>(colors.index_of("marker_light", "--colors"));
  }
  if (decision::validate(perception) != Status::kOk) {
    throw UsageError(options.camera + ": camera model unusable for the line perception");
  }
  auto work = std::make_unique<decision::PerceptionWork>();
  std::vector<std::uint8_t> frame_bytes(
      static_cast<std::size_t>(intrinsics.width_px * intrinsics.height_px * 3));

  make_directory(options.out_dir);
  host::Telemetry telemetry(options.lcm_url.empty() ? default_url(options.out_dir)
                                                    : options.lcm_url);
  VideoRecorder video(options.video, track, intrinsics);

  gait::PlayerParams player_params;
  player_params.control_period_s = kControlPeriodS;
  gait::KeyframePlayer player(gait_model, player_params);
  player.reset(pose0);
  gait::EnergyMeter meter;
  gait::TiltCorrection tilt_correction;
  tilt_correction.gain_pitch = tilt_correction.gain_roll = static_cast<float>(options.tilt_gain);
  ProgressTracker referee(track);
  decision::MarathonState state;
  const auto feet = foot_bodies(model);
  std::array<bool, 2> foot_down{true, true};
  const double weight_n = 9.81 * model.total_mass_kg();

  const auto wall_start = std::chrono::steady_clock::now();
  const double t0 = sim.time_s();
  int frame = 0;
  double next_progress = 0.0, next_sample = 0.0, finish_time = -1.0;
  double idle_since = -1.0;  // when the player last ran out of motion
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

    // A decision when the last motion has been played out: look, decide, plan, play.
    if (!player.busy() && idle_since < 0.0) idle_since = t;
    if (!player.busy() && t - idle_since >= options.settle_s - 1e-9) {
      idle_since = -1.0;
      const bool finish = referee.finished();
      hal::FrameBuffer fb{frame_bytes.data(), frame_bytes.size()};
      hal::Tilt tilt;
      decision::Perception seen;
      const auto vision_start = std::chrono::steady_clock::now();
      if (head_camera.grab(fb) == Status::kOk) {
        const vision::ImageView view{fb.data, fb.width, fb.height, fb.width * 3,
                                     vision::PixelFormat::kRgb24};
        if (decision::perceive_line(perception, view, *work, seen) != Status::kOk) {
          seen = decision::Perception{};
        }
      }
      const double vision_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - vision_start)
              .count();
      if (tilt_sensor.read(tilt) != Status::kOk) tilt = hal::Tilt{};
      decision::ControllerStep step;
      const decision::TiltCue tilt_cue{tilt.roll_rad, tilt.pitch_rad};
      (void)decision::control_step(controller, table, state, seen.line, seen.marker, tilt_cue,
                                   finish, step);
      telemetry.publish(host::kChannelVision,
                        vision_message(sim, frame, vision_ms, seen, work->vision.blobs));
      decision_t dm{};
      dm.utime = utime(sim);
      dm.cycle = static_cast<std::int32_t>(state.cycles);
      dm.action = lcm_action(step.decision.intent, step.decision.mode);
      dm.line_offset_m = seen.line.offset_m;
      dm.curve_angle_rad = seen.line.curve_rad;
      dm.correction_threshold_m = controller.decision.correction_offset_m;
      dm.warning = step.decision.warning;
      dm.off_track = step.decision.violation;
      dm.finished = step.decision.mode == decision::Mode::kFinished;
      dm.line_lost = !seen.line.found;
      telemetry.publish(host::kChannelDecision, dm);
      if (step.planned) {
        plan_t pm{};
        pm.utime = dm.utime;
        pm.cycle = dm.cycle;
        pm.planner = plan_t::PLANNER_EXACT;
        pm.goal_x_m = step.decision.goal_x_m;
        pm.goal_y_m = step.decision.goal_y_m;
        pm.goal_theta_rad = step.decision.goal_theta_rad;
        pm.length = static_cast<std::int8_t>(step.plan.count);
        for (std::size_t k = 0; k < step.plan.count && k < 8; ++k) {
          pm.motion_id[k] = static_cast<std::int8_t>(step.plan.motion[k]);
          pm.motion_energy[k] = lib.table[step.plan.motion[k]].energy;
        }
        pm.total_energy = step.plan.energy;
        pm.reaches_goal = step.plan.reached;
        pm.end_x_m = step.plan.end_pose.x_m;
        pm.end_y_m = step.plan.end_pose.y_m;
        pm.end_theta_rad = step.plan.end_pose.theta_rad;
        telemetry.publish(host::kChannelPlan, pm);
        ++result.planned_cycles;
      }
      if (step.decision.warning) ++result.warnings;
      if (!seen.line.found) ++result.lost_cycles;
      result.end_mode = decision::to_string(step.decision.mode);
      if (video.enabled()) last_view = head_camera.last_image().clone();
      ++frame;
      if (step.motion == decision::kNoMotion) {
        result.finished = step.decision.mode == decision::Mode::kFinished;
        break;
      }
      if (player.enqueue(lib.motion(step.motion)) != Status::kOk) {
        throw UsageError(options.motions + ": a motion was refused by the keyframe player");
      }
      ++result.steps;
    }

    // One control period: the gait player's targets through the HAL's servo bus.
    JointArray<float> targets{};
    player.tick(targets);
    hal::Tilt balance;
    if (options.tilt_gain != 0.0 && tilt_sensor.read(balance) == Status::kOk) {
      std::size_t limited = 0;
      (void)gait::apply_tilt_correction(gait_model, tilt_correction, balance.pitch_rad,
                                        balance.roll_rad, targets, limited);
    }
    (void)servos.set_targets(targets, static_cast<std::uint16_t>(kControlPeriodS * 1000.0f));
    servo_cmd_t cmd{};
    cmd.utime = utime(sim);
    for (std::size_t i = 0; i < kNumJoints; ++i) {
      cmd.target_rad[i] = targets[i];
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
