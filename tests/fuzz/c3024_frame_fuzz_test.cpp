// Replays the fuzz harness deterministically in the normal suite (host and armel): random bytes,
// valid frames with random bit flips and splices, and the seed corpus in tests/data/hal.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "c3024_frame_fuzz.h"
#include "stride/hal/c3024/frame.h"
#include "stride/hal/c3024/messages.h"

namespace stride::fuzz {
namespace {

using namespace hal::c3024;

std::vector<std::uint8_t> valid_stream(std::mt19937& rng, int frames) {
  std::vector<std::uint8_t> out;
  for (int n = 0; n < frames; ++n) {
    Frame f;
    f.seq = static_cast<std::uint8_t>(rng());
    f.command = static_cast<std::uint8_t>(rng());
    f.length = static_cast<std::uint8_t>(rng() % (kMaxPayloadBytes + 1));
    for (std::size_t k = 0; k < f.length; ++k) f.payload[k] = static_cast<std::uint8_t>(rng());
    std::uint8_t bytes[kMaxFrameBytes];
    std::size_t size = 0;
    EXPECT_EQ(encode_frame(f, bytes, sizeof bytes, size), Status::kOk);
    out.insert(out.end(), bytes, bytes + size);
  }
  return out;
}

TEST(C3024FrameFuzz, RandomAndMutatedInputsKeepTheInvariants) {
  std::mt19937 rng(31337);
  std::size_t frames = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<std::uint8_t> input = valid_stream(rng, 1 + static_cast<int>(rng() % 4));
    const std::size_t flips = rng() % 4;
    for (std::size_t f = 0; f < flips; ++f) {
      const std::size_t bit = rng() % (input.size() * 8);
      input[bit / 8] = static_cast<std::uint8_t>(input[bit / 8] ^ (1u << (bit % 8)));
    }
    if (trial % 3 == 0) {  // splice random bytes in
      const std::size_t at = rng() % input.size();
      std::vector<std::uint8_t> junk(rng() % 20);
      for (auto& b : junk) b = static_cast<std::uint8_t>(rng());
      input.insert(input.begin() + static_cast<std::ptrdiff_t>(at), junk.begin(), junk.end());
    }
    frames += c3024_frames(input.data(), input.size());
  }
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<std::uint8_t> input(rng() % 400);
    for (auto& b : input) b = static_cast<std::uint8_t>(rng());
    c3024_frames(input.data(), input.size());
  }
  EXPECT_GT(frames, 300u);  // most unflipped frames still decode
}

// The files are listed, not read from the directory: under qemu-arm a 32-bit readdir of a host
// file system with 64-bit directory offsets fails with EOVERFLOW and would list nothing.
TEST(C3024FrameFuzz, SeedCorpusReplays) {
  const std::string dir = std::string(STRIDE_TEST_DATA_DIR) + "/hal/c3024_frame_corpus/";
  // Frames per file, from the independent Python encoder that wrote them (README.md there).
  const std::map<std::string, std::size_t> expected = {
      {"ping", 1},           {"set_targets", 1},      {"status_reply", 1},
      {"torque_and_nak", 2}, {"garbage_then_ack", 1}, {"late_frame_behind_bogus_len", 1}};
  for (const auto& [name, frames] : expected) {
    std::ifstream in(dir + name, std::ios::binary);
    ASSERT_TRUE(in.good()) << dir + name;
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
    EXPECT_EQ(c3024_frames(bytes.data(), bytes.size()), frames) << name;
  }
}

}  // namespace
}  // namespace stride::fuzz
