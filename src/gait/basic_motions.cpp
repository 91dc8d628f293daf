#include "stride/gait/basic_motions.h"

#include <cmath>

namespace stride::gait {

namespace {

bool library_params_valid(const LibraryParams& p, float w) {
  return p.step_length_m > 0.0f && p.back_step_m > 0.0f && p.side_step_m > 0.0f &&
         p.turn_rad > 0.0f && p.curve_radius_m > 0.0f && p.veer_radius_m > 0.0f &&
         p.short_step_m > 0.0f && p.turn_walk_step_m >= 0.0f && p.forward_steps >= 2 &&
         p.forward_steps <= kMaxFootsteps && p.backward_steps >= 2 &&
         p.backward_steps <= kMaxFootsteps && p.long_steps >= 2 && p.long_steps <= kMaxFootsteps &&
         p.short_steps >= 2 && p.short_steps <= kMaxFootsteps && w > 0.0f;
}

// `n` rounded down to even: a chained walk ends on the right foot.
std::size_t even_steps(std::size_t n) { return n - n % 2; }

bool is_curve(BasicMotion motion) {
  switch (motion) {
    case BasicMotion::kCurveLeft:
    case BasicMotion::kCurveRight:
    case BasicMotion::kCurveLeftLong:
    case BasicMotion::kCurveRightLong:
    case BasicMotion::kVeerLeftLong:
    case BasicMotion::kVeerRightLong: return true;
    default: return false;
  }
}

// A curve's step count and turn per step: forward steps whose heading turns by step / R each
// (an arc of radius R, eq. 5); `left` tells its way.
std::size_t curve_steps(BasicMotion motion, const LibraryParams& p, float& turn_rad, bool& left) {
  left = motion == BasicMotion::kCurveLeft || motion == BasicMotion::kCurveLeftLong ||
         motion == BasicMotion::kVeerLeftLong;
  const bool veer = motion == BasicMotion::kVeerLeftLong || motion == BasicMotion::kVeerRightLong;
  const bool long_walk =
      veer || motion == BasicMotion::kCurveLeftLong || motion == BasicMotion::kCurveRightLong;
  const float sign = left ? 1.0f : -1.0f;
  turn_rad = sign * p.step_length_m / (veer ? p.veer_radius_m : p.curve_radius_m);
  return long_walk ? p.long_steps : p.forward_steps;
}

// The chained library's walks (chained_motion_steps), the stance opened by `open_m` while they
// turn; false for the corrections, which are the standing library's.
bool chained_walk_steps(BasicMotion motion, const LibraryParams& p, float w, float open_m,
                        std::array<StepCommand, kMaxFootsteps>& s, std::size_t& n) {
  const float step_m = p.step_length_m;
  // Strides of `stride_m` that turn, but for the last two: the last swing is parallel to the
  // stance foot and lands the steady step.
  auto strides = [&](std::size_t steps_n, float turn_rad, float stride_m) {
    for (std::size_t i = 0; i + 2 < steps_n; ++i) s[i] = {stride_m, w + open_m, turn_rad};
    s[steps_n - 2] = {stride_m, w + open_m, 0.0f};
    s[steps_n - 1] = {step_m, w, 0.0f};
    n = steps_n;
  };
  switch (motion) {
    case BasicMotion::kForward: strides(even_steps(p.forward_steps), 0.0f, step_m); return true;
    case BasicMotion::kForwardLong: strides(even_steps(p.long_steps), 0.0f, step_m); return true;
    case BasicMotion::kForwardShort: strides(even_steps(p.short_steps), 0.0f, step_m); return true;
    case BasicMotion::kTurnLeftWalk:
    case BasicMotion::kTurnRightWalk: {
      // Two short strides turn half the turn each, one more squares the feet, the steady step
      // hands over.
      const float sign = motion == BasicMotion::kTurnLeftWalk ? 1.0f : -1.0f;
      strides(4, sign * 0.5f * p.turn_rad, p.turn_walk_step_m);
      return true;
    }
    case BasicMotion::kWalkStart:
      s[0] = s[1] = {step_m, w, 0.0f};
      n = 2;
      return true;
    case BasicMotion::kWalkStop:
      s[0] = {0.0f, w, 0.0f};
      n = 1;
      return true;
    default: break;
  }
  if (!is_curve(motion)) return false;
  float turn_rad = 0.0f;
  bool left = true;
  const std::size_t steps_n = even_steps(curve_steps(motion, p, turn_rad, left));
  strides(steps_n, turn_rad, step_m);
  return true;
}

// The footstep commands of `motion`, the stance opened by `open_m` beyond the standing
// separation `w` while it turns: the standing library's, or with `chained` the chained one's.
void motion_steps(BasicMotion motion, const LibraryParams& p, float w, float open_m, bool chained,
                  Side& first, std::array<StepCommand, kMaxFootsteps>& s, std::size_t& n) {
  first = Side::kLeft;
  if (chained && chained_walk_steps(motion, p, w, open_m, s, n)) return;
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
      float turn_rad = 0.0f;
      bool left = true;
      const std::size_t steps_n = curve_steps(motion, p, turn_rad, left);
      first = left ? Side::kLeft : Side::kRight;
      strides(p.step_length_m, steps_n, turn_rad);
      break;
    }
    case BasicMotion::kWalkStart:
    case BasicMotion::kWalkStop:
    case BasicMotion::kTurnLeftWalk:
    case BasicMotion::kTurnRightWalk: n = 0; break;  // the chained library's only
  }
}

