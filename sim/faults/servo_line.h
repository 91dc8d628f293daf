// The servo commands of the simulated robot on a faulty C3024 streaming link: each command is
// encoded as a SET_TARGETS frame with the core's frame code (stride/hal/c3024), a byte of it
// lost or changed on the line, and the bytes decoded as the board's firmware decodes them (the
// emulator's FrameDecoder and parse_set_targets). Only a command whose frame decodes reaches the
// servos; the rest leave them holding the previous targets.
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "stride/hal/c3024/frame.h"
#include "stride/joints.h"

namespace stride::sim {

/// What happened on the line, cumulative.
struct ServoLineCounters {
  std::uint64_t sent = 0;          // frames the host sent
  std::uint64_t corrupted = 0;     // frames with a byte changed on the line
  std::uint64_t byte_dropped = 0;  // frames with a byte lost on the line
  std::uint64_t applied = 0;       // commands decoded and given to the servos
  std::uint64_t unencodable = 0;   // commands beyond the wire's range, never sent
  /// Applied commands that differ from the frame the host sent with their sequence number: a
  /// corrupted frame the CRC let through. Zero on a sound link.
  std::uint64_t mismatched = 0;
  hal::c3024::DecoderCounters decoder{};
  /// Commands that never reached the servos: sent and not applied, or not encodable.
  std::uint64_t rejected() const { return sent + unencodable - applied; }
};

class ServoLine {
 public:
  enum class Fault : std::uint8_t { kNone, kCorrupt, kDropByte };
  /// A frame as the host sent it.
  struct Sent {
    std::uint8_t seq = 0;
    JointArray<std::int16_t> wire{};
    std::uint16_t move_time_ms = 0;
    Fault fault = Fault::kNone;
  };
  /// A command as the board decoded and applied it; `frames_sent`: frames sent by then.
  struct Applied {
    std::uint64_t frames_sent = 0;
    std::uint8_t seq = 0;
    JointArray<std::int16_t> wire{};
    std::uint16_t move_time_ms = 0;
  };

  /// Per frame: `drop_rate` loses one byte, else `corrupt_rate` changes one (seeded streams).
  ServoLine(double drop_rate, double corrupt_rate, std::uint64_t seed);

  /// Sends one command. True when a frame decoded on the board: `target_rad` and `move_time_ms`
  /// then hold the last command it decoded (the wire's resolution); false leaves them as given.
  bool send(JointArray<float>& target_rad, std::uint16_t& move_time_ms);

  /// Keeps every sent and applied frame (for tests; a long run's log grows by ~100 B a frame).
  void keep_log() { log_ = true; }
  const std::vector<Sent>& sent_log() const { return sent_log_; }
  const std::vector<Applied>& applied_log() const { return applied_log_; }

  ServoLineCounters counters() const;

 private:
  void transmit(std::vector<std::uint8_t>& bytes, Fault fault);
  // The board's side: a decoded frame checked against what was sent with its seq.
  void on_frame(const hal::c3024::Frame& frame);

  double drop_rate_, corrupt_rate_;
  std::mt19937_64 drop_rng_, corrupt_rng_, where_rng_;
  hal::c3024::FrameDecoder decoder_;
  std::uint8_t next_seq_ = 1;
  std::array<Sent, 256> by_seq_{};  // the last frame sent with each sequence number
  bool decoded_ = false;
  JointArray<float> decoded_rad_{};
  std::uint16_t decoded_ms_ = 0;
  ServoLineCounters counters_{};
  bool log_ = false;
  std::vector<Sent> sent_log_;
  std::vector<Applied> applied_log_;
};

}  // namespace stride::sim
