// stride-sim: the simulator's command line (docs/tools.md "stride-sim").
//   stand   [--seconds N] [--robot URDF] [--engine ode|mujoco]
//   motion  --name NAME [--repeat N] [--rest S] [--robot URDF] [--update] [--library LIB]
//           [--engine ode|mujoco]
//   motion  --sequence A,B,... [--rest S] [...]: the motions one after the other
//   compare --name NAME [--repeat N] [--rest S] [--robot URDF] [--library LIB]
//   render  --track NAME|FILE --pose X,Y,HEADING_DEG --out IMG.png [--light-seed K]
//   track   --track NAME|FILE [--laps N] [--picture PNG]
//   marathon [--track NAME|FILE] [--laps N] [--light-seed K] [--seed K] [--max-seconds N]
//            [--out DIR] [--lcm-url URL] [--robot URDF] [--params FILE] [--video FILE]
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "marathon/marathon.h"
#include "marathon/top_view.h"
#include "mujoco/mujoco_world.h"
#include "render/render.h"
#include "stride/gait/energy.h"
#include "stride/gait/keyframe_player.h"
#include "stride/host/cli.h"
#include "stride/host/data_dir.h"
#include "stride/host/joint_map.h"
#include "stride/host/motion_library.h"
#include "stride/host/robot_defaults.h"
#include "stride/host/robot_model_urdf.h"
#include "stride/math/se2.h"
#include "track/track.h"
#include "track/track_report.h"
#include "world/randomize.h"
#include "world/sim_hal.h"
#include "world/simulation.h"

namespace {

using stride::host::Error;
using namespace stride::sim;

using stride::math::kPiDouble;
const std::string kDefaultRobot = stride::host::data_path("robots/hit2.urdf");

double wall_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool ends_with(const std::string& s, const char* suffix) {
  const std::string x(suffix);
  return s.size() >= x.size() && s.compare(s.size() - x.size(), x.size(), x) == 0;
}

// The standing pose: knees slightly bent (off their stops), head pitched 35 deg down so the
// camera sees the floor 0.3-1.5 m ahead. Joints are found by name suffix, so other robots'
// URDFs with the usual names get the same; any other joint stays at 0, but for the ankles of
// robots with sole frames, which level the soles (level_soles).
std::vector<double> stand_pose(const RobotModel& model,
                               double neck_pitch_rad = 35.0 * kPiDouble / 180.0) {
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
  return level_soles(model, q);
}

// `world` (the nominal one by default) with the robot's own servos (its side file, else its
// URDF's limits).
WorldConfig robot_world(const RobotModel& model, WorldConfig world = {}) {
  load_robot_servos(model, world.servo);
  return world;
}

// The world of `engine` ("ode" or "mujoco", as --engine checks).
std::unique_ptr<World> make_world(const std::string& engine, const RobotModel& model,
                                  const WorldConfig& config) {
  if (engine == "mujoco") return std::make_unique<MujocoWorld>(model, config);
  return std::make_unique<Simulation>(model, config);
}

Eigen::Vector3d planar_pose(const World& sim) {
  const Eigen::Isometry3d p = sim.body_pose(0);
  const Eigen::Vector3d x = p.linear().col(0);
  return {p.translation().x(), p.translation().y(), std::atan2(x.y(), x.x())};
}

// `end` in the frame of `start` (planar poses x, y, heading): dx, dy and the heading change
// within +-pi.
Eigen::Vector3d displacement_from(const Eigen::Vector3d& start, const Eigen::Vector3d& end) {
  const double c = std::cos(start.z()), s = std::sin(start.z());
  const double ex = end.x() - start.x(), ey = end.y() - start.y();
  return {c * ex + s * ey, -s * ex + c * ey, std::remainder(end.z() - start.z(), 2.0 * kPiDouble)};
}

int cmd_stand(double seconds, const std::string& robot, const WorldConfig& world,
              const std::string& engine) {
  if (!(seconds > 0.0) || seconds > 36000.0) throw Error("--seconds: must be in (0, 36000]");
  const RobotModel model = load_urdf(robot);
  const std::unique_ptr<World> world_ptr = make_world(engine, model, robot_world(model, world));
  World& sim = *world_ptr;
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
  using stride::host::round_to;  // lengths to the mm, times to the ms
  stride::host::print_json({{"fell", fell},
                            {"com_drift_m", round_to(drift, 3)},
                            {"min_com_height_m", round_to(min_z, 3)},
                            {"seconds", round_to(sim.time_s(), 3)},
                            {"start_com_height_m", round_to(c0.z(), 3)},
                            {"max_torque_ratio", round_to(sim.max_torque_ratio(), 3)},
                            {"wall_s", round_to(wall, 2)},
                            {"realtime_factor", round_to(sim.time_s() / std::max(wall, 1e-9), 2)},
                            {"robot", robot},
                            {"engine", engine}});
  return 0;
}

const stride::gait::Motion& find_library_motion(const stride::gait::MotionLibrary& library,
                                                const std::string& name,
                                                const std::string& library_path,
                                                const char* flag = "--name") {
  const stride::gait::Motion* motion = stride::gait::find_motion(library, name.c_str());
  if (motion != nullptr) return *motion;
  std::string names;
  for (std::size_t i = 0; i < library.count; ++i) {
    names += (i ? ", " : "") + std::string(library.motions[i].name.data());
  }
  throw Error(std::string(flag) + ": no motion '" + name + "' in " + library_path + " (has " +
              names + ")");
}

// A foot's body: the child of its ankle-roll joint, -1 when the robot has none.
int foot_body(const RobotModel& model, const char* ankle_roll) {
  const int j = model.find_joint(ankle_roll);
  return j < 0 ? -1 : model.joints[static_cast<std::size_t>(j)].child;
}

// What `stride-sim motion` measured: sums over the repetitions completed.
struct MotionTally {
  double dx = 0, dy = 0, dtheta = 0, e = 0, p_av = 0, d_av = 0, p_l = 0, time = 0;
  double path_m = 0;            // the repetitions' displacements' lengths, summed
  double max_tilt_rad = 0;      // the trunk's largest angle from upright while playing
  double max_foot_force_n = 0;  // the largest vertical floor force on either foot
  int done = 0;
  bool fell = false;
};

// Motions played `repeat` times in turn (one motion repeated, or a sequence once) on the
// simulated robot by the core's keyframe player (docs/method.md §6), each repetition's
// displacement and energy (§7) measured, as on the robot; with `measured`, only the
// repetitions that play it.
class MotionTrial {
 public:
  MotionTrial(World& sim, const RobotModel& model, const std::array<int, stride::kNumJoints>& map,
              stride::gait::KeyframePlayer& player,
              std::vector<const stride::gait::Motion*> motions, int repeat, double rest_s,
              bool trace, const stride::gait::Motion* measured = nullptr)
      : sim_(sim),
        map_(map),
        player_(player),
        motions_(std::move(motions)),
        measured_(measured),
        repeat_(repeat),
        rest_s_(rest_s),
        trace_(trace),
        target_(model.joints.size()),
        l_foot_(foot_body(model, "l_ankle_roll")),
        r_foot_(foot_body(model, "r_ankle_roll")) {
    for (std::size_t j = 0; j < target_.size(); ++j) target_[j] = sim.joint_setpoint(j);
    trace_text_ << "t_s,roll_deg,pitch_deg,com_x_m,com_y_m,com_z_m,l_foot_n,r_foot_n\n";
  }

