// Linux back-end of hal::SerialPort: a tty (USB-serial adapter, the board's UART, a pty) in raw
// 8N1 mode, non-blocking, every wait bounded by poll(). libc only, allocation-free.
#pragma once

#include <cstddef>
#include <cstdint>

#include "stride/hal/serial_port.h"

namespace stride::hal {

class TermiosSerialPort final : public SerialPort {
 public:
  /// Never heap-allocated: a class-level delete keeps the deleting destructor off the heap.
  static void operator delete(void*, std::size_t) {}

  TermiosSerialPort() = default;
  ~TermiosSerialPort() override { close(); }
  TermiosSerialPort(const TermiosSerialPort&) = delete;
  TermiosSerialPort& operator=(const TermiosSerialPort&) = delete;

  /// Opens `path` at `baud`, 8N1, raw, no flow control. kNotSupported for a baud rate termios
  /// has no constant for, kIoError when the device cannot be opened or configured (see
  /// last_errno()). A port already open is closed first.
  Status open(const char* path, std::uint32_t baud);

  /// Closes the device (no-op when closed).
  void close();

  bool is_open() const { return fd_ >= 0; }

  /// errno of the last failed system call (0 if none).
  int last_errno() const { return last_errno_; }

  Status write(const std::uint8_t* data, std::size_t size, std::uint32_t timeout_ms) override;
  Status read(std::uint8_t* data, std::size_t capacity, std::size_t& received,
              std::uint32_t timeout_ms) override;
  std::size_t discard_input() override;

 private:
  int fd_ = -1;
  int last_errno_ = 0;
};

/// Whether termios has a speed constant for `baud`.
bool termios_supports_baud(std::uint32_t baud);

}  // namespace stride::hal
