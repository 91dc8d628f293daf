// The C3024 frame decoder's fuzz harness, shared by the libFuzzer target (fuzz preset) and the
// deterministic replay test of the normal suite. Traps on any broken invariant.
#pragma once

#include <cstddef>
#include <cstdint>

namespace stride::fuzz {

/// Feeds `data` to a FrameDecoder; every decoded frame must re-encode to the bytes it came from
/// and parse (or be refused) by every payload parser without touching memory out of bounds.
/// Returns the number of frames decoded.
std::size_t c3024_frames(const std::uint8_t* data, std::size_t size);

}  // namespace stride::fuzz
