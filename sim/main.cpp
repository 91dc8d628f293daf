// stride-sim: the simulator's command line (docs/tools.md "stride-sim").
//   stand   [--seconds N] [--robot URDF]
//   motion  --name NAME [--repeat N] [--rest S] [--robot URDF] [--update] [--library LIB]
//   render  --track NAME|FILE --pose X,Y,HEADING_DEG --out IMG.png [--light-seed K]
//   marathon [--track NAME|FILE] [--laps N] [--light-seed K] [--seed K] [--max-seconds N]
//            [--out DIR] [--lcm-url URL] [--robot URDF] [--video FILE]
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "stride/host/cli.h"
#include "marathon/marathon.h"
#include "stride/host/motion_library.h"
#include "render/render.h"
#include "stride/host/robot_model_urdf.h"
#include "stride/gait/energy.h"
#include "stride/gait/keyframe_player.h"
#include "track/track.h"
#include "world/sim_hal.h"
#include "world/simulation.h"

namespace {

using stride::host::Error;
using namespace stride::sim;

constexpr double kPi = 3.14159265358979323846;
const char* const kDefaultRobot = STRIDE_DATA_DIR "/robots/hit2.urdf";
const char* const kDefaultLibrary = STRIDE_DATA_DIR "/motions/hit2.yaml";

double wall_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool ends_with(const std::string& s, const char* suffix) {
  const std::string x(suffix);
  return s.size() >= x.size() && s.compare(s.size() - x.size(), x.size(), x) == 0;
}

// The standing pose: knees slightly bent (off their stops), head pitched 35 deg down so the
// camera sees the floor 0.3-1.5 m ahead. Joints are found by name suffix, so other robots'
// URDFs with the usual names get the same; any other joint stays at 0.
std::vector<double> stand_pose(const RobotModel& model,
                               double neck_pitch_rad = 35.0 * kPi / 180.0) {
  std::vector<double> q(model.joints.size(), 0.0);
  for (std::size_t j = 0; j < q.size(); ++j) {
    const std::string& n = model.joints[j].name;
    double v = 0.0;
    if (ends_with(n, "hip_pitch")) v = -0.15;
    if (ends_with(n, "knee")) v = 0.30;
    if (ends_with(n, "ankle_pitch")) v = -0.15;
    if (n == "neck_pitch") v = neck_pitch_rad;
    const JointSpec& s = model.joints[j];
    q[j] = s.limited ? std::clamp(v, s.lower_rad, s.upper_rad) : v;
  }
  return q;
}

Eigen::Vector3d planar_pose(const Simulation& sim) {
  const Eigen::Isometry3d p = sim.body_pose(0);
  const Eigen::Vector3d x = p.linear().col(0);
  return {p.translation().x(), p.translation().y(), std::atan2(x.y(), x.x())};
}

int cmd_stand(double seconds, const std::string& robot) {
  if (!(seconds > 0.0) || seconds > 36000.0) throw Error("--seconds: must be in (0, 36000]");
  const RobotModel model = load_urdf(robot);
  Simulation sim(model);
  sim.place(stand_pose(model));
  const Eigen::Vector3d c0 = sim.com();
  double min_z = c0.z(), drift = 0.0;
  bool fell = false;
  const double t0 = wall_now();
  const auto steps = static_cast<long>(std::llround(seconds / sim.config().step_s));
  for (long i = 0; i < steps; ++i) {
    sim.step();
    const Eigen::Vector3d c = sim.com();
    min_z = std::min(min_z, c.z());
    drift = std::max(drift, std::hypot(c.x() - c0.x(), c.y() - c0.y()));
    if (sim.fallen()) fell = true;
  }
  const double wall = wall_now() - t0;
  stride::host::print_json({{"fell", fell},
                            {"com_drift_m", drift},
                            {"min_com_height_m", min_z},
                            {"seconds", sim.time_s()},
                            {"start_com_height_m", c0.z()},
                            {"max_torque_ratio", sim.max_torque_ratio()},
                            {"wall_s", wall},
                            {"realtime_factor", sim.time_s() / std::max(wall, 1e-9)},
                            {"robot", robot}});
  return 0;
}

int cmd_motion(const std::string& name, int repeat, double rest_s, const std::string& robot,
               bool update, const std::string& library_path, const std::string& trace_path) {
  if (repeat < 1 || repeat > 10000) throw Error("--repeat: must be in 1..10000");
  auto library = stride::host::load_motion_library(library_path);
  const stride::gait::Motion* motion = stride::gait::find_motion(*library, name.c_str());
  if (motion == nullptr) {
    std::string names;
    for (std::size_t i = 0; i < library->count; ++i) {
      names += (i ? ", " : "") + std::string(library->motions[i].name.data());
    }
    throw Error("--name: no motion '" + name + "' in " + library_path + " (has " + names +
                     ")");
  }
  const RobotModel model = load_urdf(robot);
  const auto map = map_joints(model);
  for (std::size_t i = 0; i < stride::kNumJoints; ++i) {
    if (map[i] < 0) {
      throw Error(robot + ": has no joint '" + std::string(stride::kJointNames[i]) +
                       "' that the motion library drives");
    }
  }
  Simulation sim(model);
  // The core's keyframe player (docs/method.md §6) and energy meter (§7), as on the robot.
  const stride::gait::RobotModel gait_model = stride::host::load_robot_model_urdf(robot);
  stride::gait::PlayerParams params;
  params.control_period_s = static_cast<float>(sim.config().servo.command_period_s);
  stride::gait::KeyframePlayer player(gait_model, params);
  std::vector<double> q0 = stand_pose(model);
  stride::JointArray<float> targets{};
  for (std::size_t i = 0; i < stride::kNumJoints; ++i) {
    targets[i] = motion->keyframes[0].angle_rad[i];
    q0[static_cast<std::size_t>(map[i])] = static_cast<double>(targets[i]);
  }
  sim.place(q0);
  sim.run(0.5);  // settle on the floor
  player.reset(targets);
  const double period = sim.config().servo.command_period_s;
  const auto steps_per_tick = static_cast<int>(std::llround(period / sim.config().step_s));
  const double duration = static_cast<double>(motion->duration_s);
  std::vector<double> target(model.joints.size());
  for (std::size_t j = 0; j < target.size(); ++j) target[j] = sim.joint_setpoint(j);
  double sum_dx = 0, sum_dy = 0, sum_dth = 0, sum_e = 0, sum_pav = 0, sum_dav = 0, sum_pl = 0;
  double sum_time = 0;
  int done = 0;
  bool fell = false;
  if (player.play_now(*motion) != stride::Status::kOk) {
    throw Error(library_path + ": motion '" + name + "' is not playable");
  }
  Eigen::Vector3d start = planar_pose(sim);
  double t_start = sim.time_s();
  stride::gait::EnergyMeter meter;
  stride::JointArray<float> torque{}, velocity{};
  std::ostringstream trace;
  trace << "t_s,roll_deg,pitch_deg,com_x_m,com_y_m,com_z_m,l_foot_n,r_foot_n\n";
  const auto l_foot = model.find_body("l_foot"), r_foot = model.find_body("r_foot");
  // With a rest, each repetition is measured from its start to the rest's end (as the marathon
  // loop stands settle_s before its next look): the robot may still turn or slide meanwhile.
  bool resting = false;
  double rest_until_s = 0.0;
  while (done < repeat && !fell) {
    if (rest_s <= 0.0 && done + 1 < repeat) (void)player.enqueue(*motion);  // one may wait
    player.tick(targets);
    for (std::size_t i = 0; i < stride::kNumJoints; ++i) {
      target[static_cast<std::size_t>(map[i])] = static_cast<double>(targets[i]);
    }
    sim.command(target, period);
    for (int k = 0; k < steps_per_tick && !fell; ++k) {
      sim.step();
      for (std::size_t i = 0; i < stride::kNumJoints; ++i) {
        const auto j = static_cast<std::size_t>(map[i]);
        torque[i] = static_cast<float>(sim.joint_torque(j));
        velocity[i] = static_cast<float>(sim.joint_velocity(j));
      }
      if (!resting) (void)meter.add(torque, velocity);  // the motion's energy, not the rest's
      fell = sim.fallen();
      if (!trace_path.empty() && sim.steps() % 10 == 0) {
        const TiltReading tilt = sim.true_tilt();
        const Eigen::Vector3d c = sim.com();
        trace << sim.time_s() - 0.5 << ',' << tilt.roll_rad * 180.0 / kPi << ','
              << tilt.pitch_rad * 180.0 / kPi << ',' << c.x() << ',' << c.y() << ',' << c.z() << ','
              << (l_foot >= 0 ? sim.floor_force_n(static_cast<std::size_t>(l_foot)) : 0.0) << ','
              << (r_foot >= 0 ? sim.floor_force_n(static_cast<std::size_t>(r_foot)) : 0.0) << '\n';
      }
    }
    if (fell) break;
    if (sim.time_s() > 0.5 + 3.0 * (duration + rest_s) * repeat + 10.0) break;  // never ends
    if (player.motions_completed() > static_cast<std::size_t>(done) && rest_s > 0.0 && !resting) {
      resting = true;
      rest_until_s = sim.time_s() + rest_s;
      sum_time += sim.time_s() - t_start;
    }
    if (resting && sim.time_s() < rest_until_s - 1e-9) continue;
    if (player.motions_completed() > static_cast<std::size_t>(done)) {
      if (resting && done + 1 < repeat) (void)player.play_now(*motion);
      resting = false;
      const Eigen::Vector3d end = planar_pose(sim);
      const double c = std::cos(start.z()), s = std::sin(start.z());
      const double ex = end.x() - start.x(), ey = end.y() - start.y();
      sum_dx += c * ex + s * ey;
      sum_dy += -s * ex + c * ey;
      sum_dth += std::remainder(end.z() - start.z(), 2.0 * kPi);
      stride::gait::EnergyMeasures m;
      if (meter.result(static_cast<float>(sim.config().step_s), m) == stride::Status::kOk) {
        sum_pav += static_cast<double>(m.p_av_w);
        sum_dav += static_cast<double>(m.d_av_w);
        sum_pl += static_cast<double>(m.p_l_nm2);
        sum_e += static_cast<double>(m.e);
      }
      if (rest_s <= 0.0) sum_time += sim.time_s() - t_start;
      meter.reset();
      start = end;
      t_start = sim.time_s();
      ++done;
    }
  }
  if (!trace_path.empty()) stride::host::write_file_atomically(trace_path, trace.str());
  const double n = std::max(done, 1);
  const double e = sum_e / n;
  bool updated = false;
  if (update && !fell && done > 0) {
    std::size_t index = 0;
    if (stride::gait::find_motion_index(*library, name.c_str(), index) == stride::Status::kOk) {
      stride::gait::Motion& measured = library->motions[index];
      measured.has_energy = true;
      measured.energy = static_cast<float>(e);
      measured.has_measured = true;
      measured.measured = {static_cast<float>(sum_dx / n), static_cast<float>(sum_dy / n),
                           static_cast<float>(sum_dth / n)};
      stride::host::save_motion_library(library_path, *library);
      updated = true;
    }
  }
  stride::host::print_json(
      {{"name", name},
       {"repeat", repeat},
       {"completed", done},
       {"dx", sum_dx / n},
       {"dy", sum_dy / n},
       {"dtheta_deg", sum_dth / n * 180.0 / kPi},
       {"duration_s", done > 0 ? sum_time / done : duration},
       {"nominal_duration_s", duration},
       {"energy", e},
       {"P_av", sum_pav / n},
       {"D_av", sum_dav / n},
       {"P_L", sum_pl / n},
       {"fell", fell},
       {"fell_at_s", fell ? sim.time_s() - 0.5 : 0.0},
       {"fall_tilt_deg",
        {{"roll", sim.true_tilt().roll_rad * 180.0 / kPi},
         {"pitch", sim.true_tilt().pitch_rad * 180.0 / kPi}}},
       {"end_com_m", {sim.com().x(), sim.com().y(), sim.com().z()}},
       {"nominal",
        {{"dx", motion->displacement.dx_m},
         {"dy", motion->displacement.dy_m},
         {"dtheta_deg", motion->displacement.dtheta_rad * 180.0f / static_cast<float>(kPi)}}},
       {"max_torque_ratio", sim.max_torque_ratio()},
       {"updated", updated}});
  if (update && !updated) {
    std::cerr << "stride-sim: motion '" << name << "' fell; energy and displacement not written to "
              << library_path << "\n";
    return 1;
  }
  return 0;
}

std::vector<double> parse_numbers(const std::string& text, std::size_t count, const char* flag) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      std::size_t used = 0;
      const double v = std::stod(item, &used);
      if (used != item.size() || !std::isfinite(v)) throw std::invalid_argument(item);
      out.push_back(v);
    } catch (const std::exception&) {
      throw Error(std::string(flag) + ": '" + text + "' is not " + std::to_string(count) +
                       " comma-separated numbers");
    }
  }
  if (out.size() != count) {
    throw Error(std::string(flag) + ": '" + text + "' is not " + std::to_string(count) +
                     " comma-separated numbers");
  }
  return out;
}

