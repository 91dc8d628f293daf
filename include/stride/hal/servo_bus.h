// HAL: the servo bus (the C3024 board on the real robot, ODE joint motors in the simulator).
// One small interface per device; back-ends are siblings (src/hal/c3024, sim/, tests' fakes).
#pragma once

#include <cstdint>

#include "stride/joints.h"
#include "stride/status.h"

namespace stride::hal {

/// What a servo reports about itself.
struct ServoStatus {
  bool responding = false;  // answered the last read
  bool torque_on = false;
  float position_rad = 0.0f;
  float torque_nm = 0.0f;  // measured or estimated load; 0 where the back-end cannot tell
};

class ServoBus {
 public:
  virtual ~ServoBus() = default;

  /// Commands all 24 targets at once, to be reached in `move_time_ms` (0: as fast as allowed).
  /// The targets of one control tick are committed together.
  virtual Status set_targets(const JointArray<float>& target_rad, std::uint16_t move_time_ms) = 0;

  /// Reads every servo's position and status.
  virtual Status read_status(JointArray<ServoStatus>& status) = 0;

  /// Switches the holding torque of all servos on or off.
  virtual Status set_torque(bool on) = 0;
};

}  // namespace stride::hal
