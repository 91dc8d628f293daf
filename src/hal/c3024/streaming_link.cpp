#include "stride/hal/c3024/streaming_link.h"
#include "stride/config.h"

#include <array>

namespace stride::hal::c3024 {
namespace {

constexpr std::size_t kReadChunk = config::kC3024ReadChunk;

}  // namespace

Status StreamingLink::await_reply(std::uint8_t seq, std::uint8_t reply_command,
                                  std::uint32_t timeout_ms, Frame& reply) {
  const std::uint64_t deadline_us = clock_.now_us() + std::uint64_t{timeout_ms} * 1000u;
  const std::uint8_t request_command = static_cast<std::uint8_t>(reply_command & ~kReplyBit);
  std::array<std::uint8_t, kReadChunk> chunk{};
  Frame frame;
  bool found = false;
  bool nak = false;
  // Frames already buffered (behind an abandoned partial one) are looked at before reading.
  auto drain = [&] {
    while (decoder_.next(frame)) {
      if (found || nak) {
        ++counters_.stale_replies;  // a duplicate behind the answer
      } else if (frame.seq == seq && frame.command == reply_command) {
        reply = frame;
        found = true;
      } else if (frame.seq == seq && frame.command == static_cast<std::uint8_t>(Command::kNak) &&
                 frame.length == 2 && frame.payload[0] == request_command) {
        nak = true;
      } else {
        ++counters_.stale_replies;
      }
    }
  };
  drain();
  for (;;) {
    if (found) return Status::kOk;
    if (nak) return Status::kInvalidArgument;
    const std::uint64_t now_us = clock_.now_us();
    if (now_us >= deadline_us) return Status::kTimeout;
    const auto remaining_ms = static_cast<std::uint32_t>((deadline_us - now_us + 999u) / 1000u);
    std::size_t received = 0;
    const Status read = port_.read(chunk.data(), chunk.size(), received, remaining_ms);
    if (read == Status::kTimeout) return Status::kTimeout;
    if (read != Status::kOk) {
      ++counters_.io_errors;
      return Status::kIoError;
    }
    for (std::size_t n = 0; n < received; ++n) {
      if (decoder_.push(chunk[n]) != Status::kOk) decoder_.reset();
      drain();
    }
  }
}

Status StreamingLink::transact(Frame& request, std::uint8_t reply_command, Frame& reply) {
  ++counters_.requests;
  request.seq = next_seq_;
  next_seq_ = static_cast<std::uint8_t>(next_seq_ == 255 ? 1 : next_seq_ + 1);
  std::array<std::uint8_t, kMaxFrameBytes> bytes{};
  std::size_t size = 0;
  const Status encoded = encode_frame(request, bytes.data(), bytes.size(), size);
  if (encoded != Status::kOk) return encoded;
  // Each attempt waits for the request and the longest reply to cross the wire, plus the
  // configured turnaround.
  const std::uint32_t wire_ms =
      (wire_time_us(static_cast<std::uint32_t>(size + kMaxFrameBytes), config_.baud) + 999u) /
      1000u;
  const std::uint32_t timeout_ms = config_.reply_timeout_ms + wire_ms;
  Frame answer;
  for (std::uint32_t attempt = 0; attempt <= config_.retries; ++attempt) {
    if (attempt > 0) ++counters_.retries;
    const Status wrote = port_.write(bytes.data(), size, config_.write_timeout_ms);
    if (wrote != Status::kOk) {
      ++counters_.io_errors;
      return report_error(Status::kIoError, "c3024::StreamingLink: write failed");
    }
    const Status got = await_reply(request.seq, reply_command, timeout_ms, answer);
    if (got == Status::kOk) {
      ++counters_.completed;
      reply = answer;
      return Status::kOk;
    }
    if (got == Status::kInvalidArgument) {
      ++counters_.naks;
      return report_error(Status::kInvalidArgument, "c3024::StreamingLink: board sent NAK");
    }
    if (got == Status::kIoError) {
      return report_error(Status::kIoError, "c3024::StreamingLink: read failed");
    }
    ++counters_.timeouts;
    decoder_.abandon_partial();  // a corrupt LEN must not swallow the retry's reply
  }
  ++counters_.failures;
  return report_error(Status::kTimeout, "c3024::StreamingLink: no reply after retries");
}

Status StreamingLink::ping(PingInfo& info) {
  Frame request;
  make_empty(Command::kPing, request);
  Frame reply;
  const Status status = transact(request, reply_to(Command::kPing), reply);
  if (status != Status::kOk) return status;
  PingInfo parsed;
  if (parse_ping_reply(reply, parsed) != Status::kOk) {
    return report_error(Status::kCorrupt, "c3024::StreamingLink::ping: malformed reply");
  }
  info = parsed;
  return Status::kOk;
}

Status StreamingLink::set_targets(const JointArray<float>& target_rad, std::uint16_t move_time_ms) {
  Frame request;
  const Status made = make_set_targets(target_rad, move_time_ms, request);
  if (made != Status::kOk) return made;
  Frame reply;
  const Status status = transact(request, reply_to(Command::kSetTargets), reply);
  if (status != Status::kOk) return status;
  if (reply.length != 0) {
    return report_error(Status::kCorrupt, "c3024::StreamingLink::set_targets: malformed ack");
  }
  return Status::kOk;
}

Status StreamingLink::read_status(JointArray<ServoStatus>& status) {
  Frame request;
  make_empty(Command::kReadStatus, request);
  Frame reply;
  const Status got = transact(request, reply_to(Command::kReadStatus), reply);
  if (got != Status::kOk) return got;
  JointArray<ServoStatus> parsed{};
  if (parse_status_reply(reply, parsed) != Status::kOk) {
    return report_error(Status::kCorrupt, "c3024::StreamingLink::read_status: malformed reply");
  }
  status = parsed;
  return Status::kOk;
}

Status StreamingLink::set_torque(bool on) {
  Frame request;
  make_set_torque(on, request);
  Frame reply;
  const Status status = transact(request, reply_to(Command::kSetTorque), reply);
  if (status != Status::kOk) return status;
  if (reply.length != 0) {
    return report_error(Status::kCorrupt, "c3024::StreamingLink::set_torque: malformed ack");
  }
  return Status::kOk;
}

Status StreamingLink::read_tilt(Tilt& tilt) {
  Frame request;
  make_empty(Command::kReadTilt, request);
  Frame reply;
  const Status got = transact(request, reply_to(Command::kReadTilt), reply);
  if (got != Status::kOk) return got;
  Tilt parsed;
  if (parse_tilt_reply(reply, parsed) != Status::kOk) {
    return report_error(Status::kCorrupt, "c3024::StreamingLink::read_tilt: malformed reply");
  }
  tilt = parsed;
  return Status::kOk;
}

LinkCounters StreamingLink::counters() const {
  LinkCounters counters = counters_;
  counters.crc_errors = decoder_.counters().crc_errors;
  counters.resyncs = decoder_.counters().resyncs;
  counters.length_errors = decoder_.counters().length_errors;
  return counters;
}

}  // namespace stride::hal::c3024
