#include "stride/gait/walking_pattern.h"

#include <cmath>

#include "stride/math/se2.h"

namespace stride::gait {

namespace {

float smooth01(float x) {  // raised cosine 0 -> 1 on [0, 1], flat outside
  if (x <= 0.0f) return 0.0f;
  if (x >= 1.0f) return 1.0f;
  return 0.5f * (1.0f - std::cos(math::kPi * x));
}

float lerp(float a, float b, float s) { return a + (b - a) * s; }

std::size_t side_index(Side side) { return side == Side::kLeft ? 1u : 0u; }

Side other(Side side) { return side == Side::kLeft ? Side::kRight : Side::kLeft; }

bool params_valid(const GaitParams& p) {
  const float ratio = p.keyframe_period_s / p.control_period_s;
  return p.control_period_s > 0.0f && p.keyframe_period_s >= p.control_period_s &&
         std::fabs(ratio - std::round(ratio)) < 1e-3f && p.step_time_s > 0.0f &&
         p.double_support_ratio >= 0.05f && p.double_support_ratio <= 0.9f &&
         p.start_time_s > 0.0f && p.settle_time_s > 0.0f && p.step_height_m >= 0.0f &&
         p.swing_lift_fraction >= 0.0f && p.swing_lift_fraction <= 0.4f &&
         p.zmp_outward_m >= 0.0f && p.zmp_outward_m <= 0.5f * p.foot_separation_m &&
         p.pelvis_height_m > 0.0f && p.foot_separation_m > 0.0f && p.speed_margin > 0.0f &&
         p.speed_margin <= 1.0f;
}

std::size_t samples_for(float time_s, float period_s) {
  return static_cast<std::size_t>(std::lround(time_s / period_s));
}

// Samples of the long pattern a chained walk is planned over: its own and its lead steps'.
constexpr std::size_t kMaxLongSamples = kMaxPatternSamples + 4 * kMaxPreviewSteps;

// The phases of a walk of `count` steps, in control-period samples, and the part of it that is
// the pattern's own: after `lead_in` steps, before `lead_out` steps.
struct PatternTiming {
  std::size_t start_n = 0;   // first double support
  std::size_t step_n = 0;    // one step
  std::size_t ds_n = 0;      // its double support
  std::size_t ss_n = 0;      // its single support
  std::size_t settle_n = 0;  // last double support, stretched to end on a keyframe
  std::size_t total = 0;     // samples, both ends included
  std::size_t first = 0;     // the pattern's own samples: first..last
  std::size_t last = 0;

  // The handover after step i: the middle of its double support, on a control sample.
  std::size_t handover_after(std::size_t i) const { return start_n + i * step_n + ss_n + ds_n / 2; }
};

Status pattern_timing(const GaitParams& params, std::size_t count, std::size_t lead_in,
                      std::size_t lead_out, PatternTiming& timing) {
  const float dt = params.control_period_s;
  PatternTiming t;
  t.start_n = samples_for(params.start_time_s, dt);
  t.step_n = samples_for(params.step_time_s, dt);
  t.ds_n = samples_for(params.step_time_s * params.double_support_ratio, dt);
  t.ss_n = t.step_n - t.ds_n;
  const std::size_t ratio = samples_for(params.keyframe_period_s, dt);
  // A start (from standing to a handover at walking speed) stretches its first double support
  // by less than a keyframe, so that the handover falls on a keyframe whatever the step's timing.
  // A walking end always follows steps of the walk's own (plan_chained_walk and
  // walking_handover give it two or more), so count - lead_out - 1 does not wrap, here or below.
  if (lead_in == 0 && lead_out > 0) {
    while (t.handover_after(count - lead_out - 1) % ratio != 0) ++t.start_n;
  }
  t.first = lead_in > 0 ? t.handover_after(lead_in - 1) : 0;
  t.settle_n = samples_for(params.settle_time_s, dt);
  t.total = t.start_n + count * t.step_n + t.settle_n + 1;
  while ((t.total - 1 - t.first) % ratio != 0) {
    ++t.settle_n;
    ++t.total;
  }
  t.last = lead_out > 0 ? t.handover_after(count - lead_out - 1) : t.total - 1;
  if (t.last - t.first + 1 > kMaxPatternSamples || t.total > kMaxLongSamples) {
    return report_error(Status::kCapacityExceeded, "gait::plan_walk: pattern too long");
  }
  if (t.ss_n < 2 || t.ds_n < 1) {
    return report_error(Status::kInvalidArgument, "gait::plan_walk: support phase too short");
  }
  if ((t.last - t.first) % ratio != 0) {
    return report_error(Status::kInvalidArgument,
                        "gait::plan_walk: the steps do not span whole keyframes");
  }
  timing = t;
  return Status::kOk;
}

// The footprints of a walk: the standing feet, then the planned ones (the first one swings
// first), and where the feet end.
struct WalkFeet {
  std::array<Footstep, 2> initial = {};
  Side first_swing = Side::kLeft;
  FootstepList planned = {};
  std::size_t clipped = 0;
  std::array<Footstep, 2> final_feet = {};
  float mid_x = 0.0f, mid_y = 0.0f;  // the final feet's midpoint