  MotionTally run() {
    const double period = sim_.config().servo.command_period_s;
    const auto steps_per_tick = static_cast<int>(std::llround(period / sim_.config().step_s));
    double duration = 0.0;  // the longest motion's
    for (const auto* m : motions_)
      duration = std::max(duration, static_cast<double>(m->duration_s));
    start_ = planar_pose(sim_);
    t_start_ = sim_.time_s();
    // With a rest, each repetition is measured from its start to the rest's end (as the
    // marathon loop stands settle_s before its next look): the robot may still turn or slide
    // meanwhile.
    while (played_ < repeat_ && !tally_.fell) {
      if (rest_s_ <= 0.0 && played_ + 1 < repeat_) (void)player_.enqueue(next_motion());
      player_.tick(targets_);
      for (std::size_t i = 0; i < stride::kNumJoints; ++i) {
        if (map_[i] < 0) continue;  // a joint the robot lacks
        target_[static_cast<std::size_t>(map_[i])] = static_cast<double>(targets_[i]);
      }
      sim_.command(target_, period);
      for (int k = 0; k < steps_per_tick && !tally_.fell; ++k) step_physics();
      if (tally_.fell) break;
      if (sim_.time_s() > 0.5 + 3.0 * (duration + rest_s_) * repeat_ + 10.0) break;  // never ends
      const bool completed = player_.motions_completed() > static_cast<std::size_t>(played_);
      if (completed && rest_s_ > 0.0 && !resting_) {
        resting_ = true;
        rest_until_s_ = sim_.time_s() + rest_s_;
        if (counted()) tally_.time += sim_.time_s() - t_start_;
      }
      if (resting_ && sim_.time_s() < rest_until_s_ - 1e-9) continue;
      if (completed) end_repetition();
    }
    return tally_;
  }

  std::string trace() const { return trace_text_.str(); }

 private:
  void step_physics() {
    sim_.step();
    for (std::size_t i = 0; i < stride::kNumJoints; ++i) {
      if (map_[i] < 0) continue;
      const auto j = static_cast<std::size_t>(map_[i]);
      torque_[i] = static_cast<float>(sim_.joint_torque(j));
      velocity_[i] = static_cast<float>(sim_.joint_velocity(j));
    }
    if (!resting_) (void)meter_.add(torque_, velocity_);  // the motion's energy, not the rest's
    tally_.fell = sim_.fallen();
    const TiltReading tilt = sim_.true_tilt();
    tally_.max_tilt_rad = std::max(tally_.max_tilt_rad,
                                   std::acos(std::cos(tilt.roll_rad) * std::cos(tilt.pitch_rad)));
    tally_.max_foot_force_n =
        std::max({tally_.max_foot_force_n, foot_force_n(l_foot_), foot_force_n(r_foot_)});
    if (trace_ && sim_.steps() % 10 == 0) {
      const Eigen::Vector3d c = sim_.com();
      trace_text_ << sim_.time_s() - 0.5 << ',' << tilt.roll_rad * 180.0 / kPiDouble << ','
                  << tilt.pitch_rad * 180.0 / kPiDouble << ',' << c.x() << ',' << c.y() << ','
                  << c.z() << ',' << foot_force_n(l_foot_) << ',' << foot_force_n(r_foot_) << '\n';
    }
  }

