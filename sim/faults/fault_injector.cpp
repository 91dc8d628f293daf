#include "faults/fault_injector.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "stride/fault_t.hpp"

namespace stride::sim {
namespace {

// Streams of the injector's draws (fault_stream); the servo line has its own.
constexpr std::uint32_t kFrameDropStream = 1, kFrameLateStream = 2, kFrameCorruptStream = 3,
                        kGarbageStream = 4, kTiltStream = 5;
// Walk times are whole physics steps: this close to a mark has reached it.
constexpr double kTimeSlackS = 1e-6;

std::int32_t count32(std::uint64_t n) {
  return static_cast<std::int32_t>(std::min<std::uint64_t>(n, INT32_MAX));
}

}  // namespace

FaultInjector::FaultInjector(const FaultSpec& spec, std::uint64_t seed, Simulation& sim,
                             int camera_frame_index)
    : spec_(spec),
      sim_(sim),
      camera_frame_index_(camera_frame_index),
      t0_s_(sim.time_s()),
      frame_drop_rng_(fault_stream(seed, kFrameDropStream)),
      frame_late_rng_(fault_stream(seed, kFrameLateStream)),
      frame_corrupt_rng_(fault_stream(seed, kFrameCorruptStream)),
      garbage_rng_(fault_stream(seed, kGarbageStream)),
      tilt_rng_(fault_stream(seed, kTiltStream)),
      stuck_reading_(spec.tilt_stuck.size()),
      push_started_(spec.pushes.size(), false),
      push_force_n_(spec.pushes.size(), Eigen::Vector3d::Zero()) {
  if (spec.servo_link()) {
    servo_line_ = std::make_unique<ServoLine>(spec.servo_drop, spec.servo_corrupt, seed);
  }
}

void FaultInjector::attach(SimServoBus& servos, SimTiltSensor& tilt, SimCamera& camera) {
  servos.set_faults(this);
  tilt.set_faults(this);
  camera.set_faults(this);
}

bool FaultInjector::servo_command(JointArray<float>& target_rad, std::uint16_t& move_time_ms) {
  // The loop writes the servos once every control period: the injector's tick for what is not
  // a device's own (the camera's past poses, the pushes, the telemetry).
  if (spec_.frame_late > 0.0) {
    const double now_s = sim_.time_s();
    poses_.emplace_back(now_s, camera_pose(sim_, camera_frame_index_));
    while (poses_.size() > 1 && poses_[1].first <= now_s - spec_.frame_late_s + kTimeSlackS) {
      poses_.pop_front();
    }
  }
  update_push();
  const bool arrived = servo_line_ == nullptr || servo_line_->send(target_rad, move_time_ms);
  publish();
  return arrived;
}

bool FaultInjector::camera_exposure(vision::CameraPose& pose, double& time_s) {
  ++counters_.frames;
  // Every fault draws for every frame, so each one's stream does not depend on the others.
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const bool drop = unit(frame_drop_rng_) < spec_.frame_drop;
  const bool late = unit(frame_late_rng_) < spec_.frame_late;
  corrupt_next_ = unit(frame_corrupt_rng_) < spec_.frame_corrupt;
  if (drop) {
    ++counters_.frames_dropped;
    corrupt_next_ = false;
    return false;
  }
  if (late && !poses_.empty()) {
    // The latest pose at least frame_late_s old (the oldest kept at the walk's start).
    const double wanted_s = time_s - spec_.frame_late_s + kTimeSlackS;
    auto chosen = poses_.begin();
    for (auto it = poses_.begin(); it != poses_.end() && it->first <= wanted_s; ++it) chosen = it;
    time_s = chosen->first;
    pose = chosen->second;
    ++counters_.frames_late;
  }
  return true;
}

void FaultInjector::camera_frame(hal::FrameBuffer& frame) {
  if (!corrupt_next_) return;
  corrupt_next_ = false;
  ++counters_.frames_corrupted;
  const std::size_t rows = frame.height;
  const std::size_t row = hal::row_bytes(frame.format, frame.width);
  if (rows == 0 || row == 0) return;
  using Pick = std::uniform_int_distribution<std::size_t>;
  if (Pick(0, 1)(garbage_rng_) == 0) {
    // A band of garbage rows, as a transfer that lost its place.
    const std::size_t first = Pick(0, rows - 1)(garbage_rng_);
    const std::size_t count = Pick(1, std::max<std::size_t>(1, rows / 4))(garbage_rng_);
    const std::size_t end = std::min(rows, first + count);
    std::uniform_int_distribution<int> byte(0, 255);
    for (std::size_t i = first * row; i < end * row; ++i) {
      frame.data[i] = static_cast<std::uint8_t>(byte(garbage_rng_));
    }
  } else {
    // Truncated: the rows after the cut never arrived (a cleared buffer, black).
    ++counters_.frames_truncated;
    const std::size_t cut = Pick(rows / 4, rows - 1)(garbage_rng_);
    std::memset(frame.data + cut * row, 0, (rows - cut) * row);
  }
}

void FaultInjector::tilt_reading(hal::Tilt& tilt) {
  ++counters_.tilt_reads;
  if (spec_.tilt_noise_rad > 0.0) {
    std::normal_distribution<double> noise(0.0, spec_.tilt_noise_rad);
    tilt.roll_rad += static_cast<float>(noise(tilt_rng_));
    tilt.pitch_rad += static_cast<float>(noise(tilt_rng_));
    ++counters_.tilt_noisy_reads;
  }
  const double t = walk_time_s();
  for (std::size_t i = 0; i < spec_.tilt_stuck.size(); ++i) {
    const TiltStuck& stuck = spec_.tilt_stuck[i];
    if (t < stuck.start_s - kTimeSlackS || t >= stuck.start_s + stuck.duration_s - kTimeSlackS) {
      continue;
    }
    if (!stuck_reading_[i]) stuck_reading_[i] = tilt;  // what it read when it stuck
    tilt = *stuck_reading_[i];
    ++counters_.tilt_stuck_reads;
    return;
  }
}

void FaultInjector::update_push() {
  const double t = walk_time_s();
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < spec_.pushes.size(); ++i) {
    const Push& push = spec_.pushes[i];
    if (t < push.start_s - kTimeSlackS || t >= push.start_s + push.duration_s - kTimeSlackS) {
      continue;
    }
    if (!push_started_[i]) {
      // Its direction from the robot's heading (the pelvis' yaw) as it starts.
      push_started_[i] = true;
      ++counters_.pushes;
      const Eigen::Vector3d x = sim_.body_pose(0).linear().col(0);
      const double angle = std::atan2(x.y(), x.x()) + push.direction_rad;
      push_force_n_[i] = push.force_n * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0);
    }
    total += push_force_n_[i];
  }
  if (total != push_now_n_) {
    push_now_n_ = total;
    sim_.push_trunk(total);
  }
}