  // The swing foot's footprint before step i.
  Footstep previous_of(std::size_t i) const {
    if (i < 2) return initial[side_index(planned.steps[i].side)];
    return planned.steps[i - 2];
  }
  // The stance foot's footprint during step i.
  Footstep stance_of(std::size_t i) const {
    if (i == 0) return initial[side_index(other(first_swing))];
    return planned.steps[i - 1];
  }
};

Status plan_feet(const RobotModel& model, const GaitParams& params, Side first_swing,
                 const StepCommand* steps, std::size_t count, WalkFeet& feet) {
  const StartFeet start = standing_feet(params, first_swing);
  feet.initial[side_index(start.stance.side)] = start.stance;
  feet.initial[side_index(start.swing.side)] = start.swing;
  feet.first_swing = first_swing;
  const Status planned = turning_footsteps(start, steps, count, sole_size(model.leg),
                                           params.foot_distance, feet.planned, feet.clipped);
  if (!ok(planned)) return planned;
  feet.final_feet = feet.initial;
  for (std::size_t i = 0; i < count; ++i)
    feet.final_feet[side_index(feet.planned.steps[i].side)] = feet.planned.steps[i];
  feet.mid_x = 0.5f * (feet.final_feet[0].x_m + feet.final_feet[1].x_m);
  feet.mid_y = 0.5f * (feet.final_feet[0].y_m + feet.final_feet[1].y_m);
  return Status::kOk;
}

// Where the ZMP reference sits under a supporting foot: its centre, moved outward (away from
// the other foot) by zmp_outward_m, so the body sways far enough over the stance foot.
Footstep zmp_under(const GaitParams& params, const Footstep& f) {
  const float s = f.side == Side::kLeft ? params.zmp_outward_m : -params.zmp_outward_m;
  Footstep z = f;
  z.x_m -= std::sin(f.yaw_rad) * s;
  z.y_m += std::cos(f.yaw_rad) * s;
  return z;
}

// Sample u of step i: the swing foot lifts, travels and lands in single support; in double
// support the ZMP moves to the next stance foot (or the middle after the last step).
void step_sample(const GaitParams& params, const PatternTiming& t, const WalkFeet& feet,
                 std::size_t count, std::size_t i, std::size_t u, PatternSample& s) {
  for (std::size_t j = 0; j < i; ++j)
    s.feet[side_index(feet.planned.steps[j].side)] = feet.planned.steps[j];
  const Footstep stance = zmp_under(params, feet.stance_of(i));
  const Footstep target = feet.planned.steps[i];
  const std::size_t swing = side_index(target.side);
  if (u < t.ss_n) {
    const float tau = static_cast<float>(u) / static_cast<float>(t.ss_n);
    const Footstep from = feet.previous_of(i);
    const float lift = params.swing_lift_fraction;  // lift first, land flat
    s.feet[swing] = swing_footstep(from, target, smooth01((tau - lift) / (1.0f - 2.0f * lift)));
    s.foot_z_m[swing] = params.step_height_m * 0.5f * (1.0f - std::cos(2.0f * math::kPi * tau));
    s.support[swing] = false;
    s.zmp_ref_x_m = stance.x_m;
    s.zmp_ref_y_m = stance.y_m;
  } else {
    s.feet[swing] = target;
    const float a = static_cast<float>(u - t.ss_n) / static_cast<float>(t.ds_n);
    const Footstep next = zmp_under(params, target);
    const float nx = i + 1 < count ? next.x_m : feet.mid_x;
    const float ny = i + 1 < count ? next.y_m : feet.mid_y;
    s.zmp_ref_x_m = lerp(stance.x_m, nx, a);
    s.zmp_ref_y_m = lerp(stance.y_m, ny, a);
  }
}

// Sample k of the walk: feet, support and ZMP reference (the COM and pelvis come later).
PatternSample walk_sample(const GaitParams& params, const PatternTiming& t, const WalkFeet& feet,
                          std::size_t count, std::size_t k) {
  PatternSample s;
  s.feet = feet.initial;
  s.support = {true, true};
  if (k < t.start_n) {
    const Footstep stance = zmp_under(params, feet.stance_of(0));
    // Hold the ZMP centred for the first half, then shift it to the stance foot.
    const float phase = 2.0f * static_cast<float>(k) / static_cast<float>(t.start_n) - 1.0f;
    const float a = count > 0 ? smooth01(phase) : 0.0f;
    s.zmp_ref_x_m = lerp(0.0f, stance.x_m, a);
    s.zmp_ref_y_m = lerp(0.0f, stance.y_m, a);
  } else if (k < t.start_n + count * t.step_n) {
    step_sample(params, t, feet, count, (k - t.start_n) / t.step_n, (k - t.start_n) % t.step_n, s);
  } else {
    s.feet = feet.final_feet;
    s.zmp_ref_x_m = feet.mid_x;
    s.zmp_ref_y_m = feet.mid_y;
  }
  return s;
}

using PatternSeries = std::array<float, kMaxLongSamples>;

// One axis of the COM at a sample, as the preview control moves it.
struct AxisState {
  float position_m = 0.0f, velocity_m_s = 0.0f, acceleration_m_s2 = 0.0f;
};

// The COM along one axis that tracks `ref` by preview control, with a pre-roll of one preview
// horizon at the initial ZMP, so the controller does not start with a jerk kick from rest (its
// anticipation begins within the pre-roll). `series` holds the reference in and the COM out;
// `at_first` / `at_last` get the state at the pattern's own ends.
Status track_com(const PreviewGains& gains, const PatternTiming& t, PatternSeries& series,
                 AxisState& at_first, AxisState& at_last) {
  const std::size_t pre = gains.preview_steps;
  const std::size_t total = t.total;
  std::array<float, kMaxLongSamples + kMaxPreviewSteps> long_ref{}, long_com{}, velocity{},
      acceleration{};
  for (std::size_t k = 0; k < pre + total; ++k) {
    long_ref[k] = k < pre ? series[0] : series[k - pre];
  }
  const Status tracked = preview_track(gains, long_ref.data(), pre + total, long_com.data(),
                                       velocity.data(), acceleration.data());
  if (!ok(tracked)) return tracked;
  for (std::size_t k = 0; k < total; ++k) series[k] = long_com[k + pre];
  at_first = {long_com[t.first + pre], velocity[t.first + pre], acceleration[t.first + pre]};
  at_last = {long_com[t.last + pre], velocity[t.last + pre], acceleration[t.last + pre]};
  return Status::kOk;
}

// The feet's midpoint and heading at a sample: the frame of a handover there.
struct FeetFrame {
  float x_m = 0.0f, y_m = 0.0f, yaw_rad = 0.0f;
};

FeetFrame feet_frame(const PatternSample& s) {
  return FeetFrame{0.5f * (s.feet[0].x_m + s.feet[1].x_m), 0.5f * (s.feet[0].y_m + s.feet[1].y_m),
                   0.5f * (s.feet[0].yaw_rad + s.feet[1].yaw_rad)};
}

// 1 at 0 falling to 0 at 1 with zero first and second derivatives at both ends (quintic), so
// a correction it weighs starts with its own position, velocity and acceleration.
float fade5(float x) {
  if (x <= 0.0f) return 1.0f;
  if (x >= 1.0f) return 0.0f;
  return 1.0f - x * x * x * (10.0f + x * (-15.0f + 6.0f * x));
}

// Moves the COM at sample `at` into the handover state in `frame`, faded out over `span`
// samples in `direction` (+1 after it, -1 before it): the offset of position, velocity and
// acceleration, continued as a parabola in time, weighed by fade5.
void blend_into_handover(const WalkingHandover& h, const FeetFrame& frame, const AxisState& x,
                         const AxisState& y, std::size_t at, std::size_t span, int direction,
                         float period_s, PatternSeries& com_x, PatternSeries& com_y) {
  const float c = std::cos(frame.yaw_rad), sn = std::sin(frame.yaw_rad);
  const float dpx = frame.x_m + c * h.com_x_m - sn * h.com_y_m - x.position_m;
  const float dpy = frame.y_m + sn * h.com_x_m + c * h.com_y_m - y.position_m;
  const float dvx = c * h.com_vx_m_s - sn * h.com_vy_m_s - x.velocity_m_s;
  const float dvy = sn * h.com_vx_m_s + c * h.com_vy_m_s - y.velocity_m_s;
  const float dax = c * h.com_ax_m_s2 - sn * h.com_ay_m_s2 - x.acceleration_m_s2;
  const float day = sn * h.com_ax_m_s2 + c * h.com_ay_m_s2 - y.acceleration_m_s2;
  for (std::size_t j = 0; j <= span; ++j) {
    const float w = fade5(static_cast<float>(j) / static_cast<float>(span));
    const float tau = static_cast<float>(direction) * static_cast<float>(j) * period_s;
    const std::size_t k = direction > 0 ? at + j : at - j;
    com_x[k] += w * (dpx + tau * (dvx + 0.5f * tau * dax));
    com_y[k] += w * (dpy + tau * (dvy + 0.5f * tau * day));
  }
}

// The largest share of a keyframe's change that one control tick commands: the raised cosine
// sampled at `ratio` ticks per keyframe (1/2 at two ticks per keyframe, pi/(2 ratio) when dense).
float keyframe_tick_factor(std::size_t ratio) {
  float tick_factor = 0.0f;
  for (std::size_t i = 0; i < ratio; ++i) {
    const float a = static_cast<float>(i) / static_cast<float>(ratio);
    const float b = static_cast<float>(i + 1) / static_cast<float>(ratio);
    tick_factor = std::fmax(tick_factor, smooth01(b) - smooth01(a));
  }
  return tick_factor;
}

// The joint targets of sample `s`: `base` with both legs solved for the feet; `worst_gap`
// lowered to the least distance of a leg joint to its limit.
Status sample_joints(const RobotModel& model, const GaitParams& params,
                     const JointArray<float>& base, const PatternSample& s, JointArray<float>& q,
                     float& worst_gap) {
  q = base;
  const Eigen::Matrix3f pelvis = rotation_ypr(s.pelvis_yaw_rad, 0.0f, 0.0f);
  const Eigen::Vector3f pelvis_at(s.pelvis_x_m, s.pelvis_y_m, params.pelvis_height_m);
  for (Side side : {Side::kRight, Side::kLeft}) {
    const std::size_t f = side_index(side);
    FootPose foot;
    foot.sole_m = pelvis.transpose() *
                  (Eigen::Vector3f(s.feet[f].x_m, s.feet[f].y_m, s.foot_z_m[f]) - pelvis_at);
    foot.rotation = rotation_ypr(s.feet[f].yaw_rad - s.pelvis_yaw_rad, 0.0f, 0.0f);
    LegAngles leg{};
    const Status status = leg_inverse(model, side, foot, leg);
    if (!ok(status)) return status;
    for (std::size_t i = 0; i < 6; ++i) {
      const std::size_t j = first_leg_joint(side) + i;
      q[j] = leg[i];
      const float gap = std::fmin(q[j] - model.lower_rad[j], model.upper_rad[j] - q[j]);
      if (gap < worst_gap) worst_gap = gap;
    }
  }
  return Status::kOk;
}

// Raises `peak_fraction` to the highest joint speed, as a fraction of the servo's, of moving
// from `from` to `to` in `period_s` scaled by `factor`.
void raise_peak_speed(const RobotModel& model, const JointArray<float>& from,
                      const JointArray<float>& to, float factor, float period_s,
                      float& peak_fraction) {
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    if (!has_joint(model.joints, j)) continue;  // never driven
    const float speed = factor * std::fabs(to[j] - from[j]) / period_s;
    const float fraction = speed / model.max_velocity_rad_s[j];
    if (fraction > peak_fraction) peak_fraction = fraction;
  }
}

// What a pattern is planned from: its own steps, and steady steps around its walking ends.
struct PatternRequest {
  Side first_swing = Side::kLeft;
  const StepCommand* steps = nullptr;
  std::size_t count = 0;
  PatternEnds ends = {};
  float lead_step_m = 0.0f;                   // the steady stride of the lead steps
  const WalkingHandover* handover = nullptr;  // null: the walking ends stay as planned
};

// Steady steps before a walking begin and after a walking end: an even number (the parity)
// lasting a preview horizon and a step, so the preview sees only steady walking beyond the
// pattern's own end and has settled into it before its start.
std::size_t lead_steps(const GaitParams& params, const PreviewGains& gains) {
  const std::size_t step_n = samples_for(params.step_time_s, params.control_period_s);
  std::size_t n = 2;
  while (n * step_n < gains.preview_steps + step_n) n += 2;
  return n;
}

// Whether the own last step lands as the handover needs: straight ahead of the other foot by
// the stride, at the foot separation, parallel.
bool ends_in_handover(const GaitParams& params, const WalkFeet& feet, std::size_t last,
                      float stride_m) {
  const Footstep& before = feet.planned.steps[last - 1];
  const Footstep& landed = feet.planned.steps[last];
  const Footstep steady =
      place_footstep(before, StepCommand{stride_m, params.foot_separation_m, 0.0f});
  constexpr float kToleranceM = 1e-5f;
  return landed.side == Side::kRight && std::fabs(landed.x_m - steady.x_m) < kToleranceM &&
         std::fabs(landed.y_m - steady.y_m) < kToleranceM &&
         std::fabs(landed.yaw_rad - before.yaw_rad) < kToleranceM;
}

// Plans the request's pattern into `pattern` (null: only `reached` is wanted): the walk with
// its lead steps, the COM by preview control over all of it, the ends fixed (a standing begin
// blended to start exactly centred, a standing end to end at rest over the feet's midpoint,
// walking ends into the handover), and the own samples kept, in the frame of their first.
// `reached` gets the COM at a walking begin before it is blended, in the frame of the feet.
Status plan_pattern(const RobotModel& model, const GaitParams& params, const PreviewGains& gains,
                    const PatternRequest& request, WalkingPattern* pattern,
                    WalkingHandover& reached) {
  const std::size_t count = request.count;
  if (!params_valid(params) || (count > 0 && request.steps == nullptr)) {
    return report_error(Status::kInvalidArgument, "gait::plan_walk: params or steps");
  }
  const float height_m = com_height_m(model, params);
  if (std::fabs(gains.period_s - params.control_period_s) > 1e-6f ||
      std::fabs(gains.com_height_m - height_m) > 1e-4f) {
    return report_error(Status::kInvalidArgument,
                        "gait::plan_walk: gains of another period or height");
  }
  const PatternEnds ends = request.ends;
  const bool walking = ends.begins_walking || ends.ends_walking;
  const std::size_t lead = walking ? lead_steps(params, gains) : 0;
  const std::size_t lead_in = ends.begins_walking ? lead : 0;
  const std::size_t lead_out = ends.ends_walking ? lead : 0;
  const std::size_t long_count = lead_in + count + lead_out;
  if (long_count > kMaxFootsteps) {
    return report_error(Status::kCapacityExceeded, "gait::plan_walk: too many steps");
  }
  std::array<StepCommand, kMaxFootsteps> long_steps{};
  const StepCommand steady{request.lead_step_m, params.foot_separation_m, 0.0f};
  for (std::size_t i = 0; i < long_count; ++i) {
    const bool own = i >= lead_in && i < lead_in + count;
    long_steps[i] = own ? request.steps[i - lead_in] : steady;
  }
  PatternTiming timing;
  Status status = pattern_timing(params, long_count, lead_in, lead_out, timing);
  if (!ok(status)) return status;
  WalkFeet feet;
  status = plan_feet(model, params, lead_in > 0 ? Side::kLeft : request.first_swing,
                     long_steps.data(), long_count, feet);
  if (!ok(status)) return status;
  if (ends.ends_walking &&
      !ends_in_handover(params, feet, lead_in + count - 1, request.lead_step_m)) {
    return report_error(Status::kInvalidArgument,
                        "gait::plan_chained_walk: the last step is not the steady one");
  }

  PatternSeries com_x{}, com_y{};  // the ZMP reference in, the COM out
  for (std::size_t k = 0; k < timing.total; ++k) {
    const PatternSample s = walk_sample(params, timing, feet, long_count, k);
    com_x[k] = s.zmp_ref_x_m;
    com_y[k] = s.zmp_ref_y_m;
  }
  AxisState x_first, x_last, y_first, y_last;
  status = track_com(gains, timing, com_x, x_first, x_last);
  if (ok(status)) status = track_com(gains, timing, com_y, y_first, y_last);
  if (!ok(status)) return status;
  const FeetFrame origin = feet_frame(walk_sample(params, timing, feet, long_count, timing.first));
  reached = WalkingHandover{0.0f,
                            x_first.position_m - origin.x_m,
                            y_first.position_m - origin.y_m,
                            x_first.velocity_m_s,
                            y_first.velocity_m_s,
                            x_first.acceleration_m_s2,
                            y_first.acceleration_m_s2};
  if (pattern == nullptr) return Status::kOk;

  const float dt = params.control_period_s;
  if (!ends.begins_walking) {
    // What the pre-roll moved before t = 0 is blended out over the start time (tiny after the
    // hold), so the pattern starts exactly centred.
    const float sx = -com_x[0], sy = -com_y[0];
    for (std::size_t k = 0; k < timing.start_n; ++k) {
      const float w = 1.0f - smooth01(static_cast<float>(k) / static_cast<float>(timing.start_n));
      com_x[k] += w * sx;
      com_y[k] += w * sy;
    }
  } else if (request.handover != nullptr) {
    blend_into_handover(*request.handover, origin, x_first, y_first, timing.first, timing.step_n, 1,
                        dt, com_x, com_y);
  }
  if (!ends.ends_walking) {
    // The preview's small residual at the end is blended out over the settle time, so the
    // pattern ends exactly at rest over the feet's midpoint.
    const float rx = feet.mid_x - com_x[timing.total - 1];
    const float ry = feet.mid_y - com_y[timing.total - 1];
    const std::size_t blend_from = timing.total - 1 - timing.settle_n;
    for (std::size_t k = blend_from + 1; k < timing.total; ++k) {
      const float w =
          smooth01(static_cast<float>(k - blend_from) / static_cast<float>(timing.settle_n));
      com_x[k] += w * rx;
      com_y[k] += w * ry;
    }
  } else if (request.handover != nullptr) {
    const FeetFrame end = feet_frame(walk_sample(params, timing, feet, long_count, timing.last));
    blend_into_handover(*request.handover, end, x_last, y_last, timing.last, timing.step_n, -1, dt,
                        com_x, com_y);
  }

  WalkingPattern& out = *pattern;  // written only from here on (inputs are validated)
  for (std::size_t k = timing.first; k <= timing.last; ++k) {
    PatternSample s = walk_sample(params, timing, feet, long_count, k);
    for (Footstep& f : s.feet) {
      f.x_m -= origin.x_m;
      f.y_m -= origin.y_m;
    }
    s.zmp_ref_x_m -= origin.x_m;
    s.zmp_ref_y_m -= origin.y_m;
    s.com_x_m = com_x[k] - origin.x_m;
    s.com_y_m = com_y[k] - origin.y_m;
    s.pelvis_yaw_rad = 0.5f * (s.feet[0].yaw_rad + s.feet[1].yaw_rad);
    const float c = std::cos(s.pelvis_yaw_rad), sn = std::sin(s.pelvis_yaw_rad);
    s.pelvis_x_m = s.com_x_m - (c * model.com_x_m - sn * model.com_y_m);
    s.pelvis_y_m = s.com_y_m - (sn * model.com_x_m + c * model.com_y_m);
    out.samples[k - timing.first] = s;
  }
  out.count = timing.last - timing.first + 1;
  out.period_s = dt;
  out.com_height_m = height_m;
  FootstepList own;
  for (std::size_t i = 0; i < count; ++i) {
    own.steps[i] = feet.planned.steps[lead_in + i];
    own.steps[i].x_m -= origin.x_m;
    own.steps[i].y_m -= origin.y_m;
  }
  own.count = count;
  out.footsteps = own;
  out.clipped_steps = feet.clipped;
  // Both ends' frames share the heading 0: the lead steps go straight ahead.
  const FeetFrame end = feet_frame(out.samples[out.count - 1]);
  out.displacement = Displacement{end.x_m, end.y_m, end.yaw_rad};
  return Status::kOk;
}

}  // namespace

