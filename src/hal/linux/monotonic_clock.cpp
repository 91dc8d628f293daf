#include "stride/hal/linux/monotonic_clock.h"

#include <time.h>

namespace stride::hal {

std::uint64_t MonotonicClock::now_us() const {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000000u +
         static_cast<std::uint64_t>(ts.tv_nsec) / 1000u;
}

}  // namespace stride::hal
