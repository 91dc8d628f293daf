#include "stride/host/marathon_telemetry.h"

#include <algorithm>

#include "stride/decision_t.hpp"
#include "stride/plan_t.hpp"
#include "stride/vision_t.hpp"

namespace stride::host {
namespace {

std::int8_t lcm_action(decision::Intent intent, decision::Mode mode) {
  // A step back looks for a missed marker before the search: a log tells it apart.
  if (mode == decision::Mode::kSearch && intent != decision::Intent::kStepBack) {
    return decision_t::ACTION_SEARCH;
  }
  switch (intent) {
    case decision::Intent::kForward: return decision_t::ACTION_FORWARD;
    case decision::Intent::kTurnLeft: return decision_t::ACTION_TURN_LEFT;
    case decision::Intent::kTurnRight: return decision_t::ACTION_TURN_RIGHT;
    case decision::Intent::kSideLeft: return decision_t::ACTION_SIDE_LEFT;
    case decision::Intent::kSideRight: return decision_t::ACTION_SIDE_RIGHT;
    case decision::Intent::kCurveLeft: return decision_t::ACTION_CURVE_LEFT;
    case decision::Intent::kCurveRight: return decision_t::ACTION_CURVE_RIGHT;
    case decision::Intent::kStepBack: return decision_t::ACTION_STEP_BACK;
    case decision::Intent::kStop: return decision_t::ACTION_STOP;
  }
  return decision_t::ACTION_STOP;
}

std::int8_t lcm_marker(const decision::MarkerCue& marker) {
  if (!marker.found) return vision_t::MARKER_NONE;
  switch (marker.direction) {
    case decision::MarkerDirection::kForward: return vision_t::MARKER_FORWARD;
    case decision::MarkerDirection::kLeft: return vision_t::MARKER_LEFT;
    case decision::MarkerDirection::kRight: return vision_t::MARKER_RIGHT;
    case decision::MarkerDirection::kNone: break;
  }
  return vision_t::MARKER_NONE;
}

std::int8_t lcm_mode(decision::Mode mode) {
  switch (mode) {
    case decision::Mode::kFollow: return decision_t::MODE_FOLLOW;
    case decision::Mode::kCorrect: return decision_t::MODE_CORRECT;
    case decision::Mode::kCurve: return decision_t::MODE_CURVE;
    case decision::Mode::kSearch: return decision_t::MODE_SEARCH;
    case decision::Mode::kCrossGap: return decision_t::MODE_CROSS_GAP;
    case decision::Mode::kLost: return decision_t::MODE_LOST;
    case decision::Mode::kFallen: return decision_t::MODE_FALLEN;
    case decision::Mode::kFinished: return decision_t::MODE_FINISHED;
  }
  return decision_t::MODE_LOST;
}

vision_t vision_message(std::int64_t utime, std::int32_t frame, const marathon::LoopTick& tick,
                        const vision::BlobList& blobs) {
  const decision::Perception& p = tick.seen;
  vision_t m{};
  m.utime = utime;
  m.frame_number = frame;
  m.process_time_ms = static_cast<float>(tick.perception_us) * 1e-3f;
  m.line_found = p.line.found;
  m.line_offset_m = p.line.offset_m;
  m.line_angle_rad = p.line.heading_rad;
  m.curve_angle_rad = p.line.curve_rad;
  m.finish_seen = false;
  m.line_curvature_per_m = p.line.curvature_per_m;
  m.line_runs_out_of_view = p.line.runs_out_of_view;
  m.line_end_m = p.line.end_m;
  m.marker_direction = lcm_marker(p.marker);
  m.marker_distance_m = p.marker.found ? p.marker.distance_m : 0.0f;
  m.blob_count = static_cast<std::int16_t>(tick.frame_ok ? blobs.count : 0);
  const std::size_t used = tick.frame_ok ? std::min<std::size_t>(blobs.count, 8) : 0;
  m.blob_used = static_cast<std::int16_t>(used);
  for (std::size_t k = 0; k < used; ++k) {
    const vision::Blob& b = blobs.blobs[k];
    m.blob_color[k] = static_cast<std::int8_t>(b.color);
    m.blob_n_high_px[k] = static_cast<std::int32_t>(b.n_high);
    m.blob_n_low_px[k] = static_cast<std::int32_t>(b.n_low);
    m.blob_lambda[k] = b.lambda;
    m.blob_accepted[k] = b.accepted;
    const std::int16_t box[4] = {static_cast<std::int16_t>(b.x0), static_cast<std::int16_t>(b.y0),
                                 static_cast<std::int16_t>(b.x1), static_cast<std::int16_t>(b.y1)};
    for (int c = 0; c < 4; ++c) m.blob_box_px[k][c] = box[c];
    m.blob_centroid_px[k][0] = b.cx_px;
    m.blob_centroid_px[k][1] = b.cy_px;
    m.blob_orientation_rad[k] = b.orientation_rad;
  }
  return m;
}

}  // namespace

void publish_look(Telemetry& telemetry, std::int64_t utime, std::int32_t frame,
                  const marathon::MarathonLoop& loop, const marathon::MarathonLoopConfig& config,
                  const decision::PerceptionWork& work, const marathon::LoopTick& tick) {
  if (!tick.looked) return;
  telemetry.publish(kChannelVision, vision_message(utime, frame, tick, work.vision.blobs));
  const decision::ControllerStep& step = tick.step;
  decision_t dm{};
  dm.utime = utime;
  dm.cycle = static_cast<std::int32_t>(loop.cycles());
  dm.action = lcm_action(step.decision.intent, step.decision.mode);
  dm.mode = lcm_mode(step.decision.mode);
  dm.line_offset_m = tick.seen.line.offset_m;
  dm.curve_angle_rad = tick.seen.line.curve_rad;
  dm.correction_threshold_m = config.controller.decision.correction_offset_m;
  dm.warning = step.decision.warning;
  dm.off_track = step.decision.violation;
  dm.finished = step.decision.mode == decision::Mode::kFinished;
  dm.line_lost = !tick.seen.line.found;
  telemetry.publish(kChannelDecision, dm);
  if (!step.planned) return;
  plan_t pm{};
  pm.utime = utime;
  pm.cycle = dm.cycle;
  pm.planner = plan_t::PLANNER_EXACT;
  pm.goal_x_m = step.decision.goal_x_m;
  pm.goal_y_m = step.decision.goal_y_m;
  pm.goal_theta_rad = step.decision.goal_theta_rad;
  pm.length = static_cast<std::int8_t>(step.plan.count);
  for (std::size_t k = 0; k < step.plan.count && k < 8; ++k) {
    pm.motion_id[k] = static_cast<std::int8_t>(step.plan.motion[k]);
    pm.motion_energy[k] = config.table.motions[step.plan.motion[k]].energy;
  }
  pm.total_energy = step.plan.energy;
  pm.reaches_goal = step.plan.reached;
  pm.end_x_m = step.plan.end_pose.x_m;
  pm.end_y_m = step.plan.end_pose.y_m;
  pm.end_theta_rad = step.plan.end_pose.theta_rad;
  pm.plan_time_ms = static_cast<float>(tick.plan_us) * 1e-3f;
  telemetry.publish(kChannelPlan, pm);
}

}  // namespace stride::host
