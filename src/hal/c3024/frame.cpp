#include "stride/hal/c3024/frame.h"

#include <cstring>

#include "stride/hal/c3024/crc16.h"

namespace stride::hal::c3024 {

Status encode_frame(const Frame& frame, std::uint8_t* out, std::size_t capacity,
                    std::size_t& written) {
  if (frame.length > kMaxPayloadBytes) {
    return report_error(Status::kInvalidArgument, "c3024::encode_frame: payload too long");
  }
  const std::size_t total = frame_bytes(frame.length);
  if (out == nullptr || capacity < total) {
    return report_error(Status::kCapacityExceeded, "c3024::encode_frame: buffer too small");
  }
  out[0] = kSync0;
  out[1] = kSync1;
  out[2] = frame.length;
  out[3] = frame.seq;
  out[4] = frame.command;
  if (frame.length > 0) std::memcpy(out + kHeaderBytes, frame.payload.data(), frame.length);
  const std::uint16_t crc = crc16(out + 2, 3u + frame.length);
  out[kHeaderBytes + frame.length] = static_cast<std::uint8_t>(crc >> 8);
  out[kHeaderBytes + frame.length + 1] = static_cast<std::uint8_t>(crc & 0xFFu);
  written = total;
  return Status::kOk;
}

Status FrameDecoder::push(std::uint8_t byte) {
  if (count_ >= buffer_.size()) {
    return report_error(Status::kCapacityExceeded, "c3024::FrameDecoder::push: call next()");
  }
  buffer_[count_++] = byte;
  return Status::kOk;
}

void FrameDecoder::discard(std::size_t bytes) {
  if (!skipping_) ++counters_.resyncs;
  skipping_ = true;
  counters_.bytes_discarded += static_cast<std::uint32_t>(bytes);
  std::memmove(buffer_.data(), buffer_.data() + bytes, count_ - bytes);
  count_ -= bytes;
}

bool FrameDecoder::next(Frame& frame) {
  while (count_ > 0) {
    if (buffer_[0] != kSync0) {
      discard(1);
      continue;
    }
    if (count_ < 2) return false;
    if (buffer_[1] != kSync1) {
      discard(1);
      continue;
    }
    if (count_ < 3) return false;
    const std::size_t length = buffer_[2];
    if (length > kMaxPayloadBytes) {
      ++counters_.length_errors;
      discard(1);
      continue;
    }
    const std::size_t total = frame_bytes(length);
    if (count_ < total) return false;
    const std::uint16_t expected = crc16(buffer_.data() + 2, 3u + length);
    const auto received = static_cast<std::uint16_t>((buffer_[kHeaderBytes + length] << 8) |
                                                     buffer_[kHeaderBytes + length + 1]);
    if (expected != received) {
      ++counters_.crc_errors;
      discard(1);  // rescan: a real frame may start inside the bad one
      continue;
    }
    frame.length = static_cast<std::uint8_t>(length);
    frame.seq = buffer_[3];
    frame.command = buffer_[4];
    if (length > 0) std::memcpy(frame.payload.data(), buffer_.data() + kHeaderBytes, length);
    std::memmove(buffer_.data(), buffer_.data() + total, count_ - total);
    count_ -= total;
    skipping_ = false;
    ++counters_.frames;
    return true;
  }
  return false;
}

}  // namespace stride::hal::c3024
