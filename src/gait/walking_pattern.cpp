#include "stride/gait/walking_pattern.h"

#include <cmath>

namespace stride::gait {

namespace {

constexpr float kPi = 3.14159265f;

float smooth01(float x) {  // raised cosine 0 -> 1 on [0, 1], flat outside
  if (x <= 0.0f) return 0.0f;
  if (x >= 1.0f) return 1.0f;
  return 0.5f * (1.0f - std::cos(kPi * x));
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

// Signed distance of (px, py) to a convex polygon given counter-clockwise (inside positive).
float signed_distance(const float* xs, const float* ys, std::size_t n, float px, float py) {
  float best = 1e9f;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const float ex = xs[j] - xs[i], ey = ys[j] - ys[i];
    const float length = std::hypot(ex, ey);
    if (length < 1e-9f) continue;
    const float d = (ex * (py - ys[i]) - ey * (px - xs[i])) / length;  // left of edge: inside
    if (d < best) best = d;
  }
  return best;
}

float cross(float ox, float oy, float ax, float ay, float bx, float by) {
  return (ax - ox) * (by - oy) - (ay - oy) * (bx - ox);
}

// Convex hull (Andrew's monotone chain) of up to 8 points, counter-clockwise.
std::size_t convex_hull(float* xs, float* ys, std::size_t n, float* hx, float* hy) {
  for (std::size_t i = 1; i < n; ++i) {  // insertion sort by (x, y)
    for (std::size_t j = i;
         j > 0 && (xs[j] < xs[j - 1] || (xs[j] == xs[j - 1] && ys[j] < ys[j - 1])); --j) {
      const float tx = xs[j], ty = ys[j];
      xs[j] = xs[j - 1];
      ys[j] = ys[j - 1];
      xs[j - 1] = tx;
      ys[j - 1] = ty;
    }
  }
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (k >= 2 && cross(hx[k - 2], hy[k - 2], hx[k - 1], hy[k - 1], xs[i], ys[i]) <= 0.0f) --k;
    hx[k] = xs[i];
    hy[k] = ys[i];
    ++k;
  }
  const std::size_t lower = k + 1;
  for (std::size_t i = n - 1; i-- > 0;) {
    while (k >= lower && cross(hx[k - 2], hy[k - 2], hx[k - 1], hy[k - 1], xs[i], ys[i]) <= 0.0f) {
      --k;
    }
    hx[k] = xs[i];
    hy[k] = ys[i];
    ++k;
  }
  return k - 1;
}

}  // namespace

float com_height_m(const RobotModel& model, const GaitParams& params) {
  return params.pelvis_height_m + model.com_z_m;
}

