// Test doubles for the C3024 links: a fake clock, and a serial port whose far end is a function
// of the bytes written (a scripted board), with an idle read advancing the fake clock.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <vector>

#include "stride/hal/clock.h"
#include "stride/hal/serial_port.h"

namespace stride::hal::test {

class FakeClock final : public Clock {
 public:
  std::uint64_t now_us() const override { return now_us_; }
  void advance_ms(std::uint32_t ms) { now_us_ += std::uint64_t{ms} * 1000u; }

 private:
  std::uint64_t now_us_ = 1000000;
};

class FakePort final : public SerialPort {
 public:
  /// Called with every write; returns the bytes the board answers with.
  using Board = std::function<std::vector<std::uint8_t>(const std::uint8_t*, std::size_t)>;

  FakePort(FakeClock& clock, Board board) : clock_(clock), board_(std::move(board)) {}

  Status write(const std::uint8_t* data, std::size_t size, std::uint32_t) override {
    if (fail_writes) return Status::kIoError;
    written.insert(written.end(), data, data + size);
    for (std::uint8_t b : board_(data, size)) rx.push_back(b);
    return Status::kOk;
  }
  Status read(std::uint8_t* data, std::size_t capacity, std::size_t& received,
              std::uint32_t timeout_ms) override {
    received = 0;
    if (rx.empty()) {
      clock_.advance_ms(timeout_ms);
      return Status::kTimeout;
    }
    const std::size_t n = std::min(capacity, std::min(rx.size(), chunk));
    for (std::size_t k = 0; k < n; ++k) {
      data[k] = rx.front();
      rx.pop_front();
    }
    received = n;
    return Status::kOk;
  }
  std::size_t discard_input() override {
    const std::size_t n = rx.size();
    rx.clear();
    return n;
  }

  std::deque<std::uint8_t> rx;
  std::vector<std::uint8_t> written;
  std::size_t chunk = 7;  // deliver replies in odd pieces, as a UART would
  bool fail_writes = false;

 private:
  FakeClock& clock_;
  Board board_;
};

}  // namespace stride::hal::test