// Whether `steps`, walked from `start` as eq. 5 places them, keep the gait's
// foot-distance limits (so the footstep generator takes them as they are).
bool steps_within_limits(const GaitParams& gait, const StartFeet& start, const SoleSize& sole,
                         const std::array<StepCommand, kMaxFootsteps>& steps, std::size_t count) {
  FootstepList list;
  Footstep previous = start.stance;
  for (std::size_t i = 0; i < count; ++i)
    previous = list.steps[i] = place_footstep(previous, steps[i]);
  list.count = count;
  FootstepCheck check;
  return ok(check_footsteps(start, list, sole, check)) &&
         footsteps_within(check, gait.foot_distance);
}

// The steps of `motion` (chained or standing) with the least opening, to 0.1 mm, that keeps
// the limits from where it starts (standing, or the handover for a chained walk that begins
// walking); half the reach beyond the stance is the most a step out may take.
Status steps_with_opening(BasicMotion motion, const LibraryParams& p, const GaitParams& gait,
                          const SoleSize& sole, bool chained, Side& first_swing,
                          std::array<StepCommand, kMaxFootsteps>& steps, std::size_t& count) {
  const float w = gait.foot_separation_m;
  if (!library_params_valid(p, w)) {
    return report_error(Status::kInvalidArgument, "gait::basic_motion_steps: library params");
  }
  std::array<StepCommand, kMaxFootsteps> s{};
  std::size_t n = 0;
  Side first = Side::kLeft;
  float open_m = 0.0f;
  motion_steps(motion, p, w, open_m, chained, first, s, n);
  if (n == 0) {
    return report_error(Status::kInvalidArgument,
                        "gait::basic_motion_steps: walk_start, walk_stop and the walking turns are "
                        "chained only");
  }
  const StartFeet start = chained && chained_motion_ends(motion).begins_walking
                              ? walking_feet(gait, p.step_length_m)
                              : standing_feet(gait, first);
  if (!steps_within_limits(gait, start, sole, s, n)) {
    float low = 0.0f, high = 0.5f * (gait.foot_distance.max_m - w);
    motion_steps(motion, p, w, high, chained, first, s, n);
    if (!(high > 0.0f) || !steps_within_limits(gait, start, sole, s, n)) {
      return report_error(Status::kOutOfRange,
                          "gait::basic_motion_steps: no stance opening keeps the feet apart");
    }
    while (high - low > 1e-4f) {
      const float mid = 0.5f * (low + high);
      motion_steps(motion, p, w, mid, chained, first, s, n);
      (steps_within_limits(gait, start, sole, s, n) ? high : low) = mid;
    }
    open_m = high;
    motion_steps(motion, p, w, open_m, chained, first, s, n);
  }
  first_swing = first;
  steps = s;
  count = n;
  return Status::kOk;
}