FaultCounters FaultInjector::counters() const {
  FaultCounters c = counters_;
  if (servo_line_) c.servo = servo_line_->counters();
  return c;
}

void FaultInjector::publish() {
  if (telemetry_ == nullptr) return;
  const FaultCounters c = counters();
  fault_t m{};
  m.utime = std::llround(sim_.time_s() * 1e6);
  m.frames = count32(c.frames);
  m.frames_dropped = count32(c.frames_dropped);
  m.frames_late = count32(c.frames_late);
  m.frames_corrupted = count32(c.frames_corrupted);
  m.servo_frames_sent = count32(c.servo.sent);
  m.servo_frames_corrupted = count32(c.servo.corrupted);
  m.servo_frames_byte_dropped = count32(c.servo.byte_dropped);
  m.servo_frames_applied = count32(c.servo.applied);
  m.servo_frames_rejected = count32(c.servo.rejected());
  m.servo_frames_mismatched = count32(c.servo.mismatched);
  m.servo_crc_errors = count32(c.servo.decoder.crc_errors);
  m.servo_resyncs = count32(c.servo.decoder.resyncs);
  m.tilt_reads = count32(c.tilt_reads);
  m.tilt_stuck_reads = count32(c.tilt_stuck_reads);
  m.tilt_noisy_reads = count32(c.tilt_noisy_reads);
  m.pushes = count32(c.pushes);
  for (int i = 0; i < 3; ++i) m.push_force_n[i] = static_cast<float>(push_now_n_[i]);
  telemetry_->publish(host::kChannelFaults, m);
}

nlohmann::ordered_json FaultInjector::summary() const {
  const FaultCounters c = counters();
  nlohmann::ordered_json j;
  j["frames"] = c.frames;
  j["frames_dropped"] = c.frames_dropped;
  j["frames_late"] = c.frames_late;
  j["frames_corrupted"] = c.frames_corrupted;
  j["frames_truncated"] = c.frames_truncated;
  j["servo_link"] = servo_line_ != nullptr ? "c3024" : "direct";
  j["servo_frames_sent"] = c.servo.sent;
  j["servo_frames_corrupted"] = c.servo.corrupted;
  j["servo_frames_byte_dropped"] = c.servo.byte_dropped;
  j["servo_frames_applied"] = c.servo.applied;
  j["servo_frames_rejected"] = c.servo.rejected();
  j["servo_frames_mismatched"] = c.servo.mismatched;
  j["servo_crc_errors"] = c.servo.decoder.crc_errors;
  j["servo_resyncs"] = c.servo.decoder.resyncs;
  j["tilt_reads"] = c.tilt_reads;
  j["tilt_stuck_reads"] = c.tilt_stuck_reads;
  j["tilt_noisy_reads"] = c.tilt_noisy_reads;
  j["pushes"] = c.pushes;
  return j;
}

std::unique_ptr<FaultInjector> attach_faults(const FaultSpec& spec, std::uint64_t seed,
                                             Simulation& sim, int camera_frame_index,
                                             SimServoBus& servos, SimTiltSensor& tilt,
                                             SimCamera& camera, host::Telemetry& telemetry) {
  if (!spec.any()) return nullptr;
  auto injector = std::make_unique<FaultInjector>(spec, seed, sim, camera_frame_index);
  injector->attach(servos, tilt, camera);
  injector->publish_to(&telemetry);
  return injector;
}

}  // namespace stride::sim
