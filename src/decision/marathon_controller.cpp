#include "stride/decision/marathon_controller.h"

#include <cmath>

namespace stride::decision {
namespace {

std::int16_t intent_motion(const ControllerConfig& config, Intent intent) {
  if (intent == Intent::kStop) return kNoMotion;
  return config.intent_motion[static_cast<std::size_t>(intent)];
}

// The side a correction takes the robot to (+1: left, -1: right, 0: none), and whether it
// steps sideways rather than turns.
float correction_side(const Decision& decision, bool& by_step) {
  by_step = false;
  if (decision.mode != Mode::kCorrect) return 0.0f;
  by_step = decision.intent == Intent::kSideLeft || decision.intent == Intent::kSideRight;
  switch (decision.intent) {
    case Intent::kTurnLeft:
    case Intent::kSideLeft: return 1.0f;
    case Intent::kTurnRight:
    case Intent::kSideRight: return -1.0f;
    default: return 0.0f;
  }
}

// The motions a plan toward the decision's goal may hold. The next look places the goal as far
// along the line again from wherever the played motion took the robot, so while the goal is
// ahead a step back in a plan only mends an overshoot of the motions before it, and they are
// played without it.
std::uint32_t plan_motions(const PlanParams& params, const planner::MotionTable& table,
                           const Decision& decision) {
  std::uint32_t allowed = 0;
  for (std::size_t i = 0; i < table.count; ++i) {
    const bool steps_back = decision.goal_x_m > 0.0f && table.motions[i].dx_m < -params.step_back_m;
    if (!steps_back) allowed |= planner::motion_bit(i);
  }
  return allowed;
}

// Whether motion `m` makes a correction to `side`: turns that way, or for a side step moves.
bool makes_correction(const PlanParams& params, const planner::BasicMotion& m, float side,
                      bool by_step) {
  return by_step ? side * m.dy_m > params.side_shift_m : side * m.dtheta_rad > params.side_turn_rad;
}

// Whether motion `m` makes a correction to `side` past the decision's goal by more than a
// plan's tolerance: turns beyond the goal's heading, or for a side step moves beyond its side.
bool overshoots(const PlanParams& params, const planner::BasicMotion& m, float side, bool by_step,
                const Decision& decision) {
  return by_step ? side * (m.dy_m - decision.goal_y_m) > params.pos_tol_m
                 : side * (m.dtheta_rad - decision.goal_theta_rad) > params.angle_tol_rad;
}

// The motions a plan may open with. Only a plan's first motion is played and the rest never
// follows: a plan that opens by turning (or, for a side step, moving) against the decision's
// correction takes the robot the wrong way every cycle, and one that opens with a side step or
// a turn on the spot where no correction is due only readies the robot for motions it never
// plays. Beside a straight line a correction's plan opens by making it, and no farther than the
// goal: one that opened with a short walk straight on, the turn or shift left to its later
// motions, put it off at every look while the robot walked on beside the line, and one that
// opened with the long curve for an error of half its turn, the turn back to its later motions,
// swung the robot from one side of the line to the other at every look. A library without a
// motion short enough corrects with the ones it has. On a bend the curves that follow it make it.
// A motion that walks past the view's far end (`view_m`) walks blind for its rest, and one that
// turned away from where the line leads there veered off a bend that began just ahead while it
// stepped toward the line: such a motion ends no farther from the goal's heading than the robot
// faces now, within a plan's tolerance.
std::uint32_t first_motions(const PlanParams& params, const planner::MotionTable& table,
                            const Decision& decision, float view_m) {
  bool by_step = false;
  const float side = correction_side(decision, by_step);
  const bool goal_ahead = decision.goal_x_m > 0.0f;
  const bool walk_on = goal_ahead && decision.mode != Mode::kCorrect;
  const bool must_correct = side != 0.0f && !decision.bend;
  // How far from the goal's heading a motion past the view may end: no farther than now.
  const float blind_limit_rad =
      std::fmax(std::fabs(math::wrap_angle(decision.goal_theta_rad)), params.angle_tol_rad);
  std::uint32_t allowed = 0, within_goal = 0;
  for (std::size_t i = 0; i < table.count; ++i) {
    const planner::BasicMotion& m = table.motions[i];
    const bool stands = walk_on && m.dx_m < params.walk_on_m;
    const bool turns_against = side * m.dtheta_rad < -params.side_turn_rad;
    const bool moves_against = by_step && side * m.dy_m < -params.side_shift_m;
    const bool puts_off = must_correct && !makes_correction(params, m, side, by_step);
    const bool blind_away =
        goal_ahead && m.dx_m > view_m &&
        std::fabs(math::wrap_angle(decision.goal_theta_rad - m.dtheta_rad)) > blind_limit_rad;
    if (!stands && !turns_against && !moves_against && !puts_off && !blind_away) {
      allowed |= planner::motion_bit(i);
      if (!must_correct || !overshoots(params, m, side, by_step, decision)) {
        within_goal |= planner::motion_bit(i);
      }
    }
  }
  return within_goal != 0 ? within_goal : allowed;
}

}  // namespace

const char* intent_motion_name(Intent intent) {
  // The library's motions carry the intents' names, but for the step back's: its `backward`.
  switch (intent) {
    case Intent::kStepBack: return "backward";
    case Intent::kStop: return nullptr;
    default: return to_string(intent);
  }
}

Status validate(const PlanParams& params) {
  if (const char* key = first_out_of_range(params)) return report_error(Status::kOutOfRange, key);
  return Status::kOk;
}

planner::PlanRequest plan_request(const PlanParams& params, const math::Pose2& goal) {
  planner::PlanRequest request;
  request.goal = goal;
  request.horizon = params.horizon;
  request.pos_tol_m = params.pos_tol_m;
  request.angle_tol_rad = params.angle_tol_rad;
  request.angle_weight_m_per_rad = params.angle_weight_m_per_rad;
  request.max_nodes = params.max_nodes;
  return request;
}

Status validate(const ControllerConfig& config, const planner::MotionTable& table) {
  if (validate(config.decision) != Status::kOk || validate(config.plan) != Status::kOk) {
    return Status::kInvalidArgument;
  }
  for (const std::int16_t index : config.intent_motion) {
    if (index != kNoMotion && (index < 0 || static_cast<std::size_t>(index) >= table.count)) {
      return report_error(Status::kOutOfRange, "ControllerConfig.intent_motion");
    }
  }
  if (intent_motion(config, Intent::kForward) == kNoMotion) {
    return report_error(Status::kInvalidArgument, "ControllerConfig: no forward motion");
  }
  if (config.decision.steps.step_back_m > 0.0f &&
      intent_motion(config, Intent::kStepBack) == kNoMotion) {
    return report_error(Status::kInvalidArgument, "ControllerConfig: no step-back motion");
  }
  if (config.plan.use_planner) {
    return planner::validate(table, plan_request(config.plan, math::Pose2{}));
  }
  return Status::kOk;
}

Status control_step(const ControllerConfig& config, const planner::MotionTable& table,
                    MarathonState& state, const LineCue& line, const MarkerCue& marker,
                    const TiltCue& tilt, bool finish_crossed, ControllerStep& out,
                    const HeadingCue& heading) {
  ControllerStep step;
  step.decision = decide(config.decision, state, line, marker, tilt, finish_crossed, heading);
  step.motion = intent_motion(config, step.decision.intent);
  Status status = Status::kOk;
  if (config.plan.use_planner && step.decision.plan) {
    planner::PlanRequest request =
        plan_request(config.plan, math::Pose2{step.decision.goal_x_m, step.decision.goal_y_m,
                                              math::wrap_angle(step.decision.goal_theta_rad)});
    // The intent's own motion always remains.
    const std::uint32_t intent =
        step.motion != kNoMotion ? planner::motion_bit(static_cast<std::size_t>(step.motion)) : 0u;
    request.motions = plan_motions(config.plan, table, step.decision) | intent;
    request.first_motions =
        first_motions(config.plan, table, step.decision, config.decision.lookahead_m) | intent;
    if ((request.motions & request.first_motions) == 0) {  // a table without such motions
      request.motions = planner::kAnyMotion;
      request.first_motions = planner::kAnyMotion;
    }
    status = planner::plan_exact(table, request, step.plan);
    // An empty plan means the goal is already within tolerance: keep walking by the intent.
    if (status == Status::kOk && step.plan.count > 0) {
      step.planned = true;
      step.motion = static_cast<std::int16_t>(step.plan.motion[0]);
    }
  }
  if (step.motion != kNoMotion && static_cast<std::size_t>(step.motion) < table.count) {
    const planner::BasicMotion& m = table.motions[step.motion];
    note_motion(state, m.dx_m, m.dy_m, m.dtheta_rad);  // the decision's dead reckoning
  }
  out = step;
  return status;
}

}  // namespace stride::decision