void print_warnings(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::cerr << "stride-sim: warning: " << w << "\n";
}

int cmd_render(const std::string& track_name, const std::string& pose_text, const std::string& out,
               std::uint64_t light_seed, int width, int height, int distractors,
               double neck_pitch_deg, bool strict, const std::string& robot) {
  const auto pose = parse_numbers(pose_text, 3, "--pose");
  if (!ends_with(out, ".png")) throw Error("--out: '" + out + "' must be a .png file");
  if (width < 16 || height < 16 || width > 4096 || height > 4096) {
    throw Error("--width/--height: must be 16..4096");
  }
  if (distractors < 0 || distractors > 1000) throw Error("--distractors: must be 0..1000");
  std::vector<std::string> warnings;
  const Track track = Track::load(track_name, strict, &warnings);
  print_warnings(warnings);
  const RobotModel model = load_urdf(robot);
  const int camera = model.find_frame("camera_link");
  if (camera < 0) throw Error(robot + ": has no camera_link");
  Simulation sim(model);
  sim.place(stand_pose(model, neck_pitch_deg * kPi / 180.0), pose[0], pose[1],
            pose[2] * kPi / 180.0);
  const stride::vision::CameraPose cam = camera_pose(sim, camera);
  RenderOptions options;
  options.light_seed = light_seed;
  options.distractors = distractors;
  FloorRenderer renderer(track, options);
  cv::Mat rgb, bgr;
  const double t0 = wall_now();
  renderer.render(head_camera_intrinsics(width, height), cam, rgb);
  const double ms = (wall_now() - t0) * 1e3;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", bgr, png)) throw Error("--out: PNG encoding failed");
  stride::host::write_file_atomically(out, std::string(png.begin(), png.end()));
  const Eigen::Vector3f axis = cam.optical_to_ground.col(2);
  stride::host::print_json(
      {{"out", out},
       {"width", width},
       {"height", height},
       {"track", track.name()},
       {"camera_height_m", cam.position_m.z()},
       {"camera_pitch_down_deg", std::asin(-axis.z()) * 180.0f / static_cast<float>(kPi)},
       {"render_ms", ms}});
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Stride simulator: the HIT-2 in ODE", "stride-sim"};
  app.require_subcommand(1);
  int result = 0;

  std::string robot = kDefaultRobot;
  double seconds = 10.0;
  auto* stand = app.add_subcommand("stand", "Hold the standing pose; print fall and COM drift");
  stand->add_option("--seconds", seconds, "Simulated seconds (default 10)");
  stand->add_option("--robot", robot, "URDF (default data/robots/hit2.urdf)");
  stand->callback([&] { result = cmd_stand(seconds, robot); });

  std::string name, library = kDefaultLibrary;
  int repeat = 1;
  double rest_s = 0.0;
  bool update = false;
  auto* motion = app.add_subcommand("motion", "Play a basic motion; measure displacement, energy");
  motion->add_option("--name", name, "Motion name")->required();
  motion->add_option("--repeat", repeat, "Repetitions in a row (default 1)");
  motion
      ->add_option("--rest", rest_s,
                   "Stand this long after each repetition, measured with it, s (default 0; the "
                   "marathon stands 0.3)")
      ->check(CLI::Range(0.0, 5.0));
  motion->add_option("--robot", robot, "URDF (default data/robots/hit2.urdf)");
  motion->add_option("--library", library, "Motion library (default data/motions/hit2.yaml)");
  motion->add_flag("--update", update,
                   "Write the measured energy and displacement into the library");
  std::string trace;
  motion->add_option("--trace", trace, "CSV of trunk tilt, COM and foot forces every 10 ms");
  motion->callback(
      [&] { result = cmd_motion(name, repeat, rest_s, robot, update, library, trace); });

  std::string track, pose, out;
  std::uint64_t light_seed = 0;
  int width = 640, height = 480, distractors = 0;
  double neck_pitch_deg = 35.0;
  bool strict = false;
  auto* render = app.add_subcommand("render", "Write the head camera's image at a pose");
  render->add_option("--track", track, "Built-in name or track YAML")->required();
  int laps = 1;  // --laps N: the track walked N times (Track::with_laps), e.g. hurocup x15
  render->add_option("--laps", laps, "Laps of a closed track (default 1; hurocup: 15 = 421.95 m)");
  render->add_option("--pose", pose, "X,Y,HEADING_DEG of the robot")->required();
  render->add_option("--out", out, "Output PNG")->required();
  render->add_option("--light-seed", light_seed, "Lighting variation seed (0: clean)");
  render->add_option("--width", width, "Image width (default 640)");
  render->add_option("--height", height, "Image height (default 480)");
  render->add_option("--distractors", distractors, "Distractor patches on the floor");
  render->add_option("--neck-pitch-deg", neck_pitch_deg, "Head pitch down (default 35)");
  render->add_option("--robot", robot, "URDF (default data/robots/hit2.urdf)");
  render->add_flag("--strict", strict, "Treat a breach of the marathon laws as an error");
  render->callback([&] {
    result = cmd_render(Track::with_laps(track, laps), pose, out, light_seed, width, height,
                        distractors, neck_pitch_deg, strict, robot);
  });

  stride::sim::MarathonOptions run;
  run.robot = kDefaultRobot;
  run.motions = kDefaultLibrary;
  run.colors = STRIDE_DATA_DIR "/colors/marathon.yaml";
  run.camera = STRIDE_DATA_DIR "/cameras/pro5000.yaml";
  auto* marathon = app.add_subcommand("marathon", "Walk a track following its line");
  marathon->add_option("--track", run.track, "Built-in name or track YAML (default circle)");
  marathon->add_option("--laps", laps,
                       "Laps of a closed track (default 1; hurocup: 15 = 421.95 m)");
  marathon->add_option("--light-seed", run.light_seed, "Lighting variation seed (0: clean)");
  marathon->add_option("--seed", run.seed, "Physics and sensor noise seed (default 1)");
  marathon->add_option("--max-seconds", run.max_seconds, "Simulated time limit (default 600)");
  marathon->add_option("--out", run.out_dir, "Output folder (default marathon-out)");
  marathon->add_option("--lcm-url", run.lcm_url, "Telemetry LCM URL (default OUT/telemetry.lcm)");
  marathon->add_option("--robot", run.robot, "URDF (default data/robots/hit2.urdf)");
  marathon->add_option("--library", run.motions, "Motion library (default data/motions/hit2.yaml)");
  marathon->add_option("--colors", run.colors, "Colour config (default data/colors/marathon.yaml)");
  marathon->add_option("--camera", run.camera, "Camera model (default data/cameras/pro5000.yaml)");
  marathon->add_option("--video", run.video, "Also write an MJPEG AVI: top view + camera view");
  marathon->add_flag("--strict", run.strict, "Treat a breach of the marathon laws as an error");
  marathon->add_flag("!--no-planner", run.use_planner, "Play the decision's motions directly");
  marathon->add_option("--tilt-gain", run.tilt_gain,
                       "On-line tilt correction gain (default 0: off)");
  marathon->add_option("--command-period", run.command_period_s,
                       "Servo controller command period, s (default 0.02)");
  marathon
      ->add_option("--look-ahead", run.look_ahead_s,
                   "Look and decide this long before a motion ends, s (default 0: after it)")
      ->check(CLI::Range(0.0, 2.0));
  marathon
      ->add_option("--settle", run.settle_s,
                   "Stand this long before looking when idle, s (default 0.3)")
      ->check(CLI::Range(0.0, 2.0));
  marathon
      ->add_option("--watch-period", run.watch_period_s,
                   "Look for gap markers this often while walking, s (default 0.25; 0: never)")
      ->check(CLI::Range(0.0, 5.0));
  marathon->callback([&] {
    run.track = Track::with_laps(run.track, laps);
    run.progress = isatty(STDERR_FILENO) != 0;
    const stride::sim::MarathonResult r = stride::sim::run_marathon(run);
    print_warnings(r.track_warnings);
    std::cout << stride::sim::summary_json(r) << std::endl;
    result = 0;
  });

  if (const int code = stride::host::run_tool(app, argc, argv); code != 0) return code;
  return result;
}
