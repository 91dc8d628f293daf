// The C3024 as the core's ServoBus: one class over either link, selected by LinkConfig::kind.
// Over the streaming link all three ServoBus calls work; over the motion-code link the board
// plays stored motions only, so set_targets and read_status answer kNotSupported (never a
// silent no-op) and play_motion is the way to move.
#pragma once

#include <cstddef>
#include <cstdint>

#include "stride/hal/c3024/link_config.h"
#include "stride/hal/c3024/motion_code_link.h"
#include "stride/hal/c3024/streaming_link.h"
#include "stride/hal/clock.h"
#include "stride/hal/serial_port.h"
#include "stride/hal/servo_bus.h"
#include "stride/hal/tilt_sensor.h"

namespace stride::hal::c3024 {

class C3024Bus final : public ServoBus {
 public:
  /// Never heap-allocated: a class-level delete keeps the deleting destructor off the heap.
  static void operator delete(void*, std::size_t) {}

  C3024Bus(SerialPort& port, const Clock& clock, const LinkConfig& config)
      : streaming_(port, clock, config), motion_code_(port, clock, config) {}

  Status set_targets(const JointArray<float>& target_rad, std::uint16_t move_time_ms) override;
  Status read_status(JointArray<ServoStatus>& status) override;
  /// Streaming: SET_TORQUE. Motion code: plays torque_on_code / torque_off_code if configured,
  /// else kNotSupported.
  Status set_torque(bool on) override;

  /// Motion-code link: plays a stored basic motion. kNotSupported on the streaming link.
  Status play_motion(std::uint8_t code);

  /// Streaming link: reads the tilt sensor on the board. kNotSupported on the motion-code link.
  Status read_tilt(Tilt& tilt);

  /// Whether set_targets/read_status work on this link.
  bool supports_targets() const { return kind() == LinkKind::kStreaming; }
  LinkKind kind() const { return streaming_.config().kind; }

  const StreamingLink& streaming() const { return streaming_; }
  const MotionCodeLink& motion_code() const { return motion_code_; }

 private:
  StreamingLink streaming_;
  MotionCodeLink motion_code_;
};

/// The tilt sensor behind a C3024 board (streaming link only; kNotSupported otherwise).
class C3024TiltSensor final : public TiltSensor {
 public:
  /// Never heap-allocated: a class-level delete keeps the deleting destructor off the heap.
  static void operator delete(void*, std::size_t) {}

  explicit C3024TiltSensor(C3024Bus& bus) : bus_(bus) {}
  Status read(Tilt& tilt) override;

 private:
  C3024Bus& bus_;
};

}  // namespace stride::hal::c3024
