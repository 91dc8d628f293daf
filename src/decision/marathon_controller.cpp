#include "stride/decision/marathon_controller.h"

namespace stride::decision {
namespace {

std::int16_t intent_motion(const ControllerConfig& config, Intent intent) {
  if (intent == Intent::kStop) return kNoMotion;
  return config.intent_motion[static_cast<std::size_t>(intent)];
}

// A motion that takes the robot back farther than this is a step back (a turn on the spot may
// drift back a few millimetres).
constexpr float kStepBackM = 0.05f;

// Whether `motion` steps back though the goal lies ahead. Only a plan's first motion is played:
// the next cycle takes its goal again from the line it then sees, as far along it, so a step
// back that a plan opens with is never followed by the rest of the plan, and the robot steps
// back and forth.
bool steps_back_from(const planner::BasicMotion& motion, const Decision& decision) {
  return motion.dx_m < -kStepBackM && decision.goal_x_m > 0.0f;
}

}  // namespace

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
    const planner::PlanRequest request =
        plan_request(config.plan, math::Pose2{step.decision.goal_x_m, step.decision.goal_y_m,
                                              math::wrap_angle(step.decision.goal_theta_rad)});
    status = planner::plan_exact(table, request, step.plan);
    // An empty plan means the goal is already within tolerance, and a plan that opens with a
    // step back is not carried through: keep walking by the intent.
    if (status == Status::kOk && step.plan.count > 0 &&
        !steps_back_from(table.motions[step.plan.motion[0]], step.decision)) {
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
