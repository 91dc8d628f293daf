// One cycle of the marathon as the robot runs it (paper §3.3-3.4): the decision of
// marathon_decision.h says what to do and where the line leads; the local planner picks the
// least-energy basic motions toward that local goal; the first of them is played, and the next
// cycle plans again from what the camera then sees (a receding horizon).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "stride/decision/marathon_decision.h"
#include "stride/planner/local_planner.h"
#include "stride/status.h"

namespace stride::decision {

inline constexpr std::size_t kIntentCount = static_cast<std::size_t>(Intent::kStop) + 1;

/// No motion for this intent in the library.
inline constexpr std::int16_t kNoMotion = -1;

/// Constant configuration of the controller.
struct ControllerConfig {
  MarathonParams decision{};
  /// Tolerances, horizon and weights of the plans; its goal is replaced every cycle.
  planner::PlanRequest plan{};
  /// Plan with the exact planner (true) or play the decision's intent directly (false, or when
  /// the library has no measured energies).
  bool use_planner = true;
  /// Index in the motion table of the motion that carries out each intent (kNoMotion: none;
  /// kStop always plays nothing).
  std::array<std::int16_t, kIntentCount> intent_motion{};
};

/// What one cycle chose.
struct ControllerStep {
  Decision decision{};
  planner::Plan plan{};             // meaningful when planned
  bool planned = false;             // the planner chose `motion`
  std::int16_t motion = kNoMotion;  // index to play next; kNoMotion: stand still
};

/// Checks the configuration against the table: the decision's parameters, every intent's motion
/// index inside the table, and (when planning) the plan request. kInvalidArgument or
/// kOutOfRange otherwise.
Status validate(const ControllerConfig& config, const planner::MotionTable& table);

/// Runs one cycle. Errors only from the planner (the step then falls back to the intent's
/// motion and the error is returned after `out` is filled, so the robot never stalls silently).
Status control_step(const ControllerConfig& config, const planner::MotionTable& table,
                    MarathonState& state, const LineCue& line, const MarkerCue& marker,
                    const TiltCue& tilt, bool finish_crossed, ControllerStep& out);

}  // namespace stride::decision
