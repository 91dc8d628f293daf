// Configuration of the C3024 link (data/hal/c3024.yaml is read into this by the host loader).
#pragma once

#include <array>
#include <cstdint>

#include "stride/config.h"

namespace stride::hal::c3024 {

/// Which protocol the board speaks.
enum class LinkKind : std::uint8_t {
  kMotionCode,  // stock RoboBASIC program: one byte = a stored motion's number, echoed back
  kStreaming,   // custom firmware: framed commands with CRC-16 (frame.h)
};

/// Motion codes a stock board program may reserve; kNoMotionCode when not offered.
inline constexpr std::uint8_t kNoMotionCode = 0xFF;

/// Timing and retry policy of a link, and the motion codes of the motion-code link.
struct LinkConfig {
  LinkKind kind = LinkKind::kMotionCode;
  std::uint32_t baud = 9600;            // 8N1
  std::uint32_t reply_timeout_ms = 50;  // per attempt, after the request left
  std::uint8_t retries = 2;             // extra attempts after the first
  std::uint32_t write_timeout_ms = 200;
  // Motion-code link only.
  std::uint8_t torque_on_code = kNoMotionCode;   // a motion that runs MOTOR G6A..., ALL ON
  std::uint8_t torque_off_code = kNoMotionCode;  // a motion that runs MOTOROFF
  std::uint8_t max_motion_code = 127;            // highest code the board program accepts
};

/// Time on the wire of `bytes` at `baud`, 8N1 (10 bit times per byte), in microseconds.
constexpr std::uint32_t wire_time_us(std::uint32_t bytes, std::uint32_t baud) {
  return baud == 0 ? 0u
                   : static_cast<std::uint32_t>(
                         (static_cast<std::uint64_t>(bytes) * 10u * 1000000u + baud - 1u) / baud);
}

/// Checks a configuration: a standard baud rate, timeouts 1..10000 ms, retries <= 10.
bool valid(const LinkConfig& config);

}  // namespace stride::hal::c3024