  double foot_force_n(int body) const {
    return body >= 0 ? sim_.floor_force_n(static_cast<std::size_t>(body)) : 0.0;
  }

  // A repetition has ended (and its rest, if any): its displacement and energy are added.
  void end_repetition() {
    if (resting_ && played_ + 1 < repeat_) (void)player_.play_now(next_motion());
    resting_ = false;
    const Eigen::Vector3d end = planar_pose(sim_);
    if (counted()) add_repetition(end);
    meter_.reset();
    start_ = end;
    t_start_ = sim_.time_s();
    ++played_;
  }

  // The repetition that ends at `end` in the tally.
  void add_repetition(const Eigen::Vector3d& end) {
    const Eigen::Vector3d d = displacement_from(start_, end);
    tally_.dx += d.x();
    tally_.dy += d.y();
    tally_.path_m += std::hypot(d.x(), d.y());
    tally_.dtheta += d.z();
    stride::gait::EnergyMeasures m;
    if (meter_.result(static_cast<float>(sim_.config().step_s), m) == stride::Status::kOk) {
      tally_.p_av += static_cast<double>(m.p_av_w);
      tally_.d_av += static_cast<double>(m.d_av_w);
      tally_.p_l += static_cast<double>(m.p_l_nm2);
      tally_.e += static_cast<double>(m.e);
    }
    if (rest_s_ <= 0.0) tally_.time += sim_.time_s() - t_start_;
    ++tally_.done;
  }

  // The repetition playing is measured.
  bool counted() const {
    return measured_ == nullptr ||
           motions_[static_cast<std::size_t>(played_) % motions_.size()] == measured_;
  }

  // The motion after the current repetition's.
  const stride::gait::Motion& next_motion() const {
    return *motions_[static_cast<std::size_t>(played_ + 1) % motions_.size()];
  }

