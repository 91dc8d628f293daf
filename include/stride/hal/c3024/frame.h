// Frames of the C3024 streaming link (custom board firmware; docs/c3024-protocol.md):
//   0xA5 0x5A | LEN | SEQ | CMD | PAYLOAD (LEN bytes) | CRC16 high | CRC16 low
// The CRC (CRC-16/CCITT-FALSE) covers LEN, SEQ, CMD and the payload. Encoder and decoder are
// allocation-free; the decoder resynchronises on the next sync pair after garbage or a bad CRC.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "stride/config.h"
#include "stride/status.h"

namespace stride::hal::c3024 {

inline constexpr std::uint8_t kSync0 = 0xA5;
inline constexpr std::uint8_t kSync1 = 0x5A;
/// Sync pair, LEN, SEQ, CMD.
inline constexpr std::size_t kHeaderBytes = 5;
inline constexpr std::size_t kCrcBytes = 2;
inline constexpr std::size_t kMaxPayloadBytes = config::kC3024MaxPayload;
inline constexpr std::size_t kMaxFrameBytes = kHeaderBytes + kMaxPayloadBytes + kCrcBytes;

/// Command bytes. A reply carries the request's command with bit 7 set, or kNak.
enum class Command : std::uint8_t {
  kPing = 0x01,        // -> PING reply: protocol version, servo count, firmware major, minor
  kSetTargets = 0x10,  // u16 move_time_ms, 24 x i16 position (1e-4 rad) -> empty ack
  kReadStatus = 0x11,  // -> 24 x (i16 position 1e-4 rad, u8 flags, i8 load 0.025 N m)
  kSetTorque = 0x12,   // u8 0 off / 1 on -> empty ack
  kReadTilt = 0x13,    // -> i16 roll, i16 pitch (1e-4 rad): the tilt sensor on the board's AD ports
  kNak = 0x7F,         // reply: u8 request command, u8 NakCode
};

/// Bit 7 marks a reply.
inline constexpr std::uint8_t kReplyBit = 0x80;

/// The reply command byte for a request.
constexpr std::uint8_t reply_to(Command request) {
  return static_cast<std::uint8_t>(static_cast<std::uint8_t>(request) | kReplyBit);
}

/// Why the board refused a request.
enum class NakCode : std::uint8_t { kBadLength = 1, kBadValue = 2, kUnknownCommand = 3 };

/// One decoded or to-be-encoded frame.
struct Frame {
  std::uint8_t seq = 0;
  std::uint8_t command = 0;
  std::uint8_t length = 0;  // payload bytes used
  std::array<std::uint8_t, kMaxPayloadBytes> payload{};
};

/// Bytes on the wire of a frame with `payload_bytes` of payload.
constexpr std::size_t frame_bytes(std::size_t payload_bytes) {
  return kHeaderBytes + payload_bytes + kCrcBytes;
}

/// Encodes `frame` into `out` (capacity `capacity`), setting `written`. kInvalidArgument when the
/// length exceeds kMaxPayloadBytes, kCapacityExceeded when `out` is too small (out untouched).
Status encode_frame(const Frame& frame, std::uint8_t* out, std::size_t capacity,
                    std::size_t& written);

/// What the decoder has seen, for telemetry.
struct DecoderCounters {
  std::uint32_t frames = 0;           // good frames delivered
  std::uint32_t crc_errors = 0;       // complete frames whose CRC failed
  std::uint32_t length_errors = 0;    // LEN above kMaxPayloadBytes
  std::uint32_t resyncs = 0;          // runs of bytes skipped to find the next sync pair
  std::uint32_t bytes_discarded = 0;  // bytes skipped while resynchronising
};

/// Byte-at-a-time decoder with resynchronisation: after a bad CRC or length it rescans the
/// bytes it buffered, so a real frame hidden behind garbage is still found.
class FrameDecoder {
 public:
  /// Appends one byte. Call next() until it returns false after every push.
  /// kCapacityExceeded if the buffer is full because next() was not called (byte dropped).
  Status push(std::uint8_t byte);

  /// Extracts the next complete, valid frame into `frame`; false when none is ready.
  bool next(Frame& frame);

  /// Gives up on the partial frame at the head of the buffer (its length byte may be corrupt and
  /// be waiting for bytes that never come): drops its first byte, so next() rescans the rest.
  /// Call when a reply timed out. No-op when nothing is buffered.
  void abandon_partial() {
    if (count_ > 0) discard(1);
  }

  /// Drops any partial frame (the counters are kept).
  void reset() {
    count_ = 0;
    skipping_ = false;
  }

  /// Bytes of an incomplete frame held.
  std::size_t buffered() const { return count_; }

  const DecoderCounters& counters() const { return counters_; }

 private:
  void discard(std::size_t bytes);

  std::array<std::uint8_t, kMaxFrameBytes> buffer_{};
  std::size_t count_ = 0;
  bool skipping_ = false;  // inside a run of discarded bytes (one resync per run)
  DecoderCounters counters_{};
};

}  // namespace stride::hal::c3024
