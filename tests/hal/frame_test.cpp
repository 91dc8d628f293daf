// The C3024 frame codec: round trips, every single-bit corruption caught, resynchronisation
// after garbage, and a deterministic random-input run (the libFuzzer target's invariants).
#include "stride/hal/c3024/frame.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "allocation_guard.h"
#include "core_errors.h"
#include "stride/hal/c3024/crc16.h"

namespace stride::hal::c3024 {
namespace {

class FrameTest : public stride::test::CoreTest {};

Frame make_frame(std::uint8_t seq, std::uint8_t command, std::size_t length, std::uint32_t seed) {
  Frame frame;
  frame.seq = seq;
  frame.command = command;
  frame.length = static_cast<std::uint8_t>(length);
  std::mt19937 rng(seed);
  for (std::size_t n = 0; n < length; ++n) frame.payload[n] = static_cast<std::uint8_t>(rng());
  return frame;
}

std::vector<std::uint8_t> encode(const Frame& frame) {
  std::vector<std::uint8_t> bytes(kMaxFrameBytes);
  std::size_t written = 0;
  EXPECT_EQ(encode_frame(frame, bytes.data(), bytes.size(), written), Status::kOk);
  bytes.resize(written);
  return bytes;
}

bool same(const Frame& a, const Frame& b) {
  if (a.seq != b.seq || a.command != b.command || a.length != b.length) return false;
  for (std::size_t n = 0; n < a.length; ++n) {
    if (a.payload[n] != b.payload[n]) return false;
  }
  return true;
}

std::vector<Frame> decode_all(FrameDecoder& decoder, const std::vector<std::uint8_t>& bytes) {
  std::vector<Frame> frames;
  Frame frame;
  for (std::uint8_t b : bytes) {
    EXPECT_EQ(decoder.push(b), Status::kOk);
    while (decoder.next(frame)) frames.push_back(frame);
  }
  return frames;
}

TEST_F(FrameTest, LayoutIsSyncLenSeqCmdPayloadCrcBigEndian) {
  Frame frame = make_frame(0x42, 0x10, 3, 1);
  const auto bytes = encode(frame);
  ASSERT_EQ(bytes.size(), frame_bytes(3));
  EXPECT_EQ(bytes[0], 0xA5);
  EXPECT_EQ(bytes[1], 0x5A);
  EXPECT_EQ(bytes[2], 3);
  EXPECT_EQ(bytes[3], 0x42);
  EXPECT_EQ(bytes[4], 0x10);
  const std::uint16_t crc = crc16_bitwise(bytes.data() + 2, 6);
  EXPECT_EQ(bytes[8], crc >> 8);
  EXPECT_EQ(bytes[9], crc & 0xFF);
}

TEST_F(FrameTest, RoundTripsEveryPayloadLength) {
  FrameDecoder decoder;
  for (std::size_t length = 0; length <= kMaxPayloadBytes; ++length) {
    const Frame sent = make_frame(static_cast<std::uint8_t>(length), 0x11, length,
                                  static_cast<std::uint32_t>(length));
    const auto frames = decode_all(decoder, encode(sent));
    ASSERT_EQ(frames.size(), 1u) << "length " << length;
    EXPECT_TRUE(same(frames[0], sent)) << "length " << length;
  }
  EXPECT_EQ(decoder.counters().frames, kMaxPayloadBytes + 1);
  EXPECT_EQ(decoder.counters().crc_errors, 0u);
  EXPECT_EQ(decoder.counters().resyncs, 0u);
}

TEST_F(FrameTest, EncoderRefusesOversizeAndSmallBuffers) {
  Frame frame = make_frame(1, 1, 4, 3);
  frame.length = kMaxPayloadBytes + 1;
  std::uint8_t out[kMaxFrameBytes + 8] = {};
  std::size_t written = 99;
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(encode_frame(frame, out, sizeof out, written), Status::kInvalidArgument);
  frame.length = 4;
  expect_core_error(Status::kCapacityExceeded);
  EXPECT_EQ(encode_frame(frame, out, frame_bytes(4) - 1, written), Status::kCapacityExceeded);
  EXPECT_EQ(written, 99u);  // untouched on failure
  EXPECT_EQ(out[0], 0);
}

// Every single-bit flip anywhere in a frame (sync, length, header, payload, CRC) must stop that
// frame, and the good frame right behind it must still come through.
TEST_F(FrameTest, EverySingleBitCorruptionIsDetectedAndTheNextFrameSurvives) {
  const std::size_t lengths[] = {0, 1, 2, 50, kMaxPayloadBytes};
  std::size_t flips = 0;
  std::size_t expected_flips = 0;
  for (std::size_t length : lengths) {
    const Frame victim = make_frame(7, 0x91, length, 11);
    const Frame next = make_frame(8, 0x92, 5, 12);
    const auto victim_bytes = encode(victim);
    const auto next_bytes = encode(next);
    expected_flips += frame_bytes(length) * 8;
    for (std::size_t bit = 0; bit < victim_bytes.size() * 8; ++bit) {
      std::vector<std::uint8_t> stream = victim_bytes;
      stream[bit / 8] = static_cast<std::uint8_t>(stream[bit / 8] ^ (1u << (bit % 8)));
      stream.insert(stream.end(), next_bytes.begin(), next_bytes.end());
      stream.insert(stream.end(), kMaxFrameBytes, 0x00);  // flushes a bogus long LEN
      FrameDecoder decoder;
      const auto frames = decode_all(decoder, stream);
      ASSERT_EQ(frames.size(), 1u) << "length " << length << " bit " << bit;
      ASSERT_TRUE(same(frames[0], next)) << "length " << length << " bit " << bit;
      ++flips;
    }
  }
  EXPECT_EQ(flips, expected_flips);
  EXPECT_EQ(expected_flips, 1472u);  // 184 bytes of five frames
}

TEST_F(FrameTest, ResynchronisesAfterRandomGarbage) {
  std::mt19937 rng(2026);
  std::vector<std::uint8_t> stream;
  std::vector<Frame> sent;
  for (int n = 0; n < 300; ++n) {
    const std::size_t garbage = rng() % 40;
    for (std::size_t g = 0; g < garbage; ++g) stream.push_back(static_cast<std::uint8_t>(rng()));
    // Garbage may end in a lone sync byte or a sync pair with a huge length: both must resync.
    if (n % 7 == 0) stream.push_back(kSync0);
    if (n % 11 == 0) {
      stream.push_back(kSync0);
      stream.push_back(kSync1);
      stream.push_back(0xFF);
    }
    sent.push_back(make_frame(static_cast<std::uint8_t>(n), 0x80 | 0x11, rng() % 97,
                              static_cast<std::uint32_t>(n)));
    const auto bytes = encode(sent.back());
    stream.insert(stream.end(), bytes.begin(), bytes.end());
  }
  stream.insert(stream.end(), kMaxFrameBytes, 0x00);
  FrameDecoder decoder;
  const auto frames = decode_all(decoder, stream);
  // Every sent frame arrives, in order; garbage may (rarely) forge nothing else.
  std::size_t matched = 0;
  for (const Frame& frame : frames) {
    if (matched < sent.size() && same(frame, sent[matched])) ++matched;
  }
  EXPECT_EQ(matched, sent.size());
  EXPECT_EQ(frames.size(), sent.size());
  EXPECT_GT(decoder.counters().resyncs, 200u);
  EXPECT_GT(decoder.counters().bytes_discarded, 4000u);
  EXPECT_GT(decoder.counters().length_errors, 0u);
}

TEST_F(FrameTest, RandomBytesNeverOverflowOrForgeFrames) {
  std::mt19937 rng(99);
  FrameDecoder decoder;
  Frame frame;
  std::size_t frames = 0;
  for (int n = 0; n < 200000; ++n) {
    ASSERT_EQ(decoder.push(static_cast<std::uint8_t>(rng())), Status::kOk);
    while (decoder.next(frame)) {
      ++frames;
      ASSERT_LE(frame.length, kMaxPayloadBytes);
    }
    ASSERT_LT(decoder.buffered(), kMaxFrameBytes);
  }
  // A forged frame needs A5 5A, a short enough LEN and a matching CRC: about 1 in 2^16 * 2^16 *
  // 2.7 per byte, so none at all in 200 000 random bytes is what we expect.
  EXPECT_EQ(frames, 0u);
}

TEST_F(FrameTest, EncodeAndDecodeAllocateNothing) {
  const Frame sent = make_frame(3, 0x10, 50, 8);
  std::uint8_t bytes[kMaxFrameBytes];
  std::size_t size = 0;
  FrameDecoder decoder;
  Frame got;
  std::size_t frames = 0;
  STRIDE_EXPECT_NO_ALLOCATION(for (int n = 0; n < 100; ++n) {
    if (encode_frame(sent, bytes, sizeof bytes, size) != Status::kOk) break;
    for (std::size_t k = 0; k < size; ++k) {
      if (decoder.push(bytes[k]) != Status::kOk) break;
      while (decoder.next(got)) ++frames;
    }
  });
  EXPECT_EQ(frames, 100u);
  EXPECT_TRUE(same(got, sent));
}

TEST_F(FrameTest, PushWithoutNextReportsCapacity) {
  FrameDecoder decoder;
  const Frame big = make_frame(1, 1, kMaxPayloadBytes, 5);
  const auto bytes = encode(big);
  for (std::uint8_t b : bytes) ASSERT_EQ(decoder.push(b), Status::kOk);
  expect_core_error(Status::kCapacityExceeded);
  EXPECT_EQ(decoder.push(0), Status::kCapacityExceeded);
  Frame out;
  EXPECT_TRUE(decoder.next(out));
  EXPECT_TRUE(same(out, big));
}

}  // namespace
}  // namespace stride::hal::c3024
