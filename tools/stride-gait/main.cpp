// stride-gait: builds the motion library (data/motions/hit2.yaml) from the robot's URDF with
// the ZMP preview-control pattern generator of the core, and checks a library's motions.
#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli.h"
#include "motion_library.h"
#include "robot_model_urdf.h"
#include "stride/gait/walking_pattern.h"

namespace {

using namespace stride;
using namespace stride::gait;

constexpr float kPi = 3.14159265f;

struct Options {
  std::string robot = "data/robots/hit2.urdf";
  bool fixture = false;
  std::string out = "data/motions/hit2.yaml";
  GaitParams gait;
  float step_length_m = 0.065f;
  int forward_steps = 7;
  float back_step_m = 0.04f;
  int backward_steps = 4;
  float side_step_m = 0.04f;
  float turn_deg = 20.0f;
  float curve_radius_m = 1.0f;
  float short_step_m = 0.04f;
};

struct Spec {
  std::string name;
  Side first_swing;
  std::vector<StepCommand> steps;
};

std::vector<Spec> motion_specs(const Options& o) {
  const float w = o.gait.foot_separation_m;
  std::vector<Spec> specs;
  auto straight = [&](const std::string& name, float s, int n) {
    Spec spec{name, Side::kLeft, {}};
    for (int i = 0; i < n; ++i) spec.steps.push_back({i + 1 < n ? s : 0.0f, w, 0.0f});
    specs.push_back(spec);
  };
  straight("forward", o.step_length_m, o.forward_steps);
  straight("backward", -o.back_step_m, o.backward_steps);
  // Side steps: the leading foot opens the stance, the other closes it.
  specs.push_back({"left", Side::kLeft, {{0.0f, w + o.side_step_m, 0.0f}, {0.0f, w, 0.0f}}});
  specs.push_back({"right", Side::kRight, {{0.0f, w + o.side_step_m, 0.0f}, {0.0f, w, 0.0f}}});
  // Turning in place about the feet's midpoint (eq. 5): the leading foot turns, the other
  // follows parallel to it.
  const float th = o.turn_deg * kPi / 180.0f;
  const StepCommand open{-0.5f * w * std::sin(th), 0.5f * w * (1.0f + std::cos(th)), th};
  specs.push_back({"turn_left", Side::kLeft, {open, {0.0f, w, 0.0f}}});
  specs.push_back({"turn_right", Side::kRight, {{open.s_x_m, open.s_y_m, -th}, {0.0f, w, 0.0f}}});
  // Curves: forward steps whose heading turns by step/R per step (an arc of radius R).
  auto curve = [&](const std::string& name, float sign) {
    const float s = o.step_length_m;
    const int n = o.forward_steps;
    const float dth = sign * s / o.curve_radius_m;
    Spec spec{name, sign > 0.0f ? Side::kLeft : Side::kRight, {}};
    for (int i = 0; i < n; ++i) {
      const bool last = i + 1 == n;
      spec.steps.push_back({last ? 0.0f : s, w, last ? 0.0f : dth});
    }
    specs.push_back(spec);
  };
  curve("curve_left", 1.0f);
  curve("curve_right", -1.0f);
  straight("step_forward", o.short_step_m, 2);  // a short step for fine positioning
  return specs;
}

void generate(const Options& o) {
  const RobotModel model = o.fixture ? hit2_fixture() : host::load_robot_model_urdf(o.robot);
  const float height_m = com_height_m(model, o.gait);
  PreviewGains gains;
  const auto preview_steps =
      static_cast<std::size_t>(std::lround(o.gait.preview_time_s / o.gait.control_period_s));
  if (!ok(compute_preview_gains(o.gait.control_period_s, height_m, o.gait.zmp_weight,
                                o.gait.jerk_weight, preview_steps, gains))) {
    throw host::UsageError("--preview-time: preview gains cannot be computed for these values");
  }
  auto library = std::make_unique<MotionLibrary>();
  (void)set_name(library->robot, "hit2");
  nlohmann::json motions = nlohmann::json::array();
  double forward_speed = 0.0;
  for (const Spec& spec : motion_specs(o)) {
    auto pattern = std::make_unique<WalkingPattern>();
    Status status = plan_walk(model, o.gait, gains, spec.first_swing, spec.steps.data(),
                              spec.steps.size(), *pattern);
    if (!ok(status)) {
      throw host::UsageError("motion '" + spec.name + "': pattern failed (" + to_string(status) +
                             "); check the step and timing flags");
    }
    auto motion = std::make_unique<Motion>();
    MotionReport report;
    status = pattern_to_motion(model, o.gait, *pattern, spec.name.c_str(), *motion, report);
    if (!ok(status)) {
      throw host::UsageError("motion '" + spec.name + "': " + to_string(status) +
                             " (a joint limit, reach or servo speed); reduce steps or slow down");
    }
    if (report.zmp_margin_m <= 0.0f) {
      throw host::UsageError("motion '" + spec.name + "': ZMP leaves the support polygon");
    }
    if (!ok(add_motion(*library, *motion))) throw host::UsageError("library full");
    const Displacement& d = motion->displacement;
    if (spec.name == "forward") forward_speed = d.dx_m / motion->duration_s;
    motions.push_back({{"name", spec.name},
                       {"duration_s", motion->duration_s},
                       {"dx", d.dx_m},
                       {"dy", d.dy_m},
                       {"dtheta_deg", d.dtheta_rad * 180.0f / kPi},
                       {"steps", spec.steps.size()},
                       {"keyframes", motion->keyframe_count},
                       {"zmp_margin_m", report.zmp_margin_m},
                       {"peak_speed_fraction", report.peak_speed_fraction},
                       {"joint_limit_gap_rad", report.worst_limit_gap_rad},
                       {"clipped_steps", pattern->clipped_steps}});
  }
  host::save_motion_library(o.out, *library);
  host::print_json({{"robot", o.fixture ? std::string("fixture") : o.robot},
                    {"out", o.out},
                    {"com_height_m", height_m},
                    {"mass_kg", model.mass_kg},
                    {"forward_speed_m_s", forward_speed},
                    {"motions", motions}});
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"stride-gait: the HIT-2 motion library (ZMP preview-control walking patterns)",
               "stride-gait"};
  app.require_subcommand(1);
  Options o;
  CLI::App* gen = app.add_subcommand("generate", "build the motion library from the URDF");
  gen->add_option("--robot", o.robot, "URDF of the robot")->check(CLI::ExistingFile);
  gen->add_flag("--fixture", o.fixture, "use the built-in HIT-2 numbers instead of a URDF");
  gen->add_option("--out", o.out, "motion library to write");
  gen->add_option("--step-length", o.step_length_m, "forward/curve step length, m")
      ->check(CLI::Range(0.0f, 0.12f));
  gen->add_option("--forward-steps", o.forward_steps, "steps of forward and curve motions")
      ->check(CLI::Range(2, 12));
  gen->add_option("--back-step", o.back_step_m, "backward step length, m")
      ->check(CLI::Range(0.0f, 0.08f));
  gen->add_option("--side-step", o.side_step_m, "left/right step, m")
      ->check(CLI::Range(0.0f, 0.06f));
  gen->add_option("--turn-deg", o.turn_deg, "turn of turn_left/turn_right, deg")
      ->check(CLI::Range(0.0f, 45.0f));
  gen->add_option("--curve-radius", o.curve_radius_m, "radius of the curve motions, m")
      ->check(CLI::Range(0.3f, 10.0f));
  gen->add_option("--step-time", o.gait.step_time_s, "one step, s")->check(CLI::Range(0.2f, 1.5f));
  gen->add_option("--double-support", o.gait.double_support_ratio, "double-support fraction")
      ->check(CLI::Range(0.05f, 0.9f));
  gen->add_option("--step-height", o.gait.step_height_m, "swing-foot lift, m")
      ->check(CLI::Range(0.0f, 0.06f));
  gen->add_option("--pelvis-height", o.gait.pelvis_height_m, "pelvis above the floor, m")
      ->check(CLI::Range(0.15f, 0.265f));
  gen->add_option("--neck-pitch", o.gait.neck_pitch_rad, "camera tilt down, rad")
      ->check(CLI::Range(-0.4f, 1.3f));
  gen->callback([&]() { generate(o); });
  return stride::host::run_tool(app, argc, argv);
}
