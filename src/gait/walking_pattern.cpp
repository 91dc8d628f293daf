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

// The phases of a walk of `count` steps, in control-period samples.
struct PatternTiming {
  std::size_t start_n = 0;   // first double support
  std::size_t step_n = 0;    // one step
  std::size_t ds_n = 0;      // its double support
  std::size_t ss_n = 0;      // its single support
  std::size_t settle_n = 0;  // last double support, stretched to end on a keyframe
  std::size_t total = 0;     // samples, both ends included
};

Status pattern_timing(const GaitParams& params, std::size_t count, PatternTiming& timing) {
  const float dt = params.control_period_s;
  PatternTiming t;
  t.start_n = samples_for(params.start_time_s, dt);
  t.step_n = samples_for(params.step_time_s, dt);
  t.ds_n = samples_for(params.step_time_s * params.double_support_ratio, dt);
  t.ss_n = t.step_n - t.ds_n;
  const std::size_t ratio = samples_for(params.keyframe_period_s, dt);
  t.settle_n = samples_for(params.settle_time_s, dt);
  t.total = t.start_n + count * t.step_n + t.settle_n + 1;
  while ((t.total - 1) % ratio != 0) {
    ++t.settle_n;
    ++t.total;
  }
  if (t.total > kMaxPatternSamples) {
    return report_error(Status::kCapacityExceeded, "gait::plan_walk: pattern too long");
  }
  if (t.ss_n < 2 || t.ds_n < 1) {
    return report_error(Status::kInvalidArgument, "gait::plan_walk: support phase too short");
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
  float mid_x = 0.0f, mid_y = 0.0f, mid_yaw = 0.0f;  // the final feet's midpoint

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
  feet.mid_yaw = 0.5f * (feet.final_feet[0].yaw_rad + feet.final_feet[1].yaw_rad);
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

using PatternSeries = std::array<float, kMaxPatternSamples>;

// The COM along one axis that tracks `ref` by preview control, with a pre-roll of one preview
// horizon at the initial ZMP, so the controller does not start with a jerk kick from rest (its
// anticipation begins within the pre-roll).
Status track_com(const PreviewGains& gains, const PatternSeries& ref, std::size_t total,
                 PatternSeries& com) {
  const std::size_t pre = gains.preview_steps;
  std::array<float, kMaxPatternSamples + kMaxPreviewSteps> long_ref{}, long_com{};
  for (std::size_t k = 0; k < pre + total; ++k) long_ref[k] = k < pre ? ref[0] : ref[k - pre];
  const Status tracked =
      preview_track(gains, long_ref.data(), pre + total, long_com.data(), nullptr, nullptr);
  if (!ok(tracked)) return tracked;
  for (std::size_t k = 0; k < total; ++k) com[k] = long_com[k + pre];
  return Status::kOk;
}

// The COM and pelvis of every sample: what the pre-roll moved before t = 0 is blended out over
// the start time (tiny after the hold), so the motion starts exactly centred; the preview's
// small residual at the end is blended out over the settle time, so the motion ends exactly at
// rest over the feet's midpoint (the ZMP check sees the blended COM).
void place_com(const RobotModel& model, const PatternTiming& t, const WalkFeet& feet,
               PatternSeries& com_x, PatternSeries& com_y, WalkingPattern& out) {
  const float sx = -com_x[0], sy = -com_y[0];
  for (std::size_t k = 0; k < t.start_n; ++k) {
    const float w = 1.0f - smooth01(static_cast<float>(k) / static_cast<float>(t.start_n));
    com_x[k] += w * sx;
    com_y[k] += w * sy;
  }
  const float rx = feet.mid_x - com_x[t.total - 1], ry = feet.mid_y - com_y[t.total - 1];
  const std::size_t blend_from = t.total - 1 - t.settle_n;
  for (std::size_t k = 0; k < t.total; ++k) {
    const float w =
        k <= blend_from
            ? 0.0f
            : smooth01(static_cast<float>(k - blend_from) / static_cast<float>(t.settle_n));
    PatternSample& s = out.samples[k];
    s.com_x_m = com_x[k] + w * rx;
    s.com_y_m = com_y[k] + w * ry;
    s.pelvis_yaw_rad = 0.5f * (s.feet[0].yaw_rad + s.feet[1].yaw_rad);
    const float c = std::cos(s.pelvis_yaw_rad), sn = std::sin(s.pelvis_yaw_rad);
    s.pelvis_x_m = s.com_x_m - (c * model.com_x_m - sn * model.com_y_m);
    s.pelvis_y_m = s.com_y_m - (sn * model.com_x_m + c * model.com_y_m);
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
  if (!params_valid(params) || (count > 0 && steps == nullptr)) {
    return report_error(Status::kInvalidArgument, "gait::plan_walk: params or steps");
  }
  const float height_m = com_height_m(model, params);
  if (std::fabs(gains.period_s - params.control_period_s) > 1e-6f ||
      std::fabs(gains.com_height_m - height_m) > 1e-4f) {
    return report_error(Status::kInvalidArgument,
                        "gait::plan_walk: gains of another period or height");
  }
  PatternTiming timing;
  Status status = pattern_timing(params, count, timing);
  if (!ok(status)) return status;
  WalkFeet feet;
  status = plan_feet(model, params, first_swing, steps, count, feet);
  if (!ok(status)) return status;

  WalkingPattern& out = pattern;  // written only from here on (inputs are validated)
  PatternSeries ref_x{}, ref_y{}, com_x{}, com_y{};
  for (std::size_t k = 0; k < timing.total; ++k) {
    out.samples[k] = walk_sample(params, timing, feet, count, k);
    ref_x[k] = out.samples[k].zmp_ref_x_m;
    ref_y[k] = out.samples[k].zmp_ref_y_m;
  }
  status = track_com(gains, ref_x, timing.total, com_x);
  if (ok(status)) status = track_com(gains, ref_y, timing.total, com_y);
  if (!ok(status)) return status;
  place_com(model, timing, feet, com_x, com_y, out);
  out.count = timing.total;
  out.period_s = params.control_period_s;
  out.com_height_m = height_m;
  out.footsteps = feet.planned;
  out.clipped_steps = feet.clipped;
  out.displacement = Displacement{feet.mid_x, feet.mid_y, feet.mid_yaw};
  return Status::kOk;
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