StartFeet standing_feet(const GaitParams& params, Side first_swing) {
  const float half = 0.5f * params.foot_separation_m;
  const float swing_y = first_swing == Side::kLeft ? half : -half;
  return StartFeet{Footstep{other(first_swing), 0.0f, -swing_y, 0.0f},
                   Footstep{first_swing, 0.0f, swing_y, 0.0f}};
}

float com_height_m(const RobotModel& model, const GaitParams& params) {
  return params.pelvis_height_m + model.com_z_m;
}

Status plan_walk(const RobotModel& model, const GaitParams& params, const PreviewGains& gains,
                 Side first_swing, const StepCommand* steps, std::size_t count,
                 WalkingPattern& pattern) {
  PatternRequest request;
  request.first_swing = first_swing;
  request.steps = steps;
  request.count = count;
  WalkingHandover reached;
  return plan_pattern(model, params, gains, request, &pattern, reached);
}

StartFeet walking_feet(const GaitParams& params, float step_length_m) {
  const float half_x = 0.5f * step_length_m, half_y = 0.5f * params.foot_separation_m;
  return StartFeet{Footstep{Side::kRight, half_x, -half_y, 0.0f},
                   Footstep{Side::kLeft, -half_x, half_y, 0.0f}};
}

Status walking_handover(const RobotModel& model, const GaitParams& params,
                        const PreviewGains& gains, float step_length_m, WalkingHandover& handover) {
  if (!(step_length_m > 0.0f)) {
    return report_error(Status::kInvalidArgument, "gait::walking_handover: stride");
  }
  const StepCommand steady{step_length_m, params.foot_separation_m, 0.0f};
  const std::array<StepCommand, 2> steps = {steady, steady};
  PatternRequest request;
  request.steps = steps.data();
  request.count = steps.size();
  request.ends = PatternEnds{true, true};
  request.lead_step_m = step_length_m;
  WalkingHandover reached;
  const Status status = plan_pattern(model, params, gains, request, nullptr, reached);
  if (!ok(status)) return status;
  reached.step_length_m = step_length_m;
  handover = reached;
  return Status::kOk;
}

