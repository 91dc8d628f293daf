// HAL: monotonic time (wall clock on the robot, simulated time in the simulator).
#pragma once

#include <cstdint>

namespace stride::hal {

class Clock {
 public:
  virtual ~Clock() = default;
  /// Microseconds since an arbitrary fixed start; never goes backwards.
  virtual std::uint64_t now_us() const = 0;
};

}  // namespace stride::hal
