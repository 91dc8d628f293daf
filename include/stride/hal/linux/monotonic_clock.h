// Linux back-end of hal::Clock: CLOCK_MONOTONIC.
#pragma once

#include <cstddef>
#include <cstdint>

#include "stride/hal/clock.h"

namespace stride::hal {

class MonotonicClock final : public Clock {
 public:
  /// Never heap-allocated: a class-level delete keeps the deleting destructor off the heap.
  static void operator delete(void*, std::size_t) {}

  /// Microseconds of CLOCK_MONOTONIC.
  std::uint64_t now_us() const override;
};

}  // namespace stride::hal
