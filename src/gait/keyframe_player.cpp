#include "stride/gait/keyframe_player.h"

#include <cmath>

#include "stride/math/se2.h"

namespace stride::gait {

namespace {

using math::kPi;

float clamp01(float tau) { return tau < 0.0f ? 0.0f : (tau > 1.0f ? 1.0f : tau); }

}  // namespace

float connector_angle(Connector connector, float from_rad, float to_rad, float tau) {
  const float t = clamp01(tau);
  if (connector == Connector::kPaperEq6) {
    return from_rad + 0.5f * (to_rad - from_rad) * std::sin(kPi * t);
  }
  return from_rad + (to_rad - from_rad) * 0.5f * (1.0f - std::cos(kPi * t));
}

float connector_velocity(Connector connector, float from_rad, float to_rad, float duration_s,
                         float tau) {
  const float t = clamp01(tau);
  const float scale = (to_rad - from_rad) * kPi / (2.0f * duration_s);
  if (connector == Connector::kPaperEq6) return scale * std::cos(kPi * t);
  return scale * std::sin(kPi * t);
}

KeyframePlayer::KeyframePlayer(const RobotModel& model, const PlayerParams& params)
    : params_(params) {
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    max_step_rad_[j] = model.max_velocity_rad_s[j] * params.control_period_s;
  }
}

void KeyframePlayer::reset(const JointArray<float>& angle_rad) {
  output_ = angle_rad;
  current_ = nullptr;
  queued_ = nullptr;
  tick_ = 0;
  join_ticks_ = 0;
  segment_ = 0;
  speed_limited_ticks_ = 0;
  motions_completed_ = 0;
}

Status KeyframePlayer::enqueue(const Motion& motion) {
  const Status valid = validate(motion);  // reports what is wrong
  if (!ok(valid)) return valid;
  if (current_ == nullptr) {
    start(motion);
    return Status::kOk;
  }
  if (queued_ != nullptr) return report_error(Status::kCapacityExceeded, "player.enqueue");
  queued_ = &motion;
  return Status::kOk;
}

Status KeyframePlayer::play_now(const Motion& motion) {
  const Status valid = validate(motion);  // reports what is wrong
  if (!ok(valid)) return valid;
  queued_ = nullptr;
  start(motion);
  return Status::kOk;
}

void KeyframePlayer::start(const Motion& motion) {
  current_ = &motion;
  join_from_ = output_;
  tick_ = 0;
  segment_ = 0;
  // Join time: the raised cosine peaks at pi/2 times the mean speed; keep that peak within
  // join_speed_fraction of each servo's speed. No join when already there.
  const JointArray<float>& first = motion.keyframes[0].angle_rad;
  float join_s = 0.0f;
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    const float delta = std::fabs(first[j] - output_[j]);
    if (delta < 1e-5f) continue;
    const float speed = max_step_rad_[j] / params_.control_period_s * params_.join_speed_fraction;
    const float needed = 0.5f * kPi * delta / speed;
    join_s = std::fmax(join_s, std::fmax(needed, params_.min_join_s));
  }
  join_ticks_ = static_cast<std::uint32_t>(std::ceil(join_s / params_.control_period_s - 1e-4f));
}

bool KeyframePlayer::busy() const { return current_ != nullptr || queued_ != nullptr; }

float KeyframePlayer::motion_time_s() const {
  if (current_ == nullptr || tick_ <= join_ticks_) return 0.0f;
  return static_cast<float>(tick_ - join_ticks_) * params_.control_period_s;
}

void KeyframePlayer::desired(JointArray<float>& out) const {
  const Motion& m = *current_;
  if (tick_ <= join_ticks_) {
    const float tau =
        join_ticks_ == 0 ? 1.0f : static_cast<float>(tick_) / static_cast<float>(join_ticks_);
    for (std::size_t j = 0; j < kNumJoints; ++j) {
      out[j] = connector_angle(params_.connector, join_from_[j], m.keyframes[0].angle_rad[j], tau);
    }
    return;
  }
  const float t = motion_time_s();
  std::size_t i = segment_;
  while (i + 1 < m.keyframe_count && m.keyframes[i + 1].time_s <= t) ++i;
  if (i + 1 >= m.keyframe_count) {
    out = m.keyframes[m.keyframe_count - 1].angle_rad;
    return;
  }
  const Keyframe& a = m.keyframes[i];
  const Keyframe& b = m.keyframes[i + 1];
  const float tau = (t - a.time_s) / (b.time_s - a.time_s);
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    out[j] = connector_angle(params_.connector, a.angle_rad[j], b.angle_rad[j], tau);
  }
}

void KeyframePlayer::tick(JointArray<float>& targets_rad) {
  if (current_ != nullptr) {
    ++tick_;
    // Keep the segment search incremental (and the motion end exact in ticks).
    const Motion& m = *current_;
    const float t = motion_time_s();
    while (segment_ + 1 < m.keyframe_count && m.keyframes[segment_ + 1].time_s <= t) ++segment_;
    JointArray<float> want{};
    desired(want);
    bool limited = false;
    for (std::size_t j = 0; j < kNumJoints; ++j) {
      float step = want[j] - output_[j];
      if (step > max_step_rad_[j]) {
        step = max_step_rad_[j];
        limited = true;
      } else if (step < -max_step_rad_[j]) {
        step = -max_step_rad_[j];
        limited = true;
      }
      output_[j] += step;
    }
    if (limited) ++speed_limited_ticks_;
    const std::uint32_t end_tick =
        join_ticks_ +
        static_cast<std::uint32_t>(std::lround(m.duration_s / params_.control_period_s));
    if (tick_ >= end_tick && !limited) {
      ++motions_completed_;
      current_ = nullptr;
      if (queued_ != nullptr) {
        const Motion* next = queued_;
        queued_ = nullptr;
        start(*next);
      }
    }
  }
  targets_rad = output_;
}

Status apply_tilt_correction(const RobotModel& model, const TiltCorrection& correction,
                             float pitch_rad, float roll_rad, JointArray<float>& targets_rad,
                             std::size_t& limited) {
  if (!std::isfinite(pitch_rad) || !std::isfinite(roll_rad) ||
      !(correction.max_correction_rad >= 0.0f) || !std::isfinite(correction.gain_pitch) ||
      !std::isfinite(correction.gain_roll)) {
    return report_error(Status::kInvalidArgument, "gait::apply_tilt_correction");
  }
  const float bound = correction.max_correction_rad;
  auto bounded = [bound](float value) {
    return value > bound ? bound : (value < -bound ? -bound : value);
  };
  const float d_pitch = bounded(correction.gain_pitch * pitch_rad);
  const float d_roll = bounded(correction.gain_roll * roll_rad);
  const Joint joints[4] = {Joint::kRightAnklePitch, Joint::kLeftAnklePitch, Joint::kRightAnkleRoll,
                           Joint::kLeftAnkleRoll};
  std::size_t count = 0;
  for (std::size_t n = 0; n < 4; ++n) {
    const std::size_t j = index(joints[n]);
    float value = targets_rad[j] + (n < 2 ? d_pitch : d_roll);
    if (value > model.upper_rad[j]) {
      value = model.upper_rad[j];
      ++count;
    } else if (value < model.lower_rad[j]) {
      value = model.lower_rad[j];
      ++count;
    }
    targets_rad[j] = value;
  }
  limited = count;
  return Status::kOk;
}

}  // namespace stride::gait