  World& sim_;
  const std::array<int, stride::kNumJoints>& map_;
  stride::gait::KeyframePlayer& player_;
  const std::vector<const stride::gait::Motion*> motions_;
  const stride::gait::Motion* measured_;  // null: every repetition
  const int repeat_;
  const double rest_s_;
  const bool trace_;
  std::vector<double> target_;
  const int l_foot_, r_foot_;
  stride::JointArray<float> targets_{}, torque_{}, velocity_{};
  stride::gait::EnergyMeter meter_;
  std::ostringstream trace_text_;
  MotionTally tally_;
  Eigen::Vector3d start_;
  double t_start_ = 0.0, rest_until_s_ = 0.0;
  bool resting_ = false;
  int played_ = 0;  // repetitions ended, measured or not
};

// Writes the mean measured energy and displacement into the library's motion; true if done.
bool update_library(stride::gait::MotionLibrary& library, const std::string& name,
                    const std::string& library_path, const MotionTally& tally) {
  std::size_t index = 0;
  if (stride::gait::find_motion_index(library, name.c_str(), index) != stride::Status::kOk) {
    return false;
  }
  const double n = std::max(tally.done, 1);
  stride::gait::Motion& measured = library.motions[index];
  measured.has_energy = true;
  measured.energy = static_cast<float>(tally.e / n);
  measured.has_measured = true;
  measured.measured = {static_cast<float>(tally.dx / n), static_cast<float>(tally.dy / n),
                       static_cast<float>(tally.dtheta / n)};
  stride::host::save_motion_library(library_path, library);
  return true;
}

nlohmann::json motion_json(const std::string& name, int repeat, const stride::gait::Motion& motion,
                           const World& sim, const MotionTally& t, bool updated, double wall_s,
                           const nlohmann::ordered_json& world, const std::string& engine) {
  const double n = std::max(t.done, 1);
  const double duration = static_cast<double>(motion.duration_s);
  // Each number to what it means: mm, ms, 0.01 deg, 0.01 N, energies to 4 decimals.
  using stride::host::round_to;
  const auto mm = [](double m) { return round_to(m, 3); };
  const auto deg = [](double rad) { return round_to(rad * 180.0 / kPiDouble, 2); };
  return nlohmann::json(
      {{"name", name},
       {"repeat", repeat},
       {"completed", t.done},
       {"dx", mm(t.dx / n)},
       {"dy", mm(t.dy / n)},
       {"dtheta_deg", deg(t.dtheta / n)},
       {"duration_s", round_to(t.done > 0 ? t.time / t.done : duration, 3)},
       {"nominal_duration_s", round_to(duration, 3)},
       {"energy", round_to(t.e / n, 4)},
       {"P_av", round_to(t.p_av / n, 4)},
       {"D_av", round_to(t.d_av / n, 4)},
       {"P_L", round_to(t.p_l / n, 4)},
       {"fell", t.fell},
       {"fell_at_s", round_to(t.fell ? sim.time_s() - 0.5 : 0.0, 3)},
       {"fall_tilt_deg",
        {{"roll", deg(sim.true_tilt().roll_rad)}, {"pitch", deg(sim.true_tilt().pitch_rad)}}},
       {"end_com_m", {mm(sim.com().x()), mm(sim.com().y()), mm(sim.com().z())}},
       {"nominal",
        {{"dx", mm(motion.displacement.dx_m)},
         {"dy", mm(motion.displacement.dy_m)},
         {"dtheta_deg", deg(motion.displacement.dtheta_rad)}}},
       {"max_torque_ratio", round_to(sim.max_torque_ratio(), 3)},
       {"max_tilt_deg", deg(t.max_tilt_rad)},
       {"max_foot_force_n", round_to(t.max_foot_force_n, 2)},
       {"wall_s", round_to(wall_s, 2)},
       {"realtime_factor", round_to(sim.time_s() / std::max(wall_s, 1e-9), 2)},
       {"updated", updated},
       {"world", world},
       {"engine", engine}});
}

// A sequence's whole walk: the motions completed, where it ended in the frame of its start,
// the path (each motion's displacement's length, summed), the simulated time since `start_s`
// (rests and joins included) and the speed along the path.
nlohmann::json sequence_json(const std::vector<std::string>& names, const World& sim,
                             const Eigen::Vector3d& start, double start_s, const MotionTally& t) {
  const double time_s = sim.time_s() - start_s;
  const Eigen::Vector3d d = displacement_from(start, planar_pose(sim));
  using stride::host::round_to;  // mm, ms, 0.01 deg, energies to 4 decimals
  return {{"motions", names},
          {"completed", t.done},
          {"dx", round_to(d.x(), 3)},
          {"dy", round_to(d.y(), 3)},
          {"dtheta_deg", round_to(d.z() * 180.0 / kPiDouble, 2)},
          {"path_m", round_to(t.path_m, 3)},
          {"time_s", round_to(time_s, 3)},
          {"speed_m_s", round_to(time_s > 0.0 ? t.path_m / time_s : 0.0, 4)},
          {"energy", round_to(t.e, 4)}};
}

// What `motion` plays: the motion and its repetitions, the robot, the world and its engine.
struct MotionRequest {
  std::string name, library_path, robot = kDefaultRobot, trace_path;  // no library: the robot's own
  std::vector<std::string> sequence;  // played once each, in order, instead of `name`
  std::string engine = "ode";
  int repeat = 1;
  double rest_s = 0.0;
  bool update = false;
  std::uint64_t randomize = 0;
  WorldConfig solver_world;
};

// What a chained motion (`chain:` start, walk or stop) is measured in: walk_start, the walk
// `repeat` times, walk_stop, as the marathon walks it (the start or the stop: the two, `repeat`
// times), so that it begins and ends in its chain states.
std::vector<const stride::gait::Motion*> chained_trial(const stride::gait::MotionLibrary& library,
                                                       const stride::gait::Motion& motion,
                                                       int repeat, const std::string& path) {
  using stride::gait::Chain;
  const stride::gait::Motion* start = stride::host::find_chain_motion(library, Chain::kStart, path);
  const stride::gait::Motion* stop = stride::host::find_chain_motion(library, Chain::kStop, path);
  if (start == nullptr || stop == nullptr) {
    throw Error(path + ": '" + motion.name.data() + "' is chained but the library has no " +
                (start == nullptr ? "'chain: start'" : "'chain: stop'") + " motion");
  }
  std::vector<const stride::gait::Motion*> trial;
  if (motion.chain == Chain::kWalk) {
    trial.push_back(start);
    trial.insert(trial.end(), static_cast<std::size_t>(repeat), &motion);
    trial.push_back(stop);
    return trial;
  }
  for (int k = 0; k < repeat; ++k) trial.insert(trial.end(), {start, stop});
  return trial;
}

// Plays the motion as `stride-sim motion` does; its JSON ("updated": written to the library).
nlohmann::json play_motion(const MotionRequest& request) {
  const std::string& name = request.name;
  const std::string& robot = request.robot;
  const std::string& library_path = request.library_path;
  const std::string& trace_path = request.trace_path;
  if (request.repeat < 1 || request.repeat > 10000) throw Error("--repeat: must be in 1..10000");
  const std::vector<std::string>& sequence = request.sequence;
  int repeat = sequence.empty() ? request.repeat : static_cast<int>(sequence.size());
  if (!sequence.empty() && (request.repeat != 1 || request.update || !name.empty())) {
    throw Error("--sequence: plays each motion once; not with --name, --repeat or --update");
  }
  if (sequence.empty() && name.empty()) throw Error("--name or --sequence: one is required");
  if (request.update && request.randomize != 0) {
    throw Error("--update: measures the nominal world only (without --randomize)");
  }
  auto library = stride::host::load_motion_library(library_path);
  std::vector<const stride::gait::Motion*> motions;
  for (const std::string& n : sequence) {
    motions.push_back(&find_library_motion(*library, n, library_path, "--sequence"));
  }
  if (sequence.empty()) motions.push_back(&find_library_motion(*library, name, library_path));
  const stride::gait::Motion& motion = *motions[0];
  const stride::gait::Motion* measured = nullptr;  // all repetitions
  if (sequence.empty() && motion.chain != stride::gait::Chain::kStand) {
    if (request.rest_s > 0.0) {
      throw Error("--rest: '" + name + "' is chained; it is measured walking, without rests");
    }
    measured = &motion;
    motions = chained_trial(*library, motion, request.repeat, library_path);
    repeat = static_cast<int>(motions.size());
  }
  const stride::gait::Motion& first = *motions[0];
  RobotModel model = load_urdf(robot);
  const auto map = map_joints(model);
  const stride::gait::RobotModel gait_model = stride::host::load_robot_model_urdf(robot);
  stride::host::check_library_robot(*library, library_path, gait_model, model.name, robot);
  WorldConfig world = robot_world(model, request.solver_world);
  const RandomWorld drawn = draw_world(request.randomize, model, world);
  apply_world(drawn, model, world);
  const double t0 = wall_now();
  const std::unique_ptr<World> world_ptr = make_world(request.engine, model, world);
  World& sim = *world_ptr;
  stride::gait::PlayerParams params;
  params.control_period_s = static_cast<float>(sim.config().servo.command_period_s);
  stride::gait::KeyframePlayer player(gait_model, params);
  std::vector<double> q0 = stand_pose(model);
  stride::JointArray<float> targets{};
  for (std::size_t i = 0; i < stride::kNumJoints; ++i) {
    targets[i] = first.keyframes[0].angle_rad[i];
    if (map[i] < 0) continue;
    q0[static_cast<std::size_t>(map[i])] = static_cast<double>(targets[i]);
  }
  sim.place(q0);
  sim.run(0.5);  // settle on the floor
  player.reset(targets);
  if (player.play_now(first) != stride::Status::kOk) {
    throw Error(library_path + ": motion '" + first.name.data() + "' is not playable");
  }
  const Eigen::Vector3d start = planar_pose(sim);
  const double start_s = sim.time_s();
  MotionTrial trial(sim, model, map, player, motions, repeat, request.rest_s, !trace_path.empty(),
                    measured);
  const MotionTally tally = trial.run();
  if (!trace_path.empty()) stride::host::write_file_atomically(trace_path, trial.trace());
  const bool updated = request.update && !tally.fell && tally.done > 0 &&
                       update_library(*library, name, library_path, tally);
  nlohmann::json result = motion_json(
      sequence.empty() ? name : "sequence", measured ? request.repeat : repeat, motion, sim, tally,
      updated, wall_now() - t0, world_json(drawn, model, world), request.engine);
  if (!sequence.empty()) result["sequence"] = sequence_json(sequence, sim, start, start_s, tally);
  return result;
}

int cmd_motion(const MotionRequest& request) {
  const nlohmann::json result = play_motion(request);
  stride::host::print_json(result);
  if (request.update && !result["updated"].get<bool>()) {
    std::cerr << "stride-sim: motion '" << request.name
              << "' fell; energy and displacement not written to " << request.library_path << "\n";
    return stride::host::kExitBadInput;
  }
  // A fall stops the repetitions: the motion ran but did not finish.
  return result["fell"].get<bool>() ? stride::host::kExitUnfinished : stride::host::kExitDone;
}

// Two engines agree on a motion when neither falls, the displacement per repeat differs by at
// most this share of ODE's (compared from 1 cm on) and the heading by at most this.
constexpr double kEngineDisplacementTolerance = 0.15;
constexpr double kEngineMinDisplacementM = 0.01;
constexpr double kEngineHeadingToleranceDeg = 3.0;

// The motion played in ODE and in MuJoCo: per engine what it measured, and the differences
// (MuJoCo's minus ODE's).
int cmd_compare(MotionRequest request) {
  nlohmann::json engines;
  for (const char* engine : {"ode", "mujoco"}) {
    request.engine = engine;
    const nlohmann::json run = play_motion(request);
    nlohmann::json summary;
    for (const char* key :
         {"fell", "fell_at_s", "completed", "dx", "dy", "dtheta_deg", "max_tilt_deg",
          "max_torque_ratio", "max_foot_force_n", "realtime_factor"}) {
      summary[key] = run[key];
    }
    engines[engine] = summary;
  }
  const nlohmann::json& ode = engines["ode"];
  const nlohmann::json& mj = engines["mujoco"];
  // MuJoCo's minus ODE's, to the decimals of the numbers compared (motion_json).
  auto diff = [&](const char* key, int decimals) {
    return stride::host::round_to(mj[key].get<double>() - ode[key].get<double>(), decimals);
  };
  const double ode_m = std::hypot(ode["dx"].get<double>(), ode["dy"].get<double>());
  const double apart_m = stride::host::round_to(std::hypot(diff("dx", 3), diff("dy", 3)), 3);
  const bool compared = ode_m >= kEngineMinDisplacementM;
  const double share = compared ? apart_m / ode_m : 0.0;
  const bool agree = !ode["fell"].get<bool>() && !mj["fell"].get<bool>() &&
                     share <= kEngineDisplacementTolerance &&
                     std::abs(diff("dtheta_deg", 2)) <= kEngineHeadingToleranceDeg;
  stride::host::print_json(
      {{"name", request.name},
       {"repeat", request.repeat},
       {"ode", ode},
       {"mujoco", mj},
       {"difference",
        {{"displacement_m", apart_m},
         {"displacement",
          compared ? nlohmann::json(stride::host::round_to(share, 3)) : nlohmann::json()},
         {"dtheta_deg", diff("dtheta_deg", 2)},
         {"max_tilt_deg", diff("max_tilt_deg", 2)},
         {"max_torque_ratio", diff("max_torque_ratio", 3)},
         {"max_foot_force_n", diff("max_foot_force_n", 2)}}},
       {"tolerance",
        {{"displacement", kEngineDisplacementTolerance},
         {"min_displacement_m", kEngineMinDisplacementM},
         {"dtheta_deg", kEngineHeadingToleranceDeg}}},
       {"agree", agree}});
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
  if (std::abs(pose[0]) > Track::kMaxLengthM || std::abs(pose[1]) > Track::kMaxLengthM ||
      std::abs(pose[2]) > 360.0) {
    throw Error("--pose: '" + pose_text + "' lies beyond any track (|x|, |y| <= 10000 m, " +
                "|heading| <= 360 deg)");
  }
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
  Simulation sim(model, robot_world(model));
  sim.place(stand_pose(model, neck_pitch_deg * kPiDouble / 180.0), pose[0], pose[1],
            pose[2] * kPiDouble / 180.0);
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
  stride::host::print_json({{"out", out},
                            {"width", width},
                            {"height", height},
                            {"track", track.name()},
                            {"camera_height_m", stride::host::round_to(cam.position_m.z(), 3)},
                            {"camera_pitch_down_deg",
                             stride::host::round_to(std::asin(-axis.z()) * 180.0 / kPiDouble, 2)},
                            {"render_ms", stride::host::round_to(ms, 2)}});
  return 0;
}

// `track`: what a track name or file resolves to (docs/tools.md), and its top view if asked.
int cmd_track(const std::string& track_name, int laps, const std::string& picture, bool strict) {
  if (!picture.empty() && !ends_with(picture, ".png")) {
    throw Error("--picture: '" + picture + "' must be a .png file");
  }
  const Track track = Track::load(Track::with_laps(track_name, laps), strict);
  if (!picture.empty()) write_png(picture, draw_track_view(track));
  stride::host::print_json(track_report(track));
  return 0;
}

// --randomize K: a world number, K >= 0 (CLI11 wraps a negative number into an unsigned one).
CLI::Validator world_index() {
  return CLI::Validator(
      [](std::string& input) {
        return input.find_first_not_of("0123456789") == std::string::npos
                   ? std::string()
                   : "'" + input + "' is not a world number K >= 0";
      },
      "K >= 0");
}

// The solver flags of stand, motion and marathon (docs/simulator.md "World"): each overrides
// WorldConfig's default.
struct WorldFlags {
  double step_ms = WorldConfig{}.step_s * 1e3;
  int iterations = WorldConfig{}.quickstep_iterations;
  std::string solver = WorldConfig{}.solver == WorldConfig::Solver::kExact ? "exact" : "quickstep";

