#include "stride/hal/c3024/c3024_bus.h"

namespace stride::hal::c3024 {

Status C3024Bus::set_targets(const JointArray<float>& target_rad, std::uint16_t move_time_ms) {
  if (kind() != LinkKind::kStreaming) return Status::kNotSupported;
  return streaming_.set_targets(target_rad, move_time_ms);
}

Status C3024Bus::read_status(JointArray<ServoStatus>& status) {
  if (kind() != LinkKind::kStreaming) return Status::kNotSupported;
  return streaming_.read_status(status);
}

Status C3024Bus::set_torque(bool on) {
  if (kind() == LinkKind::kStreaming) return streaming_.set_torque(on);
  const std::uint8_t code =
      on ? motion_code_.config().torque_on_code : motion_code_.config().torque_off_code;
  if (code == kNoMotionCode) return Status::kNotSupported;
  return motion_code_.play(code);
}

Status C3024Bus::play_motion(std::uint8_t code) {
  if (kind() != LinkKind::kMotionCode) return Status::kNotSupported;
  return motion_code_.play(code);
}

Status C3024Bus::read_tilt(Tilt& tilt) {
  if (kind() != LinkKind::kStreaming) return Status::kNotSupported;
  return streaming_.read_tilt(tilt);
}

Status C3024TiltSensor::read(Tilt& tilt) { return bus_.read_tilt(tilt); }

}  // namespace stride::hal::c3024
