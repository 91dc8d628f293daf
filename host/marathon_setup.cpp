#include "stride/host/marathon_setup.h"

#include <algorithm>
#include <cmath>

#include "stride/host/error.h"
#include "stride/host/motion_library.h"
#include "stride/math/se2.h"

namespace stride::host {

MarathonLibrary load_marathon_library(const std::string& path) {
  MarathonLibrary lib;
  lib.motions = load_motion_library(path);
  for (std::size_t k = 0; k < lib.motions->count; ++k) {
    lib.energies = lib.energies || lib.motions->motions[k].has_energy;
  }
  lib.walk_start = find_chain_motion(*lib.motions, gait::Chain::kStart, path);
  lib.walk_stop = find_chain_motion(*lib.motions, gait::Chain::kStop, path);
  // The planner's cost: measured energies, else durations.
  const auto cost = [&](const gait::Motion& m) { return lib.energies ? m.energy : m.duration_s; };
  bool walks = false;
  for (std::size_t k = 0; k < lib.motions->count; ++k) {
    const gait::Motion& m = lib.motions->motions[k];
    if (&m == lib.walk_start || &m == lib.walk_stop) continue;  // the loop's, not the planner's
    if (lib.energies && !m.has_energy) continue;
    walks = walks || m.chain == gait::Chain::kWalk;
    // The planner plans with what the motion really does, where that has been measured.
    const gait::Displacement& d = m.has_measured ? m.measured : m.displacement;
    lib.table.push_back({d.dx_m, d.dy_m, d.dtheta_rad, m.duration_s, cost(m)});
    lib.library_index.push_back(k);
  }
  if (lib.table.empty()) throw Error(path + ": has no motions");
  if (walks && (lib.walk_start == nullptr || lib.walk_stop == nullptr)) {
    throw Error(path + ": has walks ('chain: walk') but no " +
                (lib.walk_start == nullptr ? "'chain: start'" : "'chain: stop'") + " motion");
  }
  if (walks) {
    // Among walks a standing motion is played between walk_stop and walk_start: it costs theirs
    // too, or the planner would stop the robot for a cheap correction at every look.
    const float bridges = cost(*lib.walk_stop) + cost(*lib.walk_start);
    for (std::size_t entry = 0; entry < lib.table.size(); ++entry) {
      if (lib.motions->motions[lib.library_index[entry]].chain == gait::Chain::kStand) {
        lib.table[entry].energy += bridges;
      }
    }
  }
  return lib;
}

IntentMotions map_intents(const MarathonLibrary& lib, const std::string& path) {
  IntentMotions slot;
  slot.fill(decision::kNoMotion);
  for (std::size_t intent = 0; intent < slot.size(); ++intent) {
    const char* name = decision::intent_motion_name(static_cast<decision::Intent>(intent));
    if (name == nullptr) continue;
    for (std::size_t entry = 0; entry < lib.table.size(); ++entry) {
      if (gait::name_equals(lib.motion(static_cast<std::int16_t>(entry)).name, name)) {
        slot[intent] = static_cast<std::int16_t>(entry);
      }
    }
  }
  // Without curve steps the turns stand in for them.
  const auto at = [](decision::Intent i) { return static_cast<std::size_t>(i); };
  if (slot[at(decision::Intent::kCurveLeft)] == decision::kNoMotion) {
    slot[at(decision::Intent::kCurveLeft)] = slot[at(decision::Intent::kTurnLeft)];
  }
  if (slot[at(decision::Intent::kCurveRight)] == decision::kNoMotion) {
    slot[at(decision::Intent::kCurveRight)] = slot[at(decision::Intent::kTurnRight)];
  }
  if (slot[at(decision::Intent::kForward)] == decision::kNoMotion) {
    throw Error(path + ": has no (measured) 'forward' motion");
  }
  return slot;
}

decision::MotionSteps derive_motion_steps(const MarathonLibrary& lib, const IntentMotions& intents,
                                          float search_angle_rad) {
  const auto motion_of = [&](decision::Intent intent) -> const planner::BasicMotion* {
    const std::int16_t entry = intents[static_cast<std::size_t>(intent)];
    return entry == decision::kNoMotion ? nullptr : &lib.table[static_cast<std::size_t>(entry)];
  };
  decision::MotionSteps steps;
  if (const planner::BasicMotion* forward = motion_of(decision::Intent::kForward)) {
    steps.forward_step_m = std::max(0.01f, forward->dx_m);
  }
  if (const planner::BasicMotion* side = motion_of(decision::Intent::kSideLeft)) {
    steps.side_step_m = std::max(0.005f, std::fabs(side->dy_m));
  }
  const planner::BasicMotion* back = motion_of(decision::Intent::kStepBack);
  steps.step_back_m = back != nullptr ? std::clamp(-back->dx_m, 0.0f, 1.0f) : 0.0f;
  const planner::BasicMotion* turn = motion_of(decision::Intent::kTurnLeft);
  const double dtheta = turn != nullptr ? std::fabs(static_cast<double>(turn->dtheta_rad)) : 0.0;
  if (dtheta > 0.01) {
    const double quarter_turn_rad = 0.5 * math::kPiDouble;
    steps.gap_turn_cycles = static_cast<std::uint16_t>(std::lround(quarter_turn_rad / dtheta));
    steps.search_cycles_max = static_cast<std::uint16_t>(
        std::max(1L, std::lround(static_cast<double>(search_angle_rad) / dtheta)));
  }
  return steps;
}

decision::ControllerConfig make_marathon_controller(const MarathonLibrary& lib,
                                                    const marathon::MarathonParams& params,
                                                    const std::string& path) {
  decision::ControllerConfig config;
  config.intent_motion = map_intents(lib, path);
  config.decision = params.decision;
  config.decision.steps =
      derive_motion_steps(lib, config.intent_motion, params.decision.search_angle_rad);
  config.plan = params.plan;
  return config;
}

const gait::Motion& start_motion(const MarathonLibrary& lib,
                                 const decision::ControllerConfig& controller) {
  const gait::Motion& forward =
      lib.motion(controller.intent_motion[static_cast<std::size_t>(decision::Intent::kForward)]);
  return gait::begins_walking(forward.chain) && lib.walk_start != nullptr ? *lib.walk_start
                                                                          : forward;
}

std::unique_ptr<MarathonVision> make_marathon_vision(const std::string& colors_path,
                                                     const vision::CameraIntrinsics& intrinsics,
                                                     const vision::CameraPose& camera,
                                                     bool detect_markers,
                                                     const decision::PerceptionParams& params,
                                                     const std::string& camera_path) {
  auto vision_setup = std::make_unique<MarathonVision>();
  MarathonVision& v = *vision_setup;
  v.colors = load_color_config(colors_path);
  v.table = std::make_unique<vision::ColorTable>();
  const std::size_t line_color = v.colors.index_of("line", "--colors");
  make_color_table(v.colors, colors_path, *v.table);
  decision::PerceptionConfig& p = v.perception;
  p.table = v.table.get();
  p.colors = &v.colors.config;
  p.line_color = static_cast<std::uint8_t>(line_color);
  p.intrinsics = intrinsics;
  p.camera = camera;
  p.detect_markers = detect_markers;
  if (detect_markers) {
    p.marker_dark_color = static_cast<std::uint8_t>(v.colors.index_of("marker_dark", "--colors"));
    p.marker_light_color = static_cast<std::uint8_t>(v.colors.index_of("marker_light", "--colors"));
  }
  p.params = params;
  if (decision::validate(p) != Status::kOk) {
    throw Error(camera_path + ": camera model unusable for the line perception");
  }
  return vision_setup;
}

marathon::MarathonLoopConfig make_marathon_loop_config(const MarathonLibrary& lib,
                                                       const decision::ControllerConfig& controller,
                                                       const MarathonVision& vision,
                                                       const marathon::LoopParams& loop,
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
  config.walk_start = lib.walk_start;
  config.walk_stop = lib.walk_stop;
  config.loop = loop;
  config.player.control_period_s = control_period_s;
  return config;
}

}  // namespace stride::host
