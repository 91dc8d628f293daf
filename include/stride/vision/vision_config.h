// Capacities of the vision part (paper §2), beside the shared ones in stride/config.h.
#pragma once

#include <cstddef>

namespace stride::config {

/// Colours that may carry an eq. 2 saturation gate (each costs a 256-byte threshold table).
inline constexpr std::size_t kMaxGatedColors = 4;
/// Horizontal runs the seed fill can hold for one frame, over all colours.
inline constexpr std::size_t kMaxRuns = 32768;
/// Parallel rays per side in the goal finder.
inline constexpr std::size_t kMaxGoalRays = 32;
/// Centre points the line extraction keeps (one per image row at most).
inline constexpr std::size_t kMaxLinePoints = 480;

}  // namespace stride::config
