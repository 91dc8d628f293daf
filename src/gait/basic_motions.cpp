#include "stride/gait/basic_motions.h"

#include <cmath>

namespace stride::gait {

namespace {

bool library_params_valid(const LibraryParams& p, float w) {
  return p.step_length_m > 0.0f && p.back_step_m > 0.0f && p.side_step_m > 0.0f &&
         p.turn_rad > 0.0f && p.curve_radius_m > 0.0f && p.veer_radius_m > 0.0f &&
         p.short_step_m > 0.0f && p.forward_steps >= 2 && p.forward_steps <= kMaxFootsteps &&
         p.backward_steps >= 2 && p.backward_steps <= kMaxFootsteps && p.long_steps >= 2 &&
         p.long_steps <= kMaxFootsteps && p.short_steps >= 2 && p.short_steps <= kMaxFootsteps &&
         w > 0.0f;
}

// The footstep commands of `motion`, the stance opened by `open_m` beyond the standing
// separation `w` while it turns.
void motion_steps(BasicMotion motion, const LibraryParams& p, float w, float open_m, Side& first,
                  std::array<StepCommand, kMaxFootsteps>& s, std::size_t& n) {
  first = Side::kLeft;
  // Walking (eq. 4, and eq. 5 on an arc): every step but the last advances, turning the
  // heading by `turn_rad`; the last closes the stance. A turned sole swings its heel (or toe)
  // towards the other foot, so the strides step out by open_m.
  auto strides = [&](float step_m, std::size_t steps_n, float turn_rad) {
    for (std::size_t i = 0; i + 1 < steps_n; ++i) s[i] = {step_m, w + open_m, turn_rad};
    s[steps_n - 1] = {0.0f, w, 0.0f};
    n = steps_n;
  };
  switch (motion) {
    case BasicMotion::kForward: strides(p.step_length_m, p.forward_steps, 0.0f); break;
    case BasicMotion::kForwardLong: strides(p.step_length_m, p.long_steps, 0.0f); break;
    case BasicMotion::kForwardShort: strides(p.step_length_m, p.short_steps, 0.0f); break;
    case BasicMotion::kBackward: strides(-p.back_step_m, p.backward_steps, 0.0f); break;
    case BasicMotion::kStepForward: strides(p.short_step_m, 2, 0.0f); break;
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
      // Turning in place about the feet's midpoint (eq. 5): the leading foot turns and steps
      // out by open_m, the other follows parallel to it, the leading foot closes the stance.
      const float sign = motion == BasicMotion::kTurnLeft ? 1.0f : -1.0f;
      first = motion == BasicMotion::kTurnLeft ? Side::kLeft : Side::kRight;
      const float out_m = 0.5f * w + open_m;
      s[0] = {-out_m * std::sin(p.turn_rad), out_m * std::cos(p.turn_rad) + 0.5f * w,
              sign * p.turn_rad};
      s[1] = {0.0f, w + open_m, 0.0f};
      s[2] = {0.0f, w, 0.0f};
      n = 3;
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
      first = left ? Side::kLeft : Side::kRight;
      const float sign = left ? 1.0f : -1.0f;
      strides(p.step_length_m, long_walk ? p.long_steps : p.forward_steps,
              sign * p.step_length_m / (veer ? p.veer_radius_m : p.curve_radius_m));
      break;
    }
  }
}

// Whether `steps`, walked from the standing feet as eq. 5 places them, keep the gait's
// foot-distance limits (so the footstep generator takes them as they are).
bool steps_within_limits(const GaitParams& gait, const SoleSize& sole, Side first,
                         const std::array<StepCommand, kMaxFootsteps>& steps, std::size_t count) {
  const StartFeet start = standing_feet(gait, first);
  FootstepList list;
  Footstep previous = start.stance;
  for (std::size_t i = 0; i < count; ++i)
    previous = list.steps[i] = place_footstep(previous, steps[i]);
  list.count = count;
  FootstepCheck check;
  return ok(check_footsteps(start, list, sole, check)) &&
         footsteps_within(check, gait.foot_distance);
}

}  // namespace

Status basic_motion_steps(BasicMotion motion, const LibraryParams& p, const GaitParams& gait,
                          const SoleSize& sole, Side& first_swing,
                          std::array<StepCommand, kMaxFootsteps>& steps, std::size_t& count) {
  const float w = gait.foot_separation_m;
  if (!library_params_valid(p, w)) {
    return report_error(Status::kInvalidArgument, "gait::basic_motion_steps: library params");
  }
  std::array<StepCommand, kMaxFootsteps> s{};
  std::size_t n = 0;
  Side first = Side::kLeft;
  float open_m = 0.0f;
  motion_steps(motion, p, w, open_m, first, s, n);
  if (!steps_within_limits(gait, sole, first, s, n)) {
    // The least opening, to 0.1 mm, that keeps the limits; half the reach beyond the stance is
    // the most a step out may take.
    float low = 0.0f, high = 0.5f * (gait.foot_distance.max_m - w);
    motion_steps(motion, p, w, high, first, s, n);
    if (!(high > 0.0f) || !steps_within_limits(gait, sole, first, s, n)) {
      return report_error(Status::kOutOfRange,
                          "gait::basic_motion_steps: no stance opening keeps the feet apart");
    }
    while (high - low > 1e-4f) {
      const float mid = 0.5f * (low + high);
      motion_steps(motion, p, w, mid, first, s, n);
      (steps_within_limits(gait, sole, first, s, n) ? high : low) = mid;
    }
    open_m = high;
    motion_steps(motion, p, w, open_m, first, s, n);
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
  library.joints = model.joints;
  Status status = set_name(library.robot, "hit2");
  if (!ok(status)) return status;
  for (std::size_t i = 0; i < kNumBasicMotions; ++i) {
    failed = i;
    Side first = Side::kLeft;
    std::array<StepCommand, kMaxFootsteps> steps{};
    std::size_t count = 0;
    const auto motion = static_cast<BasicMotion>(i);
    const GaitParams motion_gait = basic_motion_gait(motion, params, gait);
    status =
        basic_motion_steps(motion, params, motion_gait, sole_size(model.leg), first, steps, count);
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
