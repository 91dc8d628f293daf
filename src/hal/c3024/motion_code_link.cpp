#include "stride/hal/c3024/motion_code_link.h"

#include <array>

namespace stride::hal::c3024 {

Status MotionCodeLink::play(std::uint8_t code) {
  if (code > config_.max_motion_code) {
    return report_error(Status::kOutOfRange, "c3024::MotionCodeLink::play: code above maximum");
  }
  // A late echo of an earlier code must not acknowledge this one.
  counters_.wrong_echo += static_cast<std::uint32_t>(port_.discard_input());
  const std::uint32_t timeout_ms =
      config_.reply_timeout_ms + (wire_time_us(2, config_.baud) + 999u) / 1000u;
  std::array<std::uint8_t, 16> chunk{};
  for (std::uint32_t attempt = 0; attempt <= config_.retries; ++attempt) {
    if (attempt > 0) ++counters_.retries;
    if (port_.write(&code, 1, config_.write_timeout_ms) != Status::kOk) {
      ++counters_.io_errors;
      return report_error(Status::kIoError, "c3024::MotionCodeLink::play: write failed");
    }
    const std::uint64_t deadline_us = clock_.now_us() + std::uint64_t{timeout_ms} * 1000u;
    bool echoed = false;
    for (;;) {
      const std::uint64_t now_us = clock_.now_us();
      if (now_us >= deadline_us) break;
      const auto remaining_ms = static_cast<std::uint32_t>((deadline_us - now_us + 999u) / 1000u);
      std::size_t received = 0;
      const Status read = port_.read(chunk.data(), chunk.size(), received, remaining_ms);
      if (read == Status::kTimeout) break;
      if (read != Status::kOk) {
        ++counters_.io_errors;
        return report_error(Status::kIoError, "c3024::MotionCodeLink::play: read failed");
      }
      for (std::size_t n = 0; n < received; ++n) {
        if (!echoed && chunk[n] == code) {
          echoed = true;
        } else {
          ++counters_.wrong_echo;
        }
      }
      if (echoed) break;
    }
    if (echoed) {
      ++counters_.sent;
      return Status::kOk;
    }
    ++counters_.timeouts;
  }
  ++counters_.failures;
  return report_error(Status::kTimeout, "c3024::MotionCodeLink::play: no echo after retries");
}

}  // namespace stride::hal::c3024
