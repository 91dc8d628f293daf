// The local planners of docs/method.md §8. See local_planner.h for the problem and the answer rule.
// The checks both planners share are here; the exact planner is in exact_planner.cpp, the paper's
// random planner in random_planner.cpp, their arithmetic in fixed_pose.h.
#include "stride/planner/local_planner.h"

#include <cmath>

#include "plan_rule.h"

namespace stride::planner {

using detail::finite;

Status validate(const MotionTable& table, const PlanRequest& request) {
  if (table.motions == nullptr || table.count == 0) {
    return report_error(Status::kInvalidArgument, "planner: empty motion table");
  }
  if (table.count > config::kMaxMotions) {
    return report_error(Status::kCapacityExceeded, "planner: more than kMaxMotions motions");
  }
  for (std::size_t i = 0; i < table.count; ++i) {
    const BasicMotion& m = table.motions[i];
    if (!finite(m.dx_m) || !finite(m.dy_m) || !finite(m.dtheta_rad) || !finite(m.duration_s) ||
        !finite(m.energy) || std::fabs(m.dtheta_rad) > math::kPi || std::fabs(m.dx_m) > kMaxStepM ||
        std::fabs(m.dy_m) > kMaxStepM || m.energy < 0.0f || m.energy > kMaxEnergy ||
        m.duration_s < 0.0f) {
      return report_error(Status::kInvalidArgument, "planner: malformed motion");
    }
  }
  if (request.horizon == 0 || request.horizon > config::kMaxHorizon) {
    return report_error(Status::kOutOfRange, "planner: horizon outside 1..kMaxHorizon");
  }
  const bool request_ok =
      finite(request.goal.x_m) && finite(request.goal.y_m) && finite(request.goal.theta_rad) &&
      finite(request.pos_tol_m) && finite(request.angle_tol_rad) &&
      finite(request.angle_weight_m_per_rad) && request.pos_tol_m >= 0.0f &&
      request.angle_tol_rad >= 0.0f && std::fabs(request.goal.x_m) <= kMaxGoalM &&
      std::fabs(request.goal.y_m) <= kMaxGoalM && request.angle_weight_m_per_rad >= 0.0f &&
      request.angle_weight_m_per_rad <= kMaxAngleWeightMPerRad && request.max_nodes >= 1;
  if (!request_ok) return report_error(Status::kInvalidArgument, "planner: malformed request");
  bool opens = false;
  for (std::size_t i = 0; i < table.count; ++i) opens = opens || may_open_with(request, i);
  if (!opens) return report_error(Status::kInvalidArgument, "planner: no motion may open a plan");
  return Status::kOk;
}

}  // namespace stride::planner
