#include "c3024_frame_fuzz.h"

#include <cstring>

#include "stride/hal/c3024/frame.h"
#include "stride/hal/c3024/messages.h"

namespace stride::fuzz {
namespace {

void check(bool condition) {
  if (!condition) __builtin_trap();
}

}  // namespace

std::size_t c3024_frames(const std::uint8_t* data, std::size_t size) {
  using namespace hal::c3024;
  FrameDecoder decoder;
  Frame frame;
  std::size_t frames = 0;
  std::uint8_t bytes[kMaxFrameBytes];
  for (std::size_t n = 0; n < size; ++n) {
    check(decoder.push(data[n]) == Status::kOk);
    while (decoder.next(frame)) {
      ++frames;
      check(frame.length <= kMaxPayloadBytes);
      std::size_t written = 0;
      check(encode_frame(frame, bytes, sizeof bytes, written) == Status::kOk);
      // The frame's encoding occurs in the input seen so far (it may end before byte n: a
      // frame behind a corrupt LEN is found only once that bogus candidate fails its CRC).
      check(written <= n + 1);
      check(memmem(data, n + 1, bytes, written) != nullptr);
      JointArray<float> targets{};
      std::uint16_t move_time_ms = 0;
      (void)parse_set_targets(frame, targets, move_time_ms);
      JointArray<hal::ServoStatus> status{};
      (void)parse_status_reply(frame, status);
      bool on = false;
      (void)parse_set_torque(frame, on);
      PingInfo info;
      (void)parse_ping_reply(frame, info);
      hal::Tilt tilt;
      (void)parse_tilt_reply(frame, tilt);
    }
    check(decoder.buffered() < kMaxFrameBytes);
  }
  const DecoderCounters& c = decoder.counters();
  check(c.frames == frames);
  check(c.bytes_discarded <= size);
  return frames;
}

}  // namespace stride::fuzz

#ifdef STRIDE_LIBFUZZER
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  stride::fuzz::c3024_frames(data, size);
  return 0;
}
#endif