Status plan_walk(const RobotModel& model, const GaitParams& params, const PreviewGains& gains,
                 Side first_swing, const StepCommand* steps, std::size_t count,
                 WalkingPattern& pattern) {
  if (!params_valid(params) || (count > 0 && steps == nullptr)) return Status::kInvalidArgument;
  const float height_m = com_height_m(model, params);
  if (std::fabs(gains.period_s - params.control_period_s) > 1e-6f ||
      std::fabs(gains.com_height_m - height_m) > 1e-4f) {
    return Status::kInvalidArgument;
  }
  const float dt = params.control_period_s;
  const std::size_t start_n = samples_for(params.start_time_s, dt);
  const std::size_t step_n = samples_for(params.step_time_s, dt);
  const std::size_t ds_n = samples_for(params.step_time_s * params.double_support_ratio, dt);
  const std::size_t ss_n = step_n - ds_n;
  const std::size_t ratio = samples_for(params.keyframe_period_s, dt);
  std::size_t settle_n = samples_for(params.settle_time_s, dt);
  std::size_t total = start_n + count * step_n + settle_n + 1;
  while ((total - 1) % ratio != 0) {
    ++settle_n;
    ++total;
  }
  if (total > kMaxPatternSamples) return Status::kCapacityExceeded;
  if (ss_n < 2 || ds_n < 1) return Status::kInvalidArgument;

  // Footprints: the standing feet, then the planned ones (the first one swings first).
  const float half = 0.5f * params.foot_separation_m;
  std::array<Footstep, 2> initial = {Footstep{Side::kRight, 0.0f, -half, 0.0f},
                                     Footstep{Side::kLeft, 0.0f, half, 0.0f}};
  FootstepList footsteps;
  std::size_t clipped = 0;
  const Status planned = turning_footsteps(initial[side_index(other(first_swing))], steps, count,
                                           params.foot_distance, footsteps, clipped);
  if (!ok(planned)) return planned;

  // Which footprint each foot stands on before and after step i.
  auto previous_of = [&](std::size_t i) -> Footstep {  // swing foot's footprint before step i
    if (i < 2) return initial[side_index(footsteps.steps[i].side)];
    return footsteps.steps[i - 2];
  };
  auto stance_of = [&](std::size_t i) -> Footstep {
    if (i == 0) return initial[side_index(other(first_swing))];
    return footsteps.steps[i - 1];
  };
  // Where the ZMP reference sits under a supporting foot: its centre, moved outward (away from
  // the other foot) by zmp_outward_m, so the body sways far enough over the stance foot.
  auto zmp_under = [&](const Footstep& f) -> Footstep {
    const float s = f.side == Side::kLeft ? params.zmp_outward_m : -params.zmp_outward_m;
    Footstep z = f;
    z.x_m -= std::sin(f.yaw_rad) * s;
    z.y_m += std::cos(f.yaw_rad) * s;
    return z;
  };
  std::array<Footstep, 2> final_feet = initial;
  for (std::size_t i = 0; i < count; ++i)
    final_feet[side_index(footsteps.steps[i].side)] = footsteps.steps[i];
  const float mid_x = 0.5f * (final_feet[0].x_m + final_feet[1].x_m);
  const float mid_y = 0.5f * (final_feet[0].y_m + final_feet[1].y_m);
  const float mid_yaw = 0.5f * (final_feet[0].yaw_rad + final_feet[1].yaw_rad);

  WalkingPattern& out = pattern;  // written only from here on (inputs are validated)
  std::array<float, kMaxPatternSamples> ref_x{}, ref_y{}, com_x{}, com_y{};
  for (std::size_t k = 0; k < total; ++k) {
    PatternSample s;
    s.feet = initial;
    s.support = {true, true};
    float zx = 0.0f, zy = 0.0f;
    if (k < start_n) {
      const Footstep stance = zmp_under(stance_of(0));
      // Hold the ZMP centred for the first half, then shift it to the stance foot.
      const float phase = 2.0f * static_cast<float>(k) / static_cast<float>(start_n) - 1.0f;
      const float a = count > 0 ? smooth01(phase) : 0.0f;
      zx = lerp(0.0f, stance.x_m, a);
      zy = lerp(0.0f, stance.y_m, a);
    } else if (k < start_n + count * step_n) {
      const std::size_t i = (k - start_n) / step_n;
      const std::size_t u = (k - start_n) % step_n;
      for (std::size_t j = 0; j < i; ++j)
        s.feet[side_index(footsteps.steps[j].side)] = footsteps.steps[j];
      const Footstep stance = zmp_under(stance_of(i));
      const Footstep target = footsteps.steps[i];
      const std::size_t swing = side_index(target.side);
      if (u < ss_n) {  // single support: the swing foot lifts, travels, lands
        const float tau = static_cast<float>(u) / static_cast<float>(ss_n);
        const Footstep from = previous_of(i);
        const float lift = params.swing_lift_fraction;  // lift first, land flat
        const float h = smooth01((tau - lift) / (1.0f - 2.0f * lift));
        s.feet[swing] =
            Footstep{target.side, lerp(from.x_m, target.x_m, h), lerp(from.y_m, target.y_m, h),
                     lerp(from.yaw_rad, target.yaw_rad, h)};
        s.foot_z_m[swing] = params.step_height_m * 0.5f * (1.0f - std::cos(2.0f * kPi * tau));
        s.support[swing] = false;
        zx = stance.x_m;
        zy = stance.y_m;
      } else {  // double support: the ZMP moves to the next stance foot (or the middle)
        s.feet[swing] = target;
        const float a = static_cast<float>(u - ss_n) / static_cast<float>(ds_n);
        const Footstep next = zmp_under(target);
        const float nx = i + 1 < count ? next.x_m : mid_x;
        const float ny = i + 1 < count ? next.y_m : mid_y;
        zx = lerp(stance.x_m, nx, a);
        zy = lerp(stance.y_m, ny, a);
      }
    } else {
      s.feet = final_feet;
      zx = mid_x;
      zy = mid_y;
    }
    s.zmp_ref_x_m = zx;
    s.zmp_ref_y_m = zy;
    ref_x[k] = zx;
    ref_y[k] = zy;
    out.samples[k] = s;
  }
  // Track with a pre-roll of one preview horizon at the initial ZMP, so the controller does not
  // start with a jerk kick from rest (its anticipation begins within the pre-roll).
  const std::size_t pre = gains.preview_steps;
  std::array<float, kMaxPatternSamples + kMaxPreviewSteps> long_ref{}, long_com{};
  const std::array<float, kMaxPatternSamples>* refs[2] = {&ref_x, &ref_y};
  std::array<float, kMaxPatternSamples>* coms[2] = {&com_x, &com_y};
  for (std::size_t axis = 0; axis < 2; ++axis) {
    for (std::size_t k = 0; k < pre + total; ++k) {
      long_ref[k] = k < pre ? (*refs[axis])[0] : (*refs[axis])[k - pre];
    }
    const Status tracked =
        preview_track(gains, long_ref.data(), pre + total, long_com.data(), nullptr, nullptr);
    if (!ok(tracked)) return tracked;
    for (std::size_t k = 0; k < total; ++k) (*coms[axis])[k] = long_com[k + pre];
  }
  // What the pre-roll moved before t = 0 is blended out over the start time (tiny after the
  // hold), so the motion starts exactly centred.
  const float sx = -com_x[0], sy = -com_y[0];
  for (std::size_t k = 0; k < start_n; ++k) {
    const float w = 1.0f - smooth01(static_cast<float>(k) / static_cast<float>(start_n));
    com_x[k] += w * sx;
    com_y[k] += w * sy;
  }
  // The preview leaves a small residual at the end: blend it out over the settle time, so the
  // motion ends exactly at rest over the feet's midpoint (the ZMP check sees the blended COM).
  const float rx = mid_x - com_x[total - 1], ry = mid_y - com_y[total - 1];
  const std::size_t blend_from = total - 1 - settle_n;
  for (std::size_t k = 0; k < total; ++k) {
    const float w =
        k <= blend_from
            ? 0.0f
            : smooth01(static_cast<float>(k - blend_from) / static_cast<float>(settle_n));
    PatternSample& s = out.samples[k];
    s.com_x_m = com_x[k] + w * rx;
    s.com_y_m = com_y[k] + w * ry;
    s.pelvis_yaw_rad = 0.5f * (s.feet[0].yaw_rad + s.feet[1].yaw_rad);
    const float c = std::cos(s.pelvis_yaw_rad), sn = std::sin(s.pelvis_yaw_rad);
    s.pelvis_x_m = s.com_x_m - (c * model.com_x_m - sn * model.com_y_m);
    s.pelvis_y_m = s.com_y_m - (sn * model.com_x_m + c * model.com_y_m);
  }
  out.count = total;
  out.period_s = dt;
  out.com_height_m = height_m;
  out.footsteps = footsteps;
  out.clipped_steps = clipped;
  out.displacement = Displacement{mid_x, mid_y, mid_yaw};
  return Status::kOk;
}