Status plan_chained_walk(const RobotModel& model, const GaitParams& params,
                         const PreviewGains& gains, const WalkingHandover& handover,
                         PatternEnds ends, const StepCommand* steps, std::size_t count,
                         WalkingPattern& pattern) {
  const bool walking = ends.begins_walking || ends.ends_walking;
  if (walking && !(handover.step_length_m > 0.0f)) {
    return report_error(Status::kInvalidArgument, "gait::plan_chained_walk: handover stride");
  }
  if (ends.ends_walking && (count < 2 || count % 2 != 0)) {
    return report_error(Status::kInvalidArgument,
                        "gait::plan_chained_walk: a walk that ends walking takes an even number "
                        "of steps (the left foot first, the right foot last)");
  }
  PatternRequest request;
  request.steps = steps;
  request.count = count;
  request.ends = ends;
  request.lead_step_m = handover.step_length_m;
  request.handover = &handover;
  WalkingHandover reached;
  return plan_pattern(model, params, gains, request, &pattern, reached);
}

Status standing_pose(const RobotModel& model, const GaitParams& params,
                     JointArray<float>& angle_rad) {
  JointArray<float> q = {};
  q[index(Joint::kRightShoulderRoll)] = -params.arm_roll_rad;
  q[index(Joint::kLeftShoulderRoll)] = params.arm_roll_rad;
  q[index(Joint::kNeckPitch)] = params.neck_pitch_rad;
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    if (!has_joint(model.joints, j)) q[j] = 0.0f;  // a joint the robot lacks holds 0
  }
  const float half = 0.5f * params.foot_separation_m;
  for (Side side : {Side::kRight, Side::kLeft}) {
    FootPose foot;
    // The pelvis stands back by the COM offset (plan_walk: pelvis = COM - offset), so the feet
    // sit at +offset in the pelvis frame.
    foot.sole_m =
        Eigen::Vector3f(model.com_x_m, (side == Side::kLeft ? half : -half) + model.com_y_m,
                        -params.pelvis_height_m);
    LegAngles leg{};
    const Status status = leg_inverse(model, side, foot, leg);
    if (!ok(status)) return status;
    for (std::size_t i = 0; i < 6; ++i) q[first_leg_joint(side) + i] = leg[i];
  }
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    if (!(q[j] >= model.lower_rad[j] && q[j] <= model.upper_rad[j])) {
      return report_error(Status::kOutOfRange, "gait::standing_pose: joint beyond its limit");
    }
  }
  angle_rad = q;
  return Status::kOk;
}