  void add(CLI::App& app) {
    app.add_option("--step-ms", step_ms, "Physics step, ms; must divide 10 ms")
        ->capture_default_str()
        ->check(stride::host::FiniteRange(0.05, 5.0));
    app.add_option("--iterations", iterations, "QuickStep iterations per step")
        ->capture_default_str()
        ->check(CLI::Range(1, 10000));
    app.add_option("--solver", solver,
                   "quickstep (iterative) or exact (dWorldStep, the exact LCP; ignores "
                   "--iterations)")
        ->capture_default_str()
        ->check(CLI::IsMember({"quickstep", "exact"}));
  }

  // The world with the flags applied. The step divides 10 ms, the marathon's control tick
  // (and so the 20 ms servo command period), so both tick every whole number of steps.
  WorldConfig apply(WorldConfig world) const {
    const double steps_per_tick = 10.0 / step_ms;
    if (std::abs(steps_per_tick - std::round(steps_per_tick)) > 1e-6) {
      std::ostringstream why;
      why << "--step-ms: " << step_ms << " does not divide 10 ms (the control tick)";
      throw Error(why.str());
    }
    world.step_s = step_ms * 1e-3;
    world.quickstep_iterations = iterations;
    world.solver =
        solver == "exact" ? WorldConfig::Solver::kExact : WorldConfig::Solver::kQuickStep;
    return world;
  }
};

// --engine of stand and motion (docs/simulator.md "MuJoCo").
void add_engine(CLI::App& command, std::string& engine) {
  command
      .add_option("--engine", engine,
                  "Physics engine: ode (the default, the marathon's) or mujoco (--step-ms "
                  "applies; --solver and --iterations are ODE's)")
      ->capture_default_str()
      ->check(CLI::IsMember({"ode", "mujoco"}));
}

void add_stand(CLI::App& app, int& result) {
  struct Args {
    double seconds = 10.0;
    std::string robot = kDefaultRobot;
    std::string engine = "ode";
    WorldFlags world;
  };
  auto args = std::make_shared<Args>();
  auto* stand = app.add_subcommand("stand", "Hold the standing pose; print fall and COM drift");
  stand->add_option("--seconds", args->seconds, "Simulated seconds (default 10)");
  stand->add_option("--robot", args->robot, "URDF (default data/robots/hit2.urdf)");
  add_engine(*stand, args->engine);
  args->world.add(*stand);
  stand->callback([args, &result] {
    result = cmd_stand(args->seconds, args->robot, args->world.apply(WorldConfig{}), args->engine);
  });
}

// The flags motion and compare share.
struct MotionFlags {
  MotionRequest request;
  WorldFlags world;

