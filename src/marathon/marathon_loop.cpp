#include "stride/marathon/marathon_loop.h"

#include <cmath>

namespace stride::marathon {
namespace {

// The loop's times are float sums of the control period: a time this close to its mark has
// reached it.
constexpr float kTimeSlackS = 1e-4f;

bool to_vision_format(hal::PixelFormat format, vision::PixelFormat& out) {
  switch (format) {
    case hal::PixelFormat::kRgb24: out = vision::PixelFormat::kRgb24; return true;
    case hal::PixelFormat::kBgr24: out = vision::PixelFormat::kBgr24; return true;
    case hal::PixelFormat::kYuyv: out = vision::PixelFormat::kYuyv; return true;
  }
  return false;
}

}  // namespace

MarathonLoop::MarathonLoop(const gait::RobotModel& model, const MarathonLoopConfig& config,
                           hal::Camera& camera, hal::TiltSensor& tilt_sensor, hal::ServoBus& servos,
                           const hal::Clock& clock, hal::FrameBuffer frame,
                           decision::PerceptionWork& work, hal::Gyro* gyro)
    : model_(model),
      config_(config),
      camera_(camera),
      tilt_sensor_(tilt_sensor),
      servos_(servos),
      clock_(clock),
      frame_(frame),
      work_(work),
      gyro_(gyro),
      heading_(config.heading),
      player_(model, config.player) {}

Status MarathonLoop::validate() const {
  if (marathon::validate(config_.loop) != Status::kOk || frame_.data == nullptr) {
    return report_error(Status::kInvalidArgument, "marathon_loop.validate");
  }
  if (!(config_.perception_delay_s >= 0.0f && config_.perception_delay_s <= 2.0f) ||
      hal::validate(config_.heading) != Status::kOk) {
    return report_error(Status::kInvalidArgument, "marathon_loop.validate");
  }
  if (decision::validate(config_.controller, config_.table) != Status::kOk ||
      decision::validate(config_.perception) != Status::kOk) {
    return report_error(Status::kInvalidArgument, "marathon_loop.validate");
  }
  for (std::size_t k = 0; k < config_.table.count; ++k) {
    if (config_.motions[k] == nullptr || !ok(gait::validate(*config_.motions[k]))) {
      return report_error(Status::kInvalidArgument, "marathon_loop.validate");
    }
  }
  return Status::kOk;
}

void MarathonLoop::reset(const JointArray<float>& pose_rad) {
  player_.reset(pose_rad);
  state_ = decision::MarathonState{};
  looked_during_ = kNotLooked;
  idle_since_s_ = -1.0f;
  stopped_ = false;
  cycles_ = 0;
  watched_at_s_ = -1.0f;
  watch_motion_ = kNotLooked;
  watched_marker_ = decision::MarkerCue{};
  watched_during_ = kNotLooked;
  in_flight_ = false;
  heading_.reset();
  heading_now_ = decision::HeadingCue{};
  stood_since_s_ = -1.0f;
}

void MarathonLoop::read_gyro(float time_s, LoopTick& out) {
  if (gyro_ == nullptr) return;
  if (player_.current() != nullptr) {
    stood_since_s_ = -1.0f;
  } else if (stood_since_s_ < 0.0f) {
    stood_since_s_ = time_s;
  }
  hal::YawRate rate;
  out.gyro_status = gyro_->read(rate);
  if (out.gyro_status == Status::kOk) {
    const bool standing =
        stood_since_s_ >= 0.0f && time_s - stood_since_s_ >= config_.heading.still_after_s;
    heading_.update(time_s, rate.rate_rad_s, standing);
    out.yaw_rate_rad_s = rate.rate_rad_s;
  }
  heading_now_.valid = out.gyro_status == Status::kOk && heading_.bias_known();
  heading_now_.heading_rad = heading_.heading_rad();
  out.integrated_heading = heading_now_;
  out.gyro_bias_rad_s = heading_.bias_rad_s();
}

float MarathonLoop::remaining_forward_m() const {
  const gait::Motion* playing = player_.current();
  if (playing == nullptr || !(playing->duration_s > 0.0f)) return 0.0f;
  const float left = 1.0f - player_.motion_time_s() / playing->duration_s;
  return playing->displacement.dx_m * (left > 0.0f ? left : 0.0f);
}

bool MarathonLoop::read_frame(float time_s, bool for_look) {
  sight_ = Sight{};
  sight_.for_look = for_look;
  sight_.frame_time_s = time_s;
  sight_.arrives_s = time_s + config_.perception_delay_s;
  sight_.motion = player_.motions_completed();
  sight_.remaining_forward_m = remaining_forward_m();
  sight_.heading = heading_now_;
  in_flight_ = true;
  hal::FrameBuffer frame = frame_;
  vision::PixelFormat format = vision::PixelFormat::kRgb24;
  if (camera_.grab(frame) != Status::kOk || !to_vision_format(frame.format, format)) {
    ++grab_failures_;
    if (!for_look || ++refusals_in_a_row_ <= kMaxGrabRetries) {
      in_flight_ = false;
      return false;
    }
    refusals_in_a_row_ = 0;
    return true;  // a look on "no line"
  }
  refusals_in_a_row_ = 0;
  sight_.frame_ok = true;
  const vision::ImageView view{frame.data, frame.width, frame.height,
                               static_cast<int>(row_bytes(frame.format, frame.width)), format};
  const std::uint64_t start_us = clock_.now_us();
  sight_.status = decision::perceive_line(config_.perception, view, work_, sight_.seen);
  sight_.perception_us = clock_.now_us() - start_us;
  if (sight_.status != Status::kOk) sight_.seen = decision::Perception{};
  return true;
}

bool MarathonLoop::time_to_watch(float time_s) {
  if (stopped_ || !(config_.loop.watch_period_s > 0.0f) || !config_.perception.detect_markers ||
      player_.current() == nullptr) {
    return false;
  }
  if (watch_motion_ != player_.motions_completed()) {  // a new motion: watch from its start
    watch_motion_ = player_.motions_completed();
    watched_at_s_ = -1.0f;
  }
  if (watched_at_s_ >= 0.0f && time_s - watched_at_s_ < config_.loop.watch_period_s - kTimeSlackS)
    return false;
  watched_at_s_ = time_s;
  return true;
}

bool MarathonLoop::time_to_look(float time_s) {
  if (stopped_) return false;
  const gait::Motion* playing = player_.current();
  if (playing != nullptr) {
    idle_since_s_ = -1.0f;
    if (looked_during_ == player_.motions_completed()) return false;
    return playing->duration_s - player_.motion_time_s() <= config_.loop.look_ahead_s + kTimeSlackS;
  }
  if (idle_since_s_ < 0.0f) idle_since_s_ = time_s;
  // With a gyro the first look waits for its bias, learnt while the robot stands at the start.
  const float settle_s = gyro_ != nullptr && cycles_ == 0
                             ? std::fmax(config_.loop.settle_s, config_.heading.start_stand_s)
                             : config_.loop.settle_s;
  return time_s - idle_since_s_ >= settle_s - kTimeSlackS;
}

void MarathonLoop::arrive(bool finish_crossed, LoopTick& out) {
  in_flight_ = false;
  out.frame_time_s = sight_.frame_time_s;
  out.seen = sight_.seen;
  out.perception_status = sight_.status;
  out.perception_us = sight_.perception_us;
  if (sight_.for_look) {
    decide(finish_crossed, out);
    return;
  }
  out.watched = true;
  if (!sight_.seen.marker.found) return;
  watched_marker_ = sight_.seen.marker;
  // Where it will be at the end of the motion it was seen in.
  watched_marker_.distance_m -= sight_.remaining_forward_m;
  watched_during_ = sight_.motion;
}

void MarathonLoop::decide(bool finish_crossed, LoopTick& out) {
  out.looked = true;
  out.frame_ok = sight_.frame_ok;
  out.marker = out.seen.marker;
  if (!out.marker.found && watched_marker_.found) {
    // Seen while walking: it has come nearer by what the motion walked since (its motion may
    // still be playing when the loop looks ahead).
    out.marker = watched_marker_;
    if (watched_during_ == player_.motions_completed()) {
      out.marker.distance_m += remaining_forward_m();
    }
  }
  watched_marker_ = decision::MarkerCue{};
  if (tilt_sensor_.read(out.tilt) != Status::kOk) out.tilt = hal::Tilt{};
  const decision::TiltCue tilt_cue{out.tilt.roll_rad, out.tilt.pitch_rad};
  out.heading = sight_.heading;
  const std::uint64_t plan_start_us = clock_.now_us();
  out.plan_status =
      decision::control_step(config_.controller, config_.table, state_, out.seen.line, out.marker,
                             tilt_cue, finish_crossed, out.step, out.heading);
  out.plan_us = clock_.now_us() - plan_start_us;
  ++cycles_;
  looked_during_ = player_.current() != nullptr ? player_.motions_completed() : kNotLooked;
  idle_since_s_ = -1.0f;
  if (out.step.motion == decision::kNoMotion) {
    stopped_ = true;
    return;
  }
  const auto entry = static_cast<std::size_t>(out.step.motion);
  out.queued = entry < config_.table.count && config_.motions[entry] != nullptr &&
               player_.enqueue(*config_.motions[entry]) == Status::kOk;
  // A motion the player refuses cannot be walked: stand rather than guess.
  if (!out.queued) stopped_ = true;
}

void MarathonLoop::tick(float time_s, bool finish_crossed, LoopTick& out) {
  out = LoopTick{};
  read_gyro(time_s, out);
  // One perception at a time: a frame is read only when none is under way, and a look due
  // meanwhile waits for it.
  const bool look_due = time_to_look(time_s);
  if (!in_flight_) {
    if (look_due) {
      out.grab_failed = !read_frame(time_s, true);
    } else if (time_to_watch(time_s)) {
      out.grab_failed = !read_frame(time_s, false);
    }
  }
  if (in_flight_ && time_s >= sight_.arrives_s - kTimeSlackS) arrive(finish_crossed, out);
  out.stopped = stopped_;
  player_.tick(out.targets_rad);
  const gait::TiltCorrection& correction = config_.loop.tilt_correction;
  const bool correcting = correction.gain_pitch != 0.0f || correction.gain_roll != 0.0f;
  hal::Tilt balance;
  if (correcting && tilt_sensor_.read(balance) == Status::kOk) {
    std::size_t limited = 0;
    (void)gait::apply_tilt_correction(model_, correction, balance.pitch_rad, balance.roll_rad,
                                      out.targets_rad, limited);
  }
  const auto move_ms =
      static_cast<std::uint16_t>(std::lround(config_.player.control_period_s * 1000.0f));
  out.servo_status = servos_.set_targets(out.targets_rad, move_ms);
}

}  // namespace stride::marathon
