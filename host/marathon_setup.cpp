#include "stride/host/marathon_setup.h"

#include <algorithm>
#include <cmath>

#include "stride/host/error.h"
#include "stride/host/motion_library.h"

namespace stride::host {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kLookaheadM = 0.5f;
constexpr float kLookaheadOpenM = 0.8f;
constexpr float kMarkerSightM = 0.30f;

// The intent each library motion name carries out.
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

}  // namespace

MarathonLibrary load_marathon_library(const std::string& path) {
  MarathonLibrary lib;
  lib.motions = load_motion_library(path);
  for (std::size_t k = 0; k < lib.motions->count; ++k) {
    lib.energies = lib.energies || lib.motions->motions[k].has_energy;
  }
  for (std::size_t k = 0; k < lib.motions->count; ++k) {
    const gait::Motion& m = lib.motions->motions[k];
    if (lib.energies && !m.has_energy) continue;
    // The planner plans with what the motion really does, where that has been measured.
    const gait::Displacement& d = m.has_measured ? m.measured : m.displacement;
    lib.table.push_back(
        {d.dx_m, d.dy_m, d.dtheta_rad, m.duration_s, lib.energies ? m.energy : m.duration_s});
    lib.library_index.push_back(k);
  }
  if (lib.table.empty()) throw Error(path + ": has no motions");
  return lib;
}

decision::ControllerConfig make_marathon_controller(const MarathonLibrary& lib, bool use_planner,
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
    throw Error(path + ": has no (measured) 'forward' motion");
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
  // Aim at the far end of the line in view: the head camera sees the floor from about 0.11 to
  // 0.49 m ahead. Nearer (one forward motion, 0.37 m) the 12 deg tolerance let a curve gait
  // that lags the bend be chosen cycle after cycle, and the robot drifted out of the circle
  // (76 s); at 0.5 m it is 64 s on the circle. A line that runs on out of view is aimed at
  // 0.8 m along its arc, where the long motions (0.82 m straight, 0.75 m on a 1 m radius) end:
  // the circle in 51-59 s on light seeds 0-9. A line ending in view is closed in on until a
  // gap's marker past its end would be 0.3 m ahead, mid-view.
  config.decision.lookahead_m = kLookaheadM;
  config.decision.lookahead_open_m = kLookaheadOpenM;
  config.decision.marker_sight_m = kMarkerSightM;
  // The goal is met within 8 cm and 6 deg: it is looked at again after one motion, and a
  // 5 cm tolerance bought side-steps (1.7 s for 4 cm) the next look would not have needed;
  // with 12 deg, a veer (7 deg) met a goal straight ahead as well as forward_long did and was
  // taken for its slightly lower energy, and the robot wove. Circle 55.7-59.9 s -> 45.5-47.4 s,
  // hurocup lap 265 s -> 264 s (33 of 34 runs).
  config.plan.pos_tol_m = 0.08f;
  config.plan.angle_tol_rad = static_cast<float>(6.0 * kPi / 180.0);
  return config;
}

std::unique_ptr<MarathonVision> make_marathon_vision(const std::string& colors_path,
                                                     const vision::CameraIntrinsics& intrinsics,
                                                     const vision::CameraPose& camera,
                                                     bool detect_markers,
                                                     const std::string& camera_path) {
  auto vision_setup = std::make_unique<MarathonVision>();
  MarathonVision& v = *vision_setup;
  v.colors = load_color_config(colors_path);
  v.table = std::make_unique<vision::ColorTable>();
  const std::size_t line_color = v.colors.index_of("line", "--colors");
  if (vision::build_color_table(v.colors.config, *v.table) != Status::kOk) {
    throw Error(colors_path + ": colour configuration rejected by the core");
  }
  decision::PerceptionConfig& p = v.perception;
  p.table = v.table.get();
  p.colors = &v.colors.config;
  p.line_color = static_cast<std::uint8_t>(line_color);
  p.intrinsics = intrinsics;
  p.camera = camera;
  p.detect_markers = detect_markers;
  if (detect_markers) {
    p.marker.dark_color = static_cast<std::uint8_t>(v.colors.index_of("marker_dark", "--colors"));
    p.marker.light_color = static_cast<std::uint8_t>(v.colors.index_of("marker_light", "--colors"));
  }
  if (decision::validate(p) != Status::kOk) {
    throw Error(camera_path + ": camera model unusable for the line perception");
  }
  return vision_setup;
}

marathon::MarathonLoopConfig make_marathon_loop_config(const MarathonLibrary& lib,
                                                  const decision::ControllerConfig& controller,
                                                  const MarathonVision& vision,
                                                  float control_period_s,
                                                  const std::string& motions_path) {
  marathon::MarathonLoopConfig config;
  config.controller = controller;
  config.perception = vision.perception;
  config.table = planner::MotionTable{lib.table.data(), lib.table.size()};
  if (lib.table.size() > config.motions.size()) {
    throw Error(motions_path + ": more motions than the core's table holds");
  }
  for (std::size_t k = 0; k < lib.table.size(); ++k) {
    config.motions[k] = &lib.motion(static_cast<std::int16_t>(k));
  }
  config.player.control_period_s = control_period_s;
  return config;
}

}  // namespace stride::host