  // The motion and the robot.
  void add_motion(CLI::App& command) {
    command.add_option("--name", request.name, "Motion name");
    command.add_option("--repeat", request.repeat, "Repetitions in a row (default 1)");
    command
        .add_option("--rest", request.rest_s,
                    "Stand this long after each repetition, measured with it, s (default 0; the "
                    "marathon stands 0.3)")
        ->check(stride::host::FiniteRange(0.0, 5.0));
    command.add_option("--robot", request.robot, "URDF (default data/robots/hit2.urdf)");
    command.add_option("--library", request.library_path,
                       "Motion library (default data/motions/NAME.yaml for --robot NAME.urdf)");
  }

  // The world.
  void add_world(CLI::App& command) {
    command
        .add_option("--randomize", request.randomize,
                    "Randomised world K (default 0: the nominal world; docs/simulator.md)")
        ->check(world_index());
    world.add(command);
  }

  MotionRequest apply() const {
    MotionRequest r = request;
    if (r.library_path.empty()) r.library_path = stride::host::default_motion_library(r.robot);
    r.solver_world = world.apply(WorldConfig{});
    return r;
  }
};

void add_motion(CLI::App& app, int& result) {
  auto args = std::make_shared<MotionFlags>();
  auto* motion = app.add_subcommand("motion", "Play a basic motion; measure displacement, energy");
  args->add_motion(*motion);
  motion
      ->add_option("--sequence", args->request.sequence,
                   "Instead of --name: motions played once each, in order, comma-separated (e.g. "
                   "walk_start,forward,walk_stop of a chained library), each queued while the "
                   "one before plays unless --rest; adds \"sequence\" to the output")
      ->delimiter(',');
  motion->add_flag("--update", args->request.update,
                   "Write the measured energy and displacement into the library");
  motion->add_option("--trace", args->request.trace_path,
                     "CSV of trunk tilt, COM and foot forces every 10 ms");
  args->add_world(*motion);
  add_engine(*motion, args->request.engine);
  motion->callback([args, &result] { result = cmd_motion(args->apply()); });
}

void add_compare(CLI::App& app, int& result) {
  auto args = std::make_shared<MotionFlags>();
  auto* compare = app.add_subcommand(
      "compare", "Play a basic motion in ODE and in MuJoCo; print both and their differences");
  args->add_motion(*compare);
  compare->get_option("--name")->required();  // one motion: compare takes no --sequence
  args->add_world(*compare);
  compare->callback([args, &result] { result = cmd_compare(args->apply()); });
}

void add_render(CLI::App& app, int& result) {
  struct Args {
    std::string track, pose, out, robot = kDefaultRobot;
    std::uint64_t light_seed = 0;
    int width = 640, height = 480, distractors = 0;
    int laps = 1;  // the track walked N times (Track::with_laps), e.g. hurocup x15
    double neck_pitch_deg = 35.0;
    bool strict = false;
  };
  auto args = std::make_shared<Args>();
  auto* render = app.add_subcommand("render", "Write the head camera's image at a pose");
  render->add_option("--track", args->track, "Built-in name or track YAML")->required();
  render->add_option("--laps", args->laps,
                     "Laps of a closed track (default 1; hurocup: 15 = 421.95 m)");
  render->add_option("--pose", args->pose, "X,Y,HEADING_DEG of the robot")->required();
  render->add_option("--out", args->out, "Output PNG")->required();
  render->add_option("--light-seed", args->light_seed, "Lighting variation seed (0: clean)")
      ->check(stride::host::NonNegativeInteger());
  render->add_option("--width", args->width, "Image width (default 640)");
  render->add_option("--height", args->height, "Image height (default 480)");
  render->add_option("--distractors", args->distractors, "Distractor patches on the floor");
  render->add_option("--neck-pitch-deg", args->neck_pitch_deg, "Head pitch down (default 35)")
      ->check(stride::host::FiniteRange(-90.0, 90.0));
  render->add_option("--robot", args->robot, "URDF (default data/robots/hit2.urdf)");
  render->add_flag("--strict", args->strict, "Treat a breach of the marathon laws as an error");
  render->callback([args, &result] {
    const Args& a = *args;
    result = cmd_render(Track::with_laps(a.track, a.laps), a.pose, a.out, a.light_seed, a.width,
                        a.height, a.distractors, a.neck_pitch_deg, a.strict, a.robot);
  });
}

void add_track(CLI::App& app, int& result) {
  struct Args {
    std::string track, picture;
    int laps = 1;
    bool strict = false;
  };
  auto args = std::make_shared<Args>();
  auto* track = app.add_subcommand(
      "track", "Print a track's geometry, length, law check and marker poses as JSON");
  track->add_option("--track", args->track, "Built-in name or track YAML")->required();
  track->add_option("--laps", args->laps, "Laps of a closed track")->capture_default_str();
  track->add_option("--picture", args->picture, "Also write its top view (PNG)");
  track->add_flag("--strict", args->strict, "Treat a breach of the marathon laws as an error");
  track->callback([args, &result] {
    result = cmd_track(args->track, args->laps, args->picture, args->strict);
  });
}

// The tuning flags of `marathon`: each given one overrides the parameter file's value.
struct MarathonTuningFlags {
  double look_ahead_s = 0.0, settle_s = 0.0, watch_period_s = 0.0, tilt_gain = 0.0;
  bool no_planner = false;
  CLI::Option *look_ahead = nullptr, *settle = nullptr, *watch_period = nullptr, *tilt = nullptr;

