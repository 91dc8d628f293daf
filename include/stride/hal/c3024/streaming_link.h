// The C3024 streaming link's transactions: a request goes out with a sequence number, the
// matching reply must come back within the timeout, else the same frame (same sequence number,
// so the firmware can drop the duplicate) is sent again, up to `retries` times. Stale or foreign
// replies are skipped and counted. Allocation-free; runs over any hal::SerialPort.
#pragma once

#include <cstdint>

#include "stride/hal/c3024/frame.h"
#include "stride/hal/c3024/link_config.h"
#include "stride/hal/c3024/messages.h"
#include "stride/hal/clock.h"
#include "stride/hal/serial_port.h"
#include "stride/hal/servo_bus.h"
#include "stride/hal/tilt_sensor.h"
#include "stride/status.h"

namespace stride::hal::c3024 {

/// Recoverable and unrecoverable events of the link, for telemetry.
struct LinkCounters {
  std::uint32_t requests = 0;       // transactions started
  std::uint32_t completed = 0;      // transactions that got their reply
  std::uint32_t timeouts = 0;       // attempts that got no matching reply in time
  std::uint32_t retries = 0;        // attempts after the first
  std::uint32_t failures = 0;       // transactions given up after all retries
  std::uint32_t naks = 0;           // requests the board refused
  std::uint32_t stale_replies = 0;  // good frames with another sequence number or command
  std::uint32_t io_errors = 0;      // writes or reads the port failed
  std::uint32_t crc_errors = 0;     // from the decoder
  std::uint32_t resyncs = 0;        // from the decoder
  std::uint32_t length_errors = 0;  // from the decoder
};

class StreamingLink {
 public:
  StreamingLink(SerialPort& port, const Clock& clock, const LinkConfig& config)
      : port_(port), clock_(clock), config_(config) {}

  /// Sends `request` (its seq is assigned here) and waits for the reply with command
  /// `reply_command`, retrying per the config. On kOk `reply` holds it. kTimeout after all
  /// attempts, kInvalidArgument on a NAK, kIoError when the port failed; reply untouched then.
  Status transact(Frame& request, std::uint8_t reply_command, Frame& reply);

  /// PING: the board's protocol version and servo count.
  Status ping(PingInfo& info);
  /// SET_TARGETS, acknowledged.
  Status set_targets(const JointArray<float>& target_rad, std::uint16_t move_time_ms);
  /// READ_STATUS.
  Status read_status(JointArray<ServoStatus>& status);
  /// SET_TORQUE, acknowledged.
  Status set_torque(bool on);
  /// READ_TILT: the trunk tilt sensor wired to the board.
  Status read_tilt(Tilt& tilt);

  /// Counters, with the decoder's folded in.
  LinkCounters counters() const;

  const LinkConfig& config() const { return config_; }

 private:
  Status await_reply(std::uint8_t seq, std::uint8_t reply_command, std::uint32_t timeout_ms,
                     Frame& reply);

  SerialPort& port_;
  const Clock& clock_;
  LinkConfig config_;
  FrameDecoder decoder_{};
  LinkCounters counters_{};
  std::uint8_t next_seq_ = 1;
};

}  // namespace stride::hal::c3024
