// Compile-time capacities of the core. Every fixed-size buffer in Stride is sized from here,
// so a board with less memory changes one file.
#pragma once

#include <cstddef>
#include <cstdint>

namespace stride::config {

// Vision (paper §2).
inline constexpr std::size_t kMaxImageWidth = 640;
inline constexpr std::size_t kMaxImageHeight = 480;
inline constexpr std::size_t kMaxImagePixels = kMaxImageWidth * kMaxImageHeight;
inline constexpr std::size_t kMaxColors = 16;  // two bits (seed, grow) per colour in 32-bit masks
inline constexpr std::size_t kMaxBlobs = 256;
inline constexpr std::size_t kMaxLambdaRows = 16;

// Robot (docs/method.md §10).
inline constexpr std::size_t kNumJoints = 24;
inline constexpr std::size_t kNumLegJoints = 12;

// Gait and motion library (paper §3.1-3.3).
inline constexpr std::size_t kMaxKeyframes = 320;  // 6.4 s of keyframes at 20 ms (gait)
inline constexpr std::size_t kMaxMotions = 16;

// Local planner (paper §3.3).
inline constexpr std::size_t kMaxHorizon = 8;

}  // namespace stride::config

// HAL: the C3024 streaming link (docs/c3024-protocol.md).
namespace stride::config {
inline constexpr std::size_t kC3024MaxPayload = 96;  // READ_STATUS reply: 24 servos x 4 bytes
}  // namespace stride::config
