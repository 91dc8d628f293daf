// The C3024 codec: table CRC-16 against the bitwise reference (the baseline) in the same process,
// and frame encode/decode throughput for the two frames that dominate the link.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "stride/hal/c3024/crc16.h"
#include "stride/hal/c3024/frame.h"
#include "stride/hal/c3024/messages.h"

namespace {

using namespace stride::hal::c3024;

std::vector<std::uint8_t> payload() {
  std::vector<std::uint8_t> data(kMaxPayloadBytes + 3);
  for (std::size_t n = 0; n < data.size(); ++n) data[n] = static_cast<std::uint8_t>(n * 37 + 11);
  return data;
}

void BM_Crc16Bitwise(benchmark::State& state) {
  const auto data = payload();
  for (auto _ : state) benchmark::DoNotOptimize(crc16_bitwise(data.data(), data.size()));
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(data.size()));
  state.SetItemsProcessed(state.iterations());
}

void BM_Crc16Table(benchmark::State& state) {
  const auto data = payload();
  for (auto _ : state) benchmark::DoNotOptimize(crc16(data.data(), data.size()));
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(data.size()));
  state.SetItemsProcessed(state.iterations());
}

void BM_EncodeSetTargets(benchmark::State& state) {
  stride::JointArray<float> targets{};
  for (std::size_t j = 0; j < stride::kNumJoints; ++j) targets[j] = 0.01f * static_cast<float>(j);
  std::uint8_t bytes[kMaxFrameBytes];
  std::size_t size = 0;
  for (auto _ : state) {
    Frame frame;
    benchmark::DoNotOptimize(make_set_targets(targets, 20, frame));
    benchmark::DoNotOptimize(encode_frame(frame, bytes, sizeof bytes, size));
  }
  state.SetItemsProcessed(state.iterations());  // frames
}

void BM_DecodeStatusReplyStream(benchmark::State& state) {
  stride::JointArray<stride::hal::ServoStatus> status{};
  Frame reply;
  make_status_reply(status, reply);
  std::uint8_t bytes[kMaxFrameBytes];
  std::size_t size = 0;
  if (encode_frame(reply, bytes, sizeof bytes, size) != stride::Status::kOk) return;
  FrameDecoder decoder;
  Frame out;
  for (auto _ : state) {
    for (std::size_t n = 0; n < size; ++n) {
      if (decoder.push(bytes[n]) != stride::Status::kOk) decoder.reset();
      while (decoder.next(out)) benchmark::DoNotOptimize(out.length);
    }
  }
  state.SetItemsProcessed(state.iterations());  // 103-byte frames
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(size));
}

BENCHMARK(BM_Crc16Bitwise);
BENCHMARK(BM_Crc16Table);
BENCHMARK(BM_EncodeSetTargets);
BENCHMARK(BM_DecodeStatusReplyStream);

}  // namespace

BENCHMARK_MAIN();
