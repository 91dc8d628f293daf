// HAL: a byte-oriented serial line (termios on Linux, a pty in the emulator tests, a fake in
// unit tests). The C3024 links are written against this, so their logic is core code.
#pragma once

#include <cstddef>
#include <cstdint>

#include "stride/status.h"

namespace stride::hal {

/// A full-duplex byte stream with bounded waits. No call blocks longer than its timeout.
class SerialPort {
 public:
  virtual ~SerialPort() = default;

  /// Writes all `size` bytes within `timeout_ms` (kTimeout if the line would not take them all;
  /// bytes already written stay written), kIoError if the line failed.
  virtual Status write(const std::uint8_t* data, std::size_t size, std::uint32_t timeout_ms) = 0;

  /// Waits up to `timeout_ms` for at least one byte, then returns what is available (at most
  /// `capacity`) in `data` and its count in `received`. kTimeout when nothing arrived (received
  /// is set to 0), kIoError if the line failed.
  virtual Status read(std::uint8_t* data, std::size_t capacity, std::size_t& received,
                      std::uint32_t timeout_ms) = 0;

  /// Drops every byte received and not yet read. Returns how many were dropped.
  virtual std::size_t discard_input() = 0;
};

}  // namespace stride::hal