// Builds `motions` into `library` (cleared first) with their reports: the chained library's
// plans when `handover` is given.
Status build_library(const RobotModel& model, const GaitParams& gait, const LibraryParams& params,
                     const PreviewGains& gains, const BasicMotion* motions, std::size_t count,
                     const WalkingHandover* handover, LibraryScratch& scratch,
                     MotionLibrary& library, MotionReport* reports, std::size_t& failed) {
  library.count = 0;
  library.joints = model.joints;
  Status status = set_name(library.robot, "hit2");
  if (!ok(status)) return status;
  for (std::size_t i = 0; i < count; ++i) {
    failed = i;
    const BasicMotion motion = motions[i];
    status = plan_basic_motion(model, gait, params, gains, motion, handover, scratch.pattern);
    MotionReport report;
    if (ok(status)) {
      status = pattern_to_motion(model, basic_motion_gait(motion, params, gait), scratch.pattern,
                                 basic_motion_name(motion), scratch.motion, report);
    }
    if (handover != nullptr) {
      const PatternEnds ends = chained_motion_ends(motion);
      scratch.motion.chain = chain_of(ends.begins_walking, ends.ends_walking);
    }
    if (ok(status) && !(report.zmp_margin_m > 0.0f)) {
      status =
          report_error(Status::kOutOfRange, "gait::build_motion_library: ZMP leaves the support");
    }
    if (ok(status)) status = add_motion(library, scratch.motion);
    if (!ok(status)) return status;
    reports[i] = report;
  }
  failed = count;
  return Status::kOk;
}

}  // namespace

PatternEnds chained_motion_ends(BasicMotion motion) {
  switch (motion) {
    case BasicMotion::kWalkStart: return PatternEnds{false, true};
    case BasicMotion::kWalkStop: return PatternEnds{true, false};
    case BasicMotion::kForward:
    case BasicMotion::kForwardLong:
    case BasicMotion::kForwardShort:
    case BasicMotion::kTurnLeftWalk:
    case BasicMotion::kTurnRightWalk: return PatternEnds{true, true};
    default: return is_curve(motion) ? PatternEnds{true, true} : PatternEnds{};
  }
}

Status basic_motion_steps(BasicMotion motion, const LibraryParams& p, const GaitParams& gait,
                          const SoleSize& sole, Side& first_swing,
                          std::array<StepCommand, kMaxFootsteps>& steps, std::size_t& count) {
  return steps_with_opening(motion, p, gait, sole, false, first_swing, steps, count);
}

Status chained_motion_steps(BasicMotion motion, const LibraryParams& library,
                            const GaitParams& gait, const SoleSize& sole, Side& first_swing,
                            std::array<StepCommand, kMaxFootsteps>& steps, std::size_t& count) {
  return steps_with_opening(motion, library, gait, sole, true, first_swing, steps, count);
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

Status plan_basic_motion(const RobotModel& model, const GaitParams& gait,
                         const LibraryParams& library, const PreviewGains& gains,
                         BasicMotion motion, const WalkingHandover* handover,
                         WalkingPattern& pattern) {
  const GaitParams motion_gait = basic_motion_gait(motion, library, gait);
  const bool chained = handover != nullptr;
  Side first = Side::kLeft;
  std::array<StepCommand, kMaxFootsteps> steps{};
  std::size_t count = 0;
  const Status status = steps_with_opening(motion, library, motion_gait, sole_size(model.leg),
                                           chained, first, steps, count);
  if (!ok(status)) return status;
  const PatternEnds ends = chained ? chained_motion_ends(motion) : PatternEnds{};
  if (ends.begins_walking || ends.ends_walking) {
    return plan_chained_walk(model, motion_gait, gains, *handover, ends, steps.data(), count,
                             pattern);
  }
  return plan_walk(model, motion_gait, gains, first, steps.data(), count, pattern);
}

Status build_motion_library(const RobotModel& model, const GaitParams& gait,
                            const LibraryParams& params, const PreviewGains& gains,
                            LibraryScratch& scratch, MotionLibrary& library,
                            std::array<MotionReport, kNumBasicMotions>& reports,
                            std::size_t& failed) {
  std::array<BasicMotion, kNumBasicMotions> motions{};
  for (std::size_t i = 0; i < kNumBasicMotions; ++i) motions[i] = static_cast<BasicMotion>(i);
  return build_library(model, gait, params, gains, motions.data(), kNumBasicMotions, nullptr,
                       scratch, library, reports.data(), failed);
}

Status build_chained_library(const RobotModel& model, const GaitParams& gait,
                             const LibraryParams& params, const PreviewGains& gains,
                             LibraryScratch& scratch, MotionLibrary& library,
                             std::array<MotionReport, kNumChainedMotions>& reports,
                             std::size_t& failed) {
  failed = 0;
  WalkingHandover handover;
  const Status status = walking_handover(model, gait, gains, params.step_length_m, handover);
  if (!ok(status)) return status;
  return build_library(model, gait, params, gains, kChainedMotions.data(), kNumChainedMotions,
                       &handover, scratch, library, reports.data(), failed);
}

}  // namespace stride::gait