  void add(CLI::App& marathon, MarathonOptions& run) {
    marathon.add_flag("--no-planner", no_planner,
                      "Play the decision's motions directly (plan.use_planner: false)");
    tilt = marathon
               .add_option("--tilt-gain", tilt_gain,
                           "On-line tilt correction gain (default: the params' "
                           "loop.tilt_gain_pitch/_roll, 0: off)")
               ->check(stride::host::FiniteRange(0.0, 2.0));
    marathon
        .add_option("--command-period", run.command_period_s,
                    "Servo controller command period, s (default 0.02)")
        ->check(stride::host::FiniteRange(0.001, 1.0));
    look_ahead = marathon
                     .add_option("--look-ahead", look_ahead_s,
                                 "Look and decide this long before a motion ends, s (default: "
                                 "the params' loop.look_ahead_s, 0: after it)")
                     ->check(stride::host::FiniteRange(0.0, 2.0));
    settle = marathon
                 .add_option("--settle", settle_s,
                             "Stand this long before looking when idle, s (default: the "
                             "params' loop.settle_s, 0.3)")
                 ->check(stride::host::FiniteRange(0.0, 2.0));
    watch_period = marathon
                       .add_option("--watch-period", watch_period_s,
                                   "Look for gap markers this often while walking, s (default: "
                                   "the params' loop.watch_period_s, 0.25; 0: never)")
                       ->check(stride::host::FiniteRange(0.0, 5.0));
  }

