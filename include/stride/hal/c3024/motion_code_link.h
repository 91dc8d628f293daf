// The C3024 motion-code link: the stock RoboBASIC program reads one byte with ERX and echoes it
// back (ETX) as the acknowledgement, then plays the stored basic motion of that number
// (docs/c3024-protocol.md; community-described, not confirmed on hardware). While a motion
// plays, the board's program does not read the port, so a code sent then is not echoed.
#pragma once

#include <cstdint>

#include "stride/hal/c3024/link_config.h"
#include "stride/hal/clock.h"
#include "stride/hal/serial_port.h"
#include "stride/status.h"

namespace stride::hal::c3024 {

/// Events of the motion-code link, for telemetry.
struct MotionCodeCounters {
  std::uint32_t sent = 0;        // codes acknowledged by their echo
  std::uint32_t timeouts = 0;    // attempts with no echo in time
  std::uint32_t retries = 0;     // attempts after the first
  std::uint32_t failures = 0;    // codes given up after all retries
  std::uint32_t wrong_echo = 0;  // bytes received that were not the expected echo
  std::uint32_t io_errors = 0;
};

class MotionCodeLink {
 public:
  MotionCodeLink(SerialPort& port, const Clock& clock, const LinkConfig& config)
      : port_(port), clock_(clock), config_(config) {}

  /// Sends basic motion `code` and waits for its echo. kOk only when the echo arrived;
  /// kOutOfRange for a code above max_motion_code; kTimeout after all attempts (the motion
  /// may still have started if only the echo was lost: the stock protocol has no sequence
  /// numbers); kIoError when the port failed.
  Status play(std::uint8_t code);

  const MotionCodeCounters& counters() const { return counters_; }
  const LinkConfig& config() const { return config_; }

 private:
  SerialPort& port_;
  const Clock& clock_;
  LinkConfig config_;
  MotionCodeCounters counters_{};
};

}  // namespace stride::hal::c3024
