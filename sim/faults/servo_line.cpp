#include "faults/servo_line.h"

#include "faults/fault_spec.h"
#include "stride/hal/c3024/messages.h"

namespace stride::sim {
namespace {

namespace c3024 = hal::c3024;

// Streams of the line's draws (fault_stream).
constexpr std::uint32_t kDropStream = 11, kCorruptStream = 12, kWhereStream = 13;

// A SET_TARGETS payload's move time and wire angles (little-endian u16, then 24 x i16).
void read_payload(const c3024::Frame& frame, JointArray<std::int16_t>& wire,
                  std::uint16_t& move_time_ms) {
  const auto u16 = [&frame](std::size_t at) {
    return static_cast<std::uint16_t>(frame.payload[at] | (frame.payload[at + 1] << 8));
  };
  move_time_ms = u16(0);
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    wire[i] = static_cast<std::int16_t>(u16(2 + 2 * i));
  }
}

}  // namespace

ServoLine::ServoLine(double drop_rate, double corrupt_rate, std::uint64_t seed)
    : drop_rate_(drop_rate),
      corrupt_rate_(corrupt_rate),
      drop_rng_(fault_stream(seed, kDropStream)),
      corrupt_rng_(fault_stream(seed, kCorruptStream)),
      where_rng_(fault_stream(seed, kWhereStream)) {}

bool ServoLine::send(JointArray<float>& target_rad, std::uint16_t& move_time_ms) {
  c3024::Frame frame;
  if (c3024::make_set_targets(target_rad, move_time_ms, frame) != Status::kOk) {
    ++counters_.unencodable;
    return false;
  }
  frame.seq = next_seq_++;
  std::vector<std::uint8_t> bytes(c3024::kMaxFrameBytes);
  std::size_t size = 0;
  if (c3024::encode_frame(frame, bytes.data(), bytes.size(), size) != Status::kOk) {
    ++counters_.unencodable;
    return false;
  }
  bytes.resize(size);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const bool drop = unit(drop_rng_) < drop_rate_;
  const bool corrupt = unit(corrupt_rng_) < corrupt_rate_;
  Sent sent;
  sent.seq = frame.seq;
  read_payload(frame, sent.wire, sent.move_time_ms);
  sent.fault = drop ? Fault::kDropByte : (corrupt ? Fault::kCorrupt : Fault::kNone);
  by_seq_[sent.seq] = sent;
  ++counters_.sent;
  if (log_) sent_log_.push_back(sent);
  decoded_ = false;
  transmit(bytes, sent.fault);
  if (!decoded_) return false;
  target_rad = decoded_rad_;
  move_time_ms = decoded_ms_;
  return true;
}

void ServoLine::transmit(std::vector<std::uint8_t>& bytes, Fault fault) {
  const std::size_t at =
      std::uniform_int_distribution<std::size_t>(0, bytes.size() - 1)(where_rng_);
  if (fault == Fault::kDropByte) {
    ++counters_.byte_dropped;
    bytes.erase(bytes.begin() + static_cast<std::ptrdiff_t>(at));
  } else if (fault == Fault::kCorrupt) {
    ++counters_.corrupted;
    const auto flip = std::uniform_int_distribution<unsigned>(1, 255)(where_rng_);
    bytes[at] = static_cast<std::uint8_t>(bytes[at] ^ flip);
  }
  // The board's receive path, byte by byte as the emulator's.
  for (const std::uint8_t byte : bytes) {
    if (decoder_.push(byte) != Status::kOk) decoder_.reset();
    c3024::Frame frame;
    while (decoder_.next(frame)) on_frame(frame);
  }
}

void ServoLine::on_frame(const c3024::Frame& frame) {
  JointArray<float> target{};
  std::uint16_t move_ms = 0;
  if (c3024::parse_set_targets(frame, target, move_ms) != Status::kOk) return;
  Applied applied;
  applied.frames_sent = counters_.sent;
  applied.seq = frame.seq;
  read_payload(frame, applied.wire, applied.move_time_ms);
  const Sent& sent = by_seq_[frame.seq];
  if (sent.wire != applied.wire || sent.move_time_ms != applied.move_time_ms) {
    ++counters_.mismatched;
  }
  ++counters_.applied;
  if (log_) applied_log_.push_back(applied);
  decoded_ = true;
  decoded_rad_ = target;
  decoded_ms_ = move_ms;
}

ServoLineCounters ServoLine::counters() const {
  ServoLineCounters c = counters_;
  c.decoder = decoder_.counters();
  return c;
}

}  // namespace stride::sim
