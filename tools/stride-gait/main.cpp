// stride-gait: builds a motion library (data/motions/hit2.yaml with --chained, hit2_standing.yaml
// without) from the robot's URDF with the ZMP preview-control pattern generator of the core, and
// checks a library's motions.
#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "multibody.h"
#include "stride/gait/basic_motions.h"
#include "stride/gait/keyframe_player.h"
#include "stride/host/cli.h"
#include "stride/host/data_dir.h"
#include "stride/host/joint_map.h"
#include "stride/host/motion_library.h"
#include "stride/host/robot_defaults.h"
#include "stride/host/robot_model_urdf.h"
#include "stride/host/urdf_reader.h"
#include "stride/math/se2.h"

namespace {

using namespace stride;
using namespace stride::gait;

using math::kPi;

struct Options {
  std::string robot = stride::host::data_path("robots/hit2.urdf");
  bool fixture = false;
  std::string out;  // required: generate never writes over a library unasked
  GaitParams gait;
  LibraryParams library;
  float turn_deg = 20.0f;
  bool foot_separation_given = false;  // else the feet stand below the hips
  bool chained = false;                // the chained library (walks hand over walking)
};

// The core's last reported error, to name what failed.
const char* g_core_error = "";

double rounded(float value) { return std::round(static_cast<double>(value) * 1e6) / 1e6; }

void generate(Options o) {
  const RobotModel model = o.fixture ? hit2_fixture() : host::load_robot_model_urdf(o.robot);
  o.library.turn_rad = o.turn_deg * kPi / 180.0f;
  if (!o.foot_separation_given) o.gait.foot_separation_m = 2.0f * model.leg.hip_y_m;
  const float height_m = com_height_m(model, o.gait);
  PreviewGains gains;
  const auto preview_steps =
      static_cast<std::size_t>(std::lround(o.gait.preview_time_s / o.gait.control_period_s));
  if (!ok(compute_preview_gains(o.gait.control_period_s, height_m, o.gait.zmp_weight,
                                o.gait.jerk_weight, preview_steps, gains))) {
    throw host::Error("--preview-time: preview gains cannot be computed for these values");
  }
  auto library = std::make_unique<MotionLibrary>();
  auto scratch = std::make_unique<LibraryScratch>();
  std::vector<BasicMotion> order;  // the library's motions
  std::vector<MotionReport> reports;
  std::size_t failed = 0;
  set_error_hook([](Status, const char* where) { g_core_error = where; });
  Status status = Status::kOk;
  WalkingHandover handover;
  if (o.chained) {
    std::array<MotionReport, kNumChainedMotions> built{};
    status = walking_handover(model, o.gait, gains, o.library.step_length_m, handover);
    if (ok(status)) {
      status =
          build_chained_library(model, o.gait, o.library, gains, *scratch, *library, built, failed);
    }
    order.assign(kChainedMotions.begin(), kChainedMotions.end());
    reports.assign(built.begin(), built.end());
  } else {
    std::array<MotionReport, kNumBasicMotions> built{};
    status =
        build_motion_library(model, o.gait, o.library, gains, *scratch, *library, built, failed);
    for (std::size_t i = 0; i < kNumBasicMotions; ++i) order.push_back(static_cast<BasicMotion>(i));
    reports.assign(built.begin(), built.end());
  }
  if (!ok(status)) {
    const std::string name = failed < order.size() ? basic_motion_name(order[failed]) : "?";
    throw host::Error(
        "motion '" + name + "': " + to_string(status) + " (" + g_core_error +
        "; reach, a joint limit, the servo speed, the feet's distance or the ZMP margin); use "
        "smaller steps or longer --step-time");
  }
  // The library is for the URDF's robot, by its <robot name>.
  const std::string robot_name = o.fixture ? "hit2" : host::read_urdf(o.robot).name;
  if (!ok(set_name(library->robot, robot_name.c_str()))) {
    throw host::Error(o.robot + ": robot name '" + robot_name + "' is empty or longer than " +
                      std::to_string(kMaxNameLength) + " characters");
  }
  std::unique_ptr<host::MassModel> mass;
  if (!o.fixture) mass = std::make_unique<host::MassModel>(o.robot);
  nlohmann::json motions = nlohmann::json::array();
  double forward_speed = 0.0;
  for (std::size_t i = 0; i < library->count; ++i) {
    const Motion& motion = library->motions[i];
    nlohmann::json multibody = nullptr;
    if (mass) {  // re-plan the (deterministic) pattern for the multi-body second opinion
      const BasicMotion basic = order[i];
      const GaitParams gait = basic_motion_gait(basic, o.library, o.gait);
      if (ok(plan_basic_motion(model, o.gait, o.library, gains, basic,
                               o.chained ? &handover : nullptr, scratch->pattern))) {
        multibody = rounded(static_cast<float>(
            host::multibody_zmp_margin(*mass, model, scratch->pattern, gait, motion)));
      }
    }
    const Displacement& d = motion.displacement;
    if (name_equals(motion.name, "forward")) forward_speed = d.dx_m / motion.duration_s;
    motions.push_back({{"name", motion.name.data()},
                       {"duration_s", rounded(motion.duration_s)},
                       {"dx", rounded(d.dx_m)},
                       {"dy", rounded(d.dy_m)},
                       {"dtheta_deg", rounded(d.dtheta_rad * 180.0f / kPi)},
                       {"keyframes", motion.keyframe_count},
                       {"zmp_margin_m", rounded(reports[i].zmp_margin_m)},
                       {"multibody_zmp_margin_m", multibody},
                       {"peak_speed_fraction", rounded(reports[i].peak_speed_fraction)},
                       {"joint_limit_gap_rad", rounded(reports[i].worst_limit_gap_rad)},
                       {"sole_clearance_m", rounded(reports[i].sole_clearance_m)},
                       {"energy", nullptr}});
  }
  host::save_motion_library(o.out, *library);
  nlohmann::json out = {{"robot", o.fixture ? std::string("fixture") : o.robot},
                        {"out", o.out},
                        {"com_height_m", rounded(height_m)},
                        {"mass_kg", rounded(model.mass_kg)},
                        {"forward_speed_m_s", std::round(forward_speed * 1e4) / 1e4},
                        {"motions", motions}};
  if (o.chained) {
    out["handover"] = {
        {"step_length_m", rounded(handover.step_length_m)},
        {"com_m", {rounded(handover.com_x_m), rounded(handover.com_y_m)}},
        {"com_velocity_m_s", {rounded(handover.com_vx_m_s), rounded(handover.com_vy_m_s)}},
        {"com_acceleration_m_s2", {rounded(handover.com_ax_m_s2), rounded(handover.com_ay_m_s2)}}};
  }
  host::print_json(out);
}

// The least clearance between the soles over a motion's keyframes, with the keyframe where it
// is: both legs' forward kinematics in the (level) pelvis frame, the soles' rectangles at their
// yaw in the ground plane (footsteps.h).
float keyframe_sole_clearance_m(const RobotModel& model, const Motion& motion, std::size_t& at) {
  float least = 1e9f;
  for (std::size_t k = 0; k < motion.keyframe_count; ++k) {
    std::array<Footstep, 2> feet{};
    for (Side side : {Side::kRight, Side::kLeft}) {
      LegAngles leg{};
      for (std::size_t i = 0; i < leg.size(); ++i) {
        leg[i] = motion.keyframes[k].angle_rad[first_leg_joint(side) + i];
      }
      const FootPose pose = leg_forward(model.leg, side, leg);
      feet[side == Side::kLeft ? 1 : 0] =
          Footstep{side, pose.sole_m.x(), pose.sole_m.y(),
                   std::atan2(pose.rotation(1, 0), pose.rotation(0, 0))};
    }
    const float clearance = sole_clearance_m(feet[0], feet[1], sole_size(model.leg));
    if (clearance < least) {
      least = clearance;
      at = k;
    }
  }
  return least;
}

// Checks a library against a robot: joint limits, servo speed when played at 100 Hz, the soles'
// clearance (the gait's, less what sampling at the keyframes and the IK's rounding take), and
// the required motions; prints each motion's numbers. Exit 1 (one line) on the first breach.
void check(const std::string& library_path, const std::string& robot_path, bool fixture) {
  const RobotModel model = fixture ? hit2_fixture() : host::load_robot_model_urdf(robot_path);
  const auto library = host::load_motion_library(library_path);
  if (!fixture) {
    host::check_library_robot(*library, library_path, model, host::read_urdf(robot_path).name,
                              robot_path);
  }
  nlohmann::json motions = nlohmann::json::array();
  for (std::size_t i = 0; i < library->count; ++i) {
    const Motion& motion = library->motions[i];
    const std::string name = motion.name.data();
    for (std::size_t k = 0; k < motion.keyframe_count; ++k) {
      for (std::size_t j = 0; j < kNumJoints; ++j) {
        const float q = motion.keyframes[k].angle_rad[j];
        if (!(q >= model.lower_rad[j] && q <= model.upper_rad[j])) {
          throw host::Error(library_path + ": motion '" + name + "' keyframe " + std::to_string(k) +
                            ": " + kJointNames[j] + " = " + std::to_string(q) +
                            " rad is outside its limits");
        }
      }
    }
    KeyframePlayer player(model, PlayerParams{});
    player.reset(motion.keyframes[0].angle_rad);
    if (!ok(player.play_now(motion))) {
      throw host::Error(library_path + ": motion '" + name + "' is invalid");
    }
    JointArray<float> q{};
    while (player.busy()) player.tick(q);
    if (player.speed_limited_ticks() > 0) {
      throw host::Error(library_path + ": motion '" + name + "' asks more than the servo " +
                        "speed in " + std::to_string(player.speed_limited_ticks()) + " ticks");
    }
    std::size_t tightest = 0;
    const float clearance = keyframe_sole_clearance_m(model, motion, tightest);
    const float needed = FootDistanceLimits{}.clearance_m - 1e-4f;
    if (!(clearance >= needed)) {
      throw host::Error(library_path + ": motion '" + name + "' keyframe " +
                        std::to_string(tightest) + ": the soles are " + std::to_string(clearance) +
                        " m apart (at least " + std::to_string(needed) + " m)");
    }
    const Displacement& d = motion.displacement;
    motions.push_back({{"name", name},
                       {"duration_s", rounded(motion.duration_s)},
                       {"dx", rounded(d.dx_m)},
                       {"dy", rounded(d.dy_m)},
                       {"dtheta_deg", rounded(d.dtheta_rad * 180.0f / kPi)},
                       {"keyframes", motion.keyframe_count},
                       {"sole_clearance_m", rounded(clearance)},
                       {"energy", motion.has_energy ? nlohmann::json(rounded(motion.energy))
                                                    : nlohmann::json(nullptr)}});
  }
  nlohmann::json missing = nlohmann::json::array();
  for (const char* name : {"forward", "backward", "left", "right", "turn_left", "turn_right"}) {
    if (find_motion(*library, name) == nullptr) missing.push_back(name);
  }
  if (!missing.empty()) {
    throw host::Error(library_path + ": missing motions " + missing.dump());
  }
  const Motion* forward = find_motion(*library, "forward");
  host::print_json({{"library", library_path},
                    {"robot", library->robot.data()},
                    {"ok", true},
                    {"forward_speed_m_s",
                     std::round(forward->displacement.dx_m / forward->duration_s * 1e4) / 1e4},
                    {"motions", motions}});
}

// The robot file's gait defaults (robot_defaults.h) as the values of the flags of `generate`
// that the command line did not give, checked as the flags are.
void apply_robot_gait_defaults(CLI::App& generate, const std::string& robot) {
  const std::string where = host::robot_file_path(robot);
  for (const auto& [flag, value] : host::robot_gait_defaults(robot)) {
    CLI::Option* option = generate.get_option_no_throw("--" + flag);
    if (option == nullptr || option->get_expected_max() == 0 || option->get_name() == "--robot" ||
        option->get_name() == "--out") {
      throw host::Error(where + ": gait." + flag + ": not a value flag of stride-gait generate");
    }
    if (option->count() > 0) continue;
    try {
      option->add_result(value);
      option->run_callback();
    } catch (const CLI::Error& e) {
      throw host::Error(where + ": gait." + flag + ": " + e.what());
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"stride-gait: the HIT-2 motion library (ZMP preview-control walking patterns)",
               "stride-gait"};
  app.require_subcommand(1);
  Options o;
  CLI::App* gen = app.add_subcommand("generate", "build the motion library from the URDF");
  gen->add_option("--robot", o.robot,
                  "URDF of the robot; the gait section of its robot file gives the flags not "
                  "given here")
      ->check(CLI::ExistingFile);
  gen->add_flag("--fixture", o.fixture, "use the built-in HIT-2 numbers instead of a URDF");
  gen->add_option("--out", o.out, "motion library to write")->required();
  gen->add_option("--step-length", o.library.step_length_m, "forward/curve step length, m")
      ->check(stride::host::FiniteRange(0.001f, 0.12f));
  gen->add_option("--forward-steps", o.library.forward_steps, "steps of forward and curve motions")
      ->check(CLI::Range(std::size_t{2}, std::size_t{16}));
  gen->add_option("--long-steps", o.library.long_steps, "steps of forward_long and the long curves")
      ->check(CLI::Range(std::size_t{2}, std::size_t{16}));
  gen->add_option("--back-step", o.library.back_step_m, "backward step length, m")
      ->check(stride::host::FiniteRange(0.001f, 0.08f));
  gen->add_option("--side-step", o.library.side_step_m, "left/right step, m")
      ->check(stride::host::FiniteRange(0.001f, 0.06f));
  gen->add_option("--turn-deg", o.turn_deg, "turn of turn_left/turn_right, deg")
      ->check(stride::host::FiniteRange(1.0f, 45.0f));
  gen->add_option("--turn-walk-step", o.library.turn_walk_step_m,
                  "stride of turn_left_walk / turn_right_walk (--chained), m")
      ->check(stride::host::FiniteRange(0.0f, 0.08f));
  gen->add_option("--curve-radius", o.library.curve_radius_m, "radius of the curve motions, m")
      ->check(stride::host::FiniteRange(0.3f, 10.0f));
  gen->add_option("--veer-radius", o.library.veer_radius_m,
                  "radius of veer_left_long / veer_right_long, m")
      ->check(stride::host::FiniteRange(1.0f, 50.0f));
  gen->add_option("--step-time", o.gait.step_time_s, "one step, s")
      ->check(stride::host::FiniteRange(0.2f, 1.5f));
  gen->add_option("--double-support", o.gait.double_support_ratio, "double-support fraction")
      ->check(stride::host::FiniteRange(0.05f, 0.9f));
  gen->add_option("--step-height", o.gait.step_height_m, "swing-foot lift, m")
      ->check(stride::host::FiniteRange(0.0f, 0.06f));
  gen->add_option("--swing-lift", o.gait.swing_lift_fraction,
                  "fraction of single support at each end of a swing without travel")
      ->check(stride::host::FiniteRange(0.0f, 0.4f));
  gen->add_option("--start-time", o.gait.start_time_s, "first double support, s")
      ->check(stride::host::FiniteRange(0.05f, 2.0f));
  gen->add_option("--settle-time", o.gait.settle_time_s, "last double support, s")
      ->check(stride::host::FiniteRange(0.05f, 2.0f));
  CLI::Option* foot_separation =
      gen->add_option("--foot-separation", o.gait.foot_separation_m,
                      "feet centre to centre, m (default: the hips' spacing)")
          ->check(stride::host::FiniteRange(0.06f, 0.12f));
  gen->add_option("--speed-margin", o.gait.speed_margin, "fraction of the servo speed allowed")
      ->check(stride::host::FiniteRange(0.1f, 1.0f));
  gen->add_option("--zmp-outward", o.gait.zmp_outward_m,
                  "ZMP reference moved outward under a stance foot, m")
      ->check(stride::host::FiniteRange(0.0f, 0.03f));
  gen->add_option("--step-double-support", o.library.step_double_support_ratio,
                  "double-support fraction of the two-step motions")
      ->check(stride::host::FiniteRange(0.05f, 0.9f));
  gen->add_option("--step-zmp-outward", o.library.step_zmp_outward_m,
                  "ZMP outward shift of the two-step motions, m")
      ->check(stride::host::FiniteRange(0.0f, 0.03f));
  gen->add_option("--zmp-weight", o.gait.zmp_weight, "ZMP preview weight q")
      ->check(stride::host::FiniteRange(1e-6f, 1e6f));
  gen->add_option("--jerk-weight", o.gait.jerk_weight, "ZMP preview jerk weight r")
      ->check(stride::host::FiniteRange(1e-12f, 1.0f));
  gen->add_option("--pelvis-height", o.gait.pelvis_height_m, "pelvis above the floor, m")
      ->check(stride::host::FiniteRange(0.15f, 0.265f));
  gen->add_option("--neck-pitch", o.gait.neck_pitch_rad, "camera tilt down, rad")
      ->check(stride::host::FiniteRange(-0.4f, 1.3f));
  gen->add_option("--short-step", o.library.short_step_m, "step_forward length, m")
      ->check(stride::host::FiniteRange(0.001f, 0.08f));
  gen->add_option("--short-steps", o.library.short_steps, "steps of forward_short")
      ->check(CLI::Range(std::size_t{2}, std::size_t{16}));
  gen->add_flag("--chained", o.chained,
                "the chained library: walks begin and end walking, with walk_start and walk_stop");
  gen->callback([&]() {
    if (!o.fixture) apply_robot_gait_defaults(*gen, o.robot);
    o.foot_separation_given = foot_separation->count() > 0;
    generate(o);
  });
  std::string library_path;
  CLI::App* chk = app.add_subcommand("check", "check a motion library against the robot");
  chk->add_option("--library", library_path,
                  "motion library to check (default data/motions/NAME.yaml for --robot "
                  "NAME.urdf)");
  chk->add_option("--robot", o.robot, "URDF of the robot")->check(CLI::ExistingFile);
  chk->add_flag("--fixture", o.fixture, "use the built-in HIT-2 numbers instead of a URDF");
  chk->callback([&]() {
    if (library_path.empty()) library_path = host::default_motion_library(o.robot);
    check(library_path, o.robot, o.fixture);
  });
  return stride::host::run_tool(app, argc, argv);
}
