#include "stride/marathon/marathon_loop.h"

#include <cmath>

namespace stride::marathon {
namespace {

// The loop's times are float sums of the control period: a time this close to its mark has
// reached it.
constexpr float kTimeSlackS = 1e-4f;

// A line end carried behind the robot stays this far ahead (0 would mean "unknown").
constexpr float kNearestLineEndM = 0.01f;

bool to_vision_format(hal::PixelFormat format, vision::PixelFormat& out) {
  switch (format) {
    case hal::PixelFormat::kRgb24: out = vision::PixelFormat::kRgb24; return true;
    case hal::PixelFormat::kBgr24: out = vision::PixelFormat::kBgr24; return true;
    case hal::PixelFormat::kYuyv: out = vision::PixelFormat::kYuyv; return true;
  }
  return false;
}

// What a motion moves the robot as the planner sees it: measured where measured.
gait::Displacement planned_displacement(const gait::Motion& motion) {
  return motion.has_measured ? motion.measured : motion.displacement;
}

math::Pose2 pose_of(const gait::Displacement& d) { return {d.dx_m, d.dy_m, d.dtheta_rad}; }

gait::Displacement displacement_of(const math::Pose2& p) { return {p.x_m, p.y_m, p.theta_rad}; }

// sin(x) / x, 1 at 0.
float sinc(float x) { return std::fabs(x) < 1e-4f ? 1.0f : std::sin(x) / x; }

// The point `along` metres along the line from its point beside the robot, and the line's
// direction there, on the arc its curvature gives (a straight line without one).
math::Pose2 point_on_line(const decision::LineCue& line, float along) {
  const float half_bend = 0.5f * line.curvature_per_m * along;
  const float chord = along * sinc(half_bend);
  const float chord_rad = line.heading_rad + half_bend;
  return {chord * std::cos(chord_rad), line.offset_m + chord * std::sin(chord_rad),
          line.heading_rad + 2.0f * half_bend};
}

// The line as the robot will see it once it has walked `ahead`: the point beside the robot
// then, found along the line (Newton's method from the walked distance), and the line's
// direction there, in that frame. Its bend and whether it runs out of view stay; an end in
// view comes nearer by the distance along the line.
decision::LineCue line_after(const decision::LineCue& line, const math::Pose2& ahead) {
  const bool moved = ahead.x_m != 0.0f || ahead.y_m != 0.0f || ahead.theta_rad != 0.0f;
  if (!line.found || !moved) return line;
  const math::Pose2 back = math::inverse(ahead);
  float along = ahead.x_m * std::cos(line.heading_rad) + ahead.y_m * std::sin(line.heading_rad);
  math::Pose2 seen = math::compose(back, point_on_line(line, along));
  for (int i = 0; i < 4; ++i) {
    const float slope = std::cos(seen.theta_rad);  // d(seen.x) / d(along)
    if (!(std::fabs(slope) > 0.1f)) break;         // the line runs across the robot
    along -= seen.x_m / slope;
    seen = math::compose(back, point_on_line(line, along));
  }
  decision::LineCue out = line;
  out.offset_m = seen.y_m;
  out.heading_rad = math::wrap_angle(seen.theta_rad);
  if (!line.runs_out_of_view && line.end_m > 0.0f) {
    out.end_m = std::fmax(line.end_m - along, kNearestLineEndM);
  }
  return out;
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
  bool begins_walking = false, ends_walking = false;
  for (std::size_t k = 0; k < config_.table.count; ++k) {
    if (config_.motions[k] == nullptr || !ok(gait::validate(*config_.motions[k]))) {
      return report_error(Status::kInvalidArgument, "marathon_loop.validate");
    }
    begins_walking = begins_walking || gait::begins_walking(config_.motions[k]->chain);
    ends_walking = ends_walking || gait::ends_walking(config_.motions[k]->chain);
  }
  const auto bridge_ok = [](const gait::Motion* bridge, gait::Chain chain) {
    return bridge != nullptr && bridge->chain == chain && ok(gait::validate(*bridge));
  };
  if ((begins_walking && !bridge_ok(config_.walk_start, gait::Chain::kStart)) ||
      (ends_walking && !bridge_ok(config_.walk_stop, gait::Chain::kStop))) {
    return report_error(Status::kInvalidArgument, "marathon_loop.validate: walk_start, walk_stop");
  }
  return Status::kOk;
}

void MarathonLoop::reset(const JointArray<float>& pose_rad) {
  player_.reset(pose_rad);
  state_ = decision::MarathonState{};
  look_during_ = kNotLooked;
  walking_ = false;
  pending_ = nullptr;
  pending_after_ = nullptr;
  idle_since_s_ = -1.0f;
  stopped_ = false;
  cycles_ = 0;
  watched_at_s_ = -1.0f;
  watch_motion_ = kNotLooked;
  watched_marker_ = decision::MarkerCue{};
  watched_walked_m_ = 0.0f;
  walked_m_ = 0.0f;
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

float MarathonLoop::time_left_fraction() const {
  const gait::Motion* playing = player_.current();
  if (playing == nullptr || !(playing->duration_s > 0.0f)) return 0.0f;
  const float left = 1.0f - player_.motion_time_s() / playing->duration_s;
  return left > 0.0f ? left : 0.0f;
}

bool MarathonLoop::read_frame(float time_s, bool for_look) {
  sight_ = Sight{};
  sight_.for_look = for_look;
  sight_.frame_time_s = time_s;
  sight_.arrives_s = time_s + config_.perception_delay_s;
  if (const gait::Motion* playing = player_.current()) {
    const gait::Displacement d = planned_displacement(*playing);
    const float left = time_left_fraction();
    sight_.ahead = {d.dx_m * left, d.dy_m * left, d.dtheta_rad * left};
    sight_.walked_m = walked_m_ + d.dx_m * (1.0f - left);
  } else {
    sight_.walked_m = walked_m_;
  }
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
    if (pending_ != nullptr || look_during_ != player_.motions_completed()) return false;
    const float ahead_s = gait::ends_walking(playing->chain) ? config_.loop.walk_look_ahead_s
                                                             : config_.loop.look_ahead_s;
    return playing->duration_s - player_.motion_time_s() <= ahead_s + kTimeSlackS;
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
  watched_walked_m_ = sight_.walked_m;
}

void MarathonLoop::decide(bool finish_crossed, LoopTick& out) {
  out.looked = true;
  out.frame_ok = sight_.frame_ok;
  out.marker = out.seen.marker;
  if (!out.marker.found && watched_marker_.found) {
    // Seen while walking: nearer by what the robot walked from that frame to the look's, in
    // whatever motions (a bridge, the motion before); plan_from carries it on from there, as it
    // does the line.
    out.marker = watched_marker_;
    out.marker.distance_m -= sight_.walked_m - watched_walked_m_;
  }
  watched_marker_ = decision::MarkerCue{};
  if (tilt_sensor_.read(out.tilt) != Status::kOk) out.tilt = hal::Tilt{};
  const decision::TiltCue tilt_cue{out.tilt.roll_rad, out.tilt.pitch_rad};
  const std::uint64_t plan_start_us = clock_.now_us();
  // Plan from where the chosen motion begins: the end of the playing one ...
  const decision::MarathonState before = state_;
  plan_from(sight_.ahead, state_, tilt_cue, finish_crossed, out);
  const gait::Motion* next = chosen(out.step);
  const gait::Motion* bridge = bridge_before(next);
  if (bridge != nullptr && next != nullptr) {
    // ... or past the bridge that must come first. The state's last motion is carried past
    // the bridge too, so that it reckons from there; the second plan is kept when it still
    // needs this bridge, else the first is played after it and the bridge is reckoned with it.
    const math::Pose2 bridge_walks = pose_of(planned_displacement(*bridge));
    decision::MarathonState past_bridge = before;
    const decision::Odometry& last = past_bridge.odometry;
    const math::Pose2 last_pose =
        last.pending ? math::Pose2{last.dx_m, last.dy_m, last.dtheta_rad} : math::Pose2{};
    const math::Pose2 carried = math::compose(last_pose, bridge_walks);
    decision::note_motion(past_bridge, carried.x_m, carried.y_m, carried.theta_rad);
    LoopTick second = out;
    plan_from(displacement_of(math::compose(pose_of(sight_.ahead), bridge_walks)), past_bridge,
              tilt_cue, finish_crossed, second);
    const gait::Motion* second_next = chosen(second.step);
    if (second_next != nullptr && bridge_before(second_next) == bridge) {
      state_ = past_bridge;
      out.step = second.step;
      out.plan_status = second.plan_status;
      out.heading = second.heading;
      next = second_next;
    } else {
      const decision::Odometry& noted = state_.odometry;
      const math::Pose2 both =
          math::compose(bridge_walks, math::Pose2{noted.dx_m, noted.dy_m, noted.dtheta_rad});
      decision::note_motion(state_, both.x_m, both.y_m, both.theta_rad);
    }
  }
  out.plan_us = clock_.now_us() - plan_start_us;
  ++cycles_;
  idle_since_s_ = -1.0f;
  queue(bridge, next, out);
}

void MarathonLoop::plan_from(const gait::Displacement& ahead, decision::MarathonState& state,
                             const decision::TiltCue& tilt, bool finish_crossed,
                             LoopTick& out) const {
  const math::Pose2 walked = pose_of(ahead);
  decision::MarkerCue marker = out.marker;
  if (marker.found) marker.distance_m -= ahead.dx_m;
  out.heading = sight_.heading;
  out.heading.heading_rad += ahead.dtheta_rad;
  out.plan_status = decision::control_step(config_.controller, config_.table, state,
                                           line_after(out.seen.line, walked), marker, tilt,
                                           finish_crossed, out.step, out.heading);
}

const gait::Motion* MarathonLoop::chosen(const decision::ControllerStep& step) const {
  if (step.motion == decision::kNoMotion) return nullptr;
  const auto entry = static_cast<std::size_t>(step.motion);
  return entry < config_.table.count ? config_.motions[entry] : nullptr;
}

const gait::Motion* MarathonLoop::bridge_before(const gait::Motion* next) const {
  const bool next_walks = next != nullptr && gait::begins_walking(next->chain);
  if (walking_ && !next_walks) return config_.walk_stop;
  if (!walking_ && next_walks) return config_.walk_start;
  return nullptr;
}

void MarathonLoop::queue(const gait::Motion* bridge, const gait::Motion* next, LoopTick& out) {
  // While a motion plays, the first one queued plays after it; when idle, at once.
  const std::size_t first_plays =
      player_.motions_completed() + (player_.current() != nullptr ? 1 : 0);
  out.bridge = bridge;
  bool queued_bridge = true;
  if (bridge != nullptr) {
    queued_bridge = player_.enqueue(*bridge) == Status::kOk;
    if (queued_bridge) walking_ = gait::ends_walking(bridge->chain);
  }
  if (out.step.motion == decision::kNoMotion) {
    stopped_ = true;
    return;
  }
  if (next != nullptr && queued_bridge && bridge != nullptr && player_.current() != bridge) {
    // The bridge waits behind the playing motion: the chosen one follows once the bridge plays.
    pending_ = next;
    pending_after_ = bridge;
    out.queued = true;
  } else {
    out.queued = next != nullptr && queued_bridge && player_.enqueue(*next) == Status::kOk;
  }
  // A motion the player refuses cannot be walked: stand rather than guess.
  if (!out.queued) {
    stopped_ = true;
    return;
  }
  walking_ = gait::ends_walking(next->chain);
  look_during_ = first_plays + (bridge != nullptr ? 1 : 0);
}

void MarathonLoop::tick(float time_s, bool finish_crossed, LoopTick& out) {
  out = LoopTick{};
  read_gyro(time_s, out);
  if (pending_ != nullptr && player_.current() == pending_after_) {
    if (player_.enqueue(*pending_) != Status::kOk) stopped_ = true;
    pending_ = nullptr;
  }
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
  const gait::Motion* playing = player_.current();
  const std::size_t completed = player_.motions_completed();
  player_.tick(out.targets_rad);
  if (playing != nullptr && player_.motions_completed() != completed) {
    walked_m_ += planned_displacement(*playing).dx_m;
  }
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