Status pattern_to_motion(const RobotModel& model, const GaitParams& params,
                         const WalkingPattern& pattern, const char* name, Motion& motion,
                         MotionReport& report) {
  if (!params_valid(params) || pattern.count < 3) {
    return report_error(Status::kInvalidArgument, "gait::pattern_to_motion: params or pattern");
  }
  const std::size_t ratio = samples_for(params.keyframe_period_s, pattern.period_s);
  if ((pattern.count - 1) % ratio != 0) {
    return report_error(Status::kInvalidArgument,
                        "gait::pattern_to_motion: pattern does not end on a keyframe");
  }
  const std::size_t frames = (pattern.count - 1) / ratio + 1;
  if (frames > config::kMaxKeyframes) {
    return report_error(Status::kCapacityExceeded, "gait::pattern_to_motion: too many keyframes");
  }
  JointArray<float> base{};
  Status status = standing_pose(model, params, base);
  if (!ok(status)) return status;

  Motion out;
  status = set_name(out.name, name);
  if (!ok(status)) return status;
  float worst_gap = 1e9f, peak_fraction = 0.0f, clearance = 1e9f;
  const float tick_factor = keyframe_tick_factor(ratio);
  JointArray<float> previous{};
  for (std::size_t k = 0; k < pattern.count; ++k) {
    JointArray<float> q{};
    const PatternSample& sample = pattern.samples[k];
    status = sample_joints(model, params, base, sample, q, worst_gap);
    if (!ok(status)) return status;
    clearance = std::fmin(clearance,
                          sole_clearance_m(sample.feet[0], sample.feet[1], sole_size(model.leg)));
    // The speed at the control rate, and the one the player commands per control tick.
    if (k > 0) raise_peak_speed(model, previous, q, 1.0f, pattern.period_s, peak_fraction);
    previous = q;
    if (k % ratio == 0) {
      Keyframe frame;
      frame.time_s = static_cast<float>(k) * pattern.period_s;
      frame.angle_rad = q;
      if (out.keyframe_count > 0) {
        raise_peak_speed(model, out.keyframes[out.keyframe_count - 1].angle_rad, q, tick_factor,
                         pattern.period_s, peak_fraction);
      }
      status = add_keyframe(out, frame);
      if (!ok(status)) return status;
    }
  }
  if (peak_fraction > params.speed_margin) {
    return report_error(Status::kOutOfRange, "gait::pattern_to_motion: joint speed over margin");
  }
  out.duration_s = out.keyframes[out.keyframe_count - 1].time_s;
  out.displacement = pattern.displacement;
  out.has_energy = false;
  status = validate(out);
  if (!ok(status)) return status;
  float margin = 0.0f;
  status = zmp_margin(model, pattern, margin);
  if (!ok(status)) return status;
  motion = out;
  report = MotionReport{margin, peak_fraction, worst_gap, clearance};
  return Status::kOk;
}

}  // namespace stride::gait