Status zmp_margin(const RobotModel& model, const WalkingPattern& pattern, float& margin_m) {
  if (pattern.count < 3 || pattern.count > kMaxPatternSamples) return Status::kInvalidArgument;
  std::array<float, kMaxPatternSamples> cx{}, cy{}, zx{}, zy{};
  for (std::size_t k = 0; k < pattern.count; ++k) {
    cx[k] = pattern.samples[k].com_x_m;
    cy[k] = pattern.samples[k].com_y_m;
  }
  Status status =
      cart_table_zmp(cx.data(), pattern.count, pattern.period_s, pattern.com_height_m, zx.data());
  if (ok(status)) {
    status =
        cart_table_zmp(cy.data(), pattern.count, pattern.period_s, pattern.com_height_m, zy.data());
  }
  if (!ok(status)) return status;
  float worst = 1e9f;
  for (std::size_t k = 0; k < pattern.count; ++k) {
    float d = 0.0f;
    status = support_margin(model, pattern.samples[k], zx[k], zy[k], d);
    if (!ok(status)) return status;
    if (d < worst) worst = d;
  }
  margin_m = worst;
  return Status::kOk;
}

Status support_margin(const RobotModel& model, const PatternSample& s, float x_m, float y_m,
                      float& margin_m) {
  const float hl = 0.5f * model.leg.foot_length_m, hw = 0.5f * model.leg.foot_width_m;
  float xs[8], ys[8];
  std::size_t n = 0;
  for (std::size_t f = 0; f < 2; ++f) {
    if (!s.support[f]) continue;
    const Footstep& foot = s.feet[f];
    const float c = std::cos(foot.yaw_rad), sn = std::sin(foot.yaw_rad);
    const float corners[4][2] = {{hl, hw}, {-hl, hw}, {-hl, -hw}, {hl, -hw}};
    for (const auto& corner : corners) {
      xs[n] = foot.x_m + c * corner[0] - sn * corner[1];
      ys[n] = foot.y_m + sn * corner[0] + c * corner[1];
      ++n;
    }
  }
  if (n == 0) return Status::kInvalidArgument;  // a flight phase has no support polygon
  float hx[9], hy[9];
  const std::size_t hull = convex_hull(xs, ys, n, hx, hy);
  margin_m = signed_distance(hx, hy, hull, x_m, y_m);
  return Status::kOk;
}

