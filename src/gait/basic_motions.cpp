#include "stride/gait/basic_motions.h"

#include <cmath>

namespace stride::gait {

Status basic_motion_steps(BasicMotion motion, const LibraryParams& p, const GaitParams& gait,
                          Side& first_swing, std::array<StepCommand, kMaxFootsteps>& steps,
                          std::size_t& count) {
  const float w = gait.foot_separation_m;
  if (!(p.step_length_m > 0.0f) || !(p.back_step_m > 0.0f) || !(p.side_step_m > 0.0f) ||
      !(p.turn_rad > 0.0f) || !(p.curve_radius_m > 0.0f) || !(p.veer_radius_m > 0.0f) ||
      !(p.short_step_m > 0.0f) || p.forward_steps < 2 || p.forward_steps > kMaxFootsteps ||
      p.backward_steps < 2 || p.backward_steps > kMaxFootsteps || p.long_steps < 2 ||
      p.long_steps > kMaxFootsteps || p.short_steps < 2 || p.short_steps > kMaxFootsteps ||
      !(w > 0.0f)) {
    return report_error(Status::kInvalidArgument, "gait::basic_motion_steps: library params");
  }
  std::array<StepCommand, kMaxFootsteps> s{};
  std::size_t n = 0;
  Side first = Side::kLeft;
  // Straight walking (eq. 4): every step but the last advances; the last closes the stance.
  auto straight = [&](float step_m, std::size_t steps_n) {
    for (std::size_t i = 0; i < steps_n; ++i) s[i] = {i + 1 < steps_n ? step_m : 0.0f, w, 0.0f};
    n = steps_n;
  };
  switch (motion) {
    case BasicMotion::kForward: straight(p.step_length_m, p.forward_steps); break;
    case BasicMotion::kForwardLong: straight(p.step_length_m, p.long_steps); break;
    case BasicMotion::kForwardShort: straight(p.step_length_m, p.short_steps); break;
    case BasicMotion::kBackward: straight(-p.back_step_m, p.backward_steps); break;
    case BasicMotion::kStepForward: straight(p.short_step_m, 2); break;
    case BasicMotion::kLeft:
    case BasicMotion::kRight:
      // The leading foot opens the stance sideways, the other closes it.
      first = motion == BasicMotion::kLeft ? Side::kLeft : Side::kRight;
      s[0] = {0.0f, w + p.side_step_m, 0.0f};
      s[1] = {0.0f, w, 0.0f};
      n = 2;
      break;
    case BasicMotion::kTurnLeft:
    case BasicMotion::kTurnRight: {
      // Turning in place about the feet's midpoint (eq. 5): the leading foot turns, the other
      // follows parallel to it.
      const float sign = motion == BasicMotion::kTurnLeft ? 1.0f : -1.0f;
      first = motion == BasicMotion::kTurnLeft ? Side::kLeft : Side::kRight;
      s[0] = {-0.5f * w * std::sin(p.turn_rad), 0.5f * w * (1.0f + std::cos(p.turn_rad)),
              sign * p.turn_rad};
      s[1] = {0.0f, w, 0.0f};
      n = 2;
      break;
    }
    case BasicMotion::kCurveLeft:
    case BasicMotion::kCurveRight:
    case BasicMotion::kCurveLeftLong:
    case BasicMotion::kCurveRightLong:
    case BasicMotion::kVeerLeftLong:
    case BasicMotion::kVeerRightLong: {
      // Forward steps whose heading turns by step / R each (an arc of radius R, eq. 5).
      const bool left = motion == BasicMotion::kCurveLeft ||
                        motion == BasicMotion::kCurveLeftLong ||
                        motion == BasicMotion::kVeerLeftLong;
      const bool veer =
          motion == BasicMotion::kVeerLeftLong || motion == BasicMotion::kVeerRightLong;
      const bool long_walk =
          veer || motion == BasicMotion::kCurveLeftLong || motion == BasicMotion::kCurveRightLong;
      const std::size_t steps_n = long_walk ? p.long_steps : p.forward_steps;
      const float sign = left ? 1.0f : -1.0f;
      first = left ? Side::kLeft : Side::kRight;
      const float turn = sign * p.step_length_m / (veer ? p.veer_radius_m : p.curve_radius_m);
      for (std::size_t i = 0; i < steps_n; ++i) {
        const bool last = i + 1 == steps_n;
        s[i] = {last ? 0.0f : p.step_length_m, w, last ? 0.0f : turn};
      }
      n = steps_n;
      break;
    }
  }
  first_swing = first;
  steps = s;
  count = n;
  return Status::kOk;
}

GaitParams basic_motion_gait(BasicMotion motion, const LibraryParams& library,
                             const GaitParams& gait) {
  GaitParams params = gait;
  switch (motion) {
    case BasicMotion::kLeft:
    case BasicMotion::kRight:
    case BasicMotion::kTurnLeft:
    case BasicMotion::kTurnRight:
    case BasicMotion::kStepForward:
      params.double_support_ratio = library.step_double_support_ratio;
      params.zmp_outward_m = library.step_zmp_outward_m;
      break;
    default: break;
  }
  return params;
}

Status build_motion_library(const RobotModel& model, const GaitParams& gait,
                            const LibraryParams& params, const PreviewGains& gains,
                            LibraryScratch& scratch, MotionLibrary& library,
                            std::array<MotionReport, kNumBasicMotions>& reports,
                            std::size_t& failed) {
  library.count = 0;
  Status status = set_name(library.robot, "hit2");
  if (!ok(status)) return status;
  for (std::size_t i = 0; i < kNumBasicMotions; ++i) {
    failed = i;
    Side first = Side::kLeft;
    std::array<StepCommand, kMaxFootsteps> steps{};
    std::size_t count = 0;
    const auto motion = static_cast<BasicMotion>(i);
    const GaitParams motion_gait = basic_motion_gait(motion, params, gait);
    status = basic_motion_steps(motion, params, motion_gait, first, steps, count);
    if (ok(status))
      status = plan_walk(model, motion_gait, gains, first, steps.data(), count, scratch.pattern);
    MotionReport report;
    if (ok(status)) {
      status = pattern_to_motion(model, motion_gait, scratch.pattern, kBasicMotionNames[i],
                                 scratch.motion, report);
    }
    if (ok(status) && !(report.zmp_margin_m > 0.0f)) {
      status =
          report_error(Status::kOutOfRange, "gait::build_motion_library: ZMP leaves the support");
    }
    if (ok(status)) status = add_motion(library, scratch.motion);
    if (!ok(status)) return status;
    reports[i] = report;
  }
  failed = kNumBasicMotions;
  return Status::kOk;
}

}  // namespace stride::gait
