// Linux back-end of hal::Clock: CLOCK_MONOTONIC.
#pragma once

#include <cstdint>

#include "stride/hal/clock.h"

namespace stride::hal {

class MonotonicClock final : public Clock {
 public:
  /// Microseconds of CLOCK_MONOTONIC.
  std::uint64_t now_us() const override;
};

}  // namespace stride::hal