Status standing_pose(const RobotModel& model, const GaitParams& params,
                     JointArray<float>& angle_rad) {
  JointArray<float> q = {};
  q[index(Joint::kRightShoulderRoll)] = -params.arm_roll_rad;
  q[index(Joint::kLeftShoulderRoll)] = params.arm_roll_rad;
  q[index(Joint::kNeckPitch)] = params.neck_pitch_rad;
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
    if (!(q[j] >= model.lower_rad[j] && q[j] <= model.upper_rad[j])) return Status::kOutOfRange;
  }
  angle_rad = q;
  return Status::kOk;
}

Status pattern_to_motion(const RobotModel& model, const GaitParams& params,
                         const WalkingPattern& pattern, const char* name, Motion& motion,
                         MotionReport& report) {
  if (!params_valid(params) || pattern.count < 3) return Status::kInvalidArgument;
  const std::size_t ratio = samples_for(params.keyframe_period_s, pattern.period_s);
  if ((pattern.count - 1) % ratio != 0) return Status::kInvalidArgument;
  const std::size_t frames = (pattern.count - 1) / ratio + 1;
  if (frames > config::kMaxKeyframes) return Status::kCapacityExceeded;
  JointArray<float> base{};
  Status status = standing_pose(model, params, base);
  if (!ok(status)) return status;

  Motion out;
  status = set_name(out.name, name);
  if (!ok(status)) return status;
  float worst_gap = 1e9f, peak_fraction = 0.0f;
  // The raised cosine sampled at `ratio` ticks per keyframe: the largest share of a keyframe's
  // change that one tick commands (1/2 at two ticks per keyframe, pi/(2 ratio) when dense).
  float tick_factor = 0.0f;
  for (std::size_t i = 0; i < ratio; ++i) {
    const float a = static_cast<float>(i) / static_cast<float>(ratio);
    const float b = static_cast<float>(i + 1) / static_cast<float>(ratio);
    tick_factor = std::fmax(tick_factor, smooth01(b) - smooth01(a));
  }
  JointArray<float> previous{};
  for (std::size_t k = 0; k < pattern.count; ++k) {
    const PatternSample& s = pattern.samples[k];
    JointArray<float> q = base;
    const Eigen::Matrix3f pelvis = rotation_ypr(s.pelvis_yaw_rad, 0.0f, 0.0f);
    const Eigen::Vector3f pelvis_at(s.pelvis_x_m, s.pelvis_y_m, params.pelvis_height_m);
    for (Side side : {Side::kRight, Side::kLeft}) {
      const std::size_t f = side_index(side);
      FootPose foot;
      foot.sole_m = pelvis.transpose() *
                    (Eigen::Vector3f(s.feet[f].x_m, s.feet[f].y_m, s.foot_z_m[f]) - pelvis_at);
      foot.rotation = rotation_ypr(s.feet[f].yaw_rad - s.pelvis_yaw_rad, 0.0f, 0.0f);
      LegAngles leg{};
      status = leg_inverse(model, side, foot, leg);
      if (!ok(status)) return status;
      for (std::size_t i = 0; i < 6; ++i) {
        const std::size_t j = first_leg_joint(side) + i;
        q[j] = leg[i];
        const float gap = std::fmin(q[j] - model.lower_rad[j], model.upper_rad[j] - q[j]);
        if (gap < worst_gap) worst_gap = gap;
      }
    }
    if (k > 0) {  // speed at the control rate
      for (std::size_t j = 0; j < kNumJoints; ++j) {
        const float speed = std::fabs(q[j] - previous[j]) / pattern.period_s;
        const float fraction = speed / model.max_velocity_rad_s[j];
        if (fraction > peak_fraction) peak_fraction = fraction;
      }
    }
    previous = q;
    if (k % ratio == 0) {
      Keyframe frame;
      frame.time_s = static_cast<float>(k) * pattern.period_s;
      frame.angle_rad = q;
      if (out.keyframe_count > 0) {  // the speed the player commands per control tick
        const Keyframe& last = out.keyframes[out.keyframe_count - 1];
        for (std::size_t j = 0; j < kNumJoints; ++j) {
          const float speed = tick_factor * std::fabs(q[j] - last.angle_rad[j]) / pattern.period_s;
          const float fraction = speed / model.max_velocity_rad_s[j];
          if (fraction > peak_fraction) peak_fraction = fraction;
        }
      }
      status = add_keyframe(out, frame);
      if (!ok(status)) return status;
    }
  }
  if (peak_fraction > params.speed_margin) return Status::kOutOfRange;
  out.duration_s = out.keyframes[out.keyframe_count - 1].time_s;
  out.displacement = pattern.displacement;
  out.has_energy = false;
  status = validate(out);
  if (!ok(status)) return status;
  float margin = 0.0f;
  status = zmp_margin(model, pattern, margin);
  if (!ok(status)) return status;
  motion = out;
  report = MotionReport{margin, peak_fraction, worst_gap};
  return Status::kOk;
}

}  // namespace stride::gait
