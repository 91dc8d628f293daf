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
/// Colours that may carry an eq. 2 saturation gate (each costs a 256-byte threshold table).
inline constexpr std::size_t kMaxGatedColors = 4;
/// Horizontal runs the seed fill can hold for one frame, over all colours.
inline constexpr std::size_t kMaxRuns = 32768;
/// Parallel rays per side in the goal finder.
inline constexpr std::size_t kMaxGoalRays = 32;
/// Centre points the line extraction keeps (one per image row at most).
inline constexpr std::size_t kMaxLinePoints = 480;

// Robot (docs/method.md §10).
inline constexpr std::size_t kNumJoints = 24;
inline constexpr std::size_t kNumLegJoints = 12;

// Gait and motion library (paper §3.1-3.3).
inline constexpr std::size_t kMaxKeyframes = 320;  // 6.4 s of keyframes at 20 ms (gait)
inline constexpr std::size_t kMaxMotions = 18;
/// Longest motion or robot name, in characters (the stored array adds a terminating NUL).
inline constexpr std::size_t kMaxNameLength = 31;
/// Most samples of one walking pattern at the control period (6.4 s at 10 ms).
inline constexpr std::size_t kMaxPatternSamples = 640;
/// Longest ZMP preview window, in samples.
inline constexpr std::size_t kMaxPreviewSteps = 160;
/// Most footsteps in one planned sequence.
inline constexpr std::size_t kMaxFootsteps = 32;

// Local planner (paper §3.3).
inline constexpr std::size_t kMaxHorizon = 8;

}  // namespace stride::config

// HAL: the C3024 streaming link (docs/c3024-protocol.md).
namespace stride::config {
inline constexpr std::size_t kC3024MaxPayload = 96;  // READ_STATUS reply: 24 servos x 4 bytes
/// Bytes the streaming link asks the serial port for in one read (its stack buffer).
inline constexpr std::size_t kC3024ReadChunk = 64;
/// V4L2 driver buffers the camera requests for streaming (memory-mapped frames).
inline constexpr std::size_t kV4l2Buffers = 4;
}  // namespace stride::config