  void apply(MarathonOptions& run) const {
    if (no_planner) run.use_planner = false;
    if (tilt->count() > 0) run.tilt_gain = tilt_gain;
    if (look_ahead->count() > 0) run.look_ahead_s = look_ahead_s;
    if (settle->count() > 0) run.settle_s = settle_s;
    if (watch_period->count() > 0) run.watch_period_s = watch_period_s;
  }
};

void add_marathon(CLI::App& app, int& result) {
  struct Args {
    MarathonOptions run;
    MarathonTuningFlags tuning;
    int laps = 1;
    WorldFlags world;
  };
  auto args = std::make_shared<Args>();
  MarathonOptions& run = args->run;
  run.robot = kDefaultRobot;
  run.colors = stride::host::data_path("colors/marathon.yaml");
  run.camera = stride::host::data_path("cameras/pro5000.yaml");
  run.params = stride::host::data_path("marathon.yaml");
  auto* marathon = app.add_subcommand("marathon", "Walk a track following its line");
  marathon->add_option("--track", run.track, "Built-in name or track YAML (default circle)");
  marathon->add_option("--laps", args->laps,
                       "Laps of a closed track (default 1; hurocup: 15 = 421.95 m)");
  marathon->add_option("--light-seed", run.light_seed, "Lighting variation seed (0: clean)")
      ->check(stride::host::NonNegativeInteger());
  marathon->add_option("--seed", run.seed, "Physics and sensor noise seed (default 1)")
      ->check(stride::host::NonNegativeInteger());
  marathon->add_option("--max-seconds", run.max_seconds,
                       "Simulated time limit (default 3600, the laws' hour)");
  marathon->add_option("--out", run.out_dir, "Output folder (default marathon-out)");
  marathon->add_option("--lcm-url", run.lcm_url, "Telemetry LCM URL (default OUT/telemetry.lcm)");
  marathon->add_option("--robot", run.robot, "URDF (default data/robots/hit2.urdf)");
  marathon->add_option("--library", run.motions,
                       "Motion library (default data/motions/NAME.yaml for --robot NAME.urdf)");
  marathon->add_option("--colors", run.colors, "Colour config (default data/colors/marathon.yaml)");
  marathon->add_option("--camera", run.camera, "Camera model (default data/cameras/pro5000.yaml)");
  marathon->add_option("--lens", run.lens,
                       "Camera model the simulated camera renders with, when the vision's "
                       "--camera is not its calibration (default: --camera)");
  marathon->add_option("--params", run.params,
                       "Marathon parameters: decision, perception, plan, loop (default "
                       "data/marathon.yaml)");
  marathon->add_option("--video", run.video, "Also write an MJPEG AVI: top view + camera view");
  marathon->add_flag("--strict", run.strict, "Treat a breach of the marathon laws as an error");
  marathon
      ->add_option("--randomize", run.randomize,
                   "Randomised world K (default 0: the nominal world; docs/simulator.md)")
      ->check(world_index());
  marathon
      ->add_option("--perception-ms", run.perception_ms,
                   "Simulated time from a frame to its perception's result, ms (default 60: "
                   "the HIT-2's ARM9 board)")
      ->check(stride::host::FiniteRange(0.0, 2000.0));
  marathon->add_option("--faults", run.faults,
                       "Inject seeded faults, e.g. frame_drop=0.05,servo_corrupt=0.01 "
                       "(docs/simulator.md \"Faults\"; default none)");
  marathon->add_flag("--auto-colors", run.auto_colors,
                     "Calibrate the colours from the standing robot's first frames before the "
                     "start (--colors then gives the lambda table and unseen marker colours)");
  args->tuning.add(*marathon, run);
  args->world.add(*marathon);
  marathon->callback([args, &result] {
    MarathonOptions options = args->run;
    if (options.motions.empty())
      options.motions = stride::host::default_motion_library(options.robot);
    args->tuning.apply(options);
    options.world = args->world.apply(options.world);
    options.track = Track::with_laps(options.track, args->laps);
    options.progress = isatty(STDERR_FILENO) != 0;
    const MarathonResult r = run_marathon(options);
    print_warnings(r.track_warnings);
    std::cout << summary_json(r) << std::endl;
    result = r.finished ? stride::host::kExitDone : stride::host::kExitUnfinished;
  });
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Stride simulator: the HIT-2 in ODE", "stride-sim"};
  app.require_subcommand(1);
  int result = 0;
  add_stand(app, result);
  add_motion(app, result);
  add_compare(app, result);
  add_render(app, result);
  add_track(app, result);
  add_marathon(app, result);
  if (const int code = stride::host::run_tool(app, argc, argv); code != 0) return code;
  return result;
}
