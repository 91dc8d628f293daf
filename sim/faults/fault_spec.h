// The faults `stride-sim marathon --faults SPEC` injects into the closed loop (docs/simulator.md
// "Faults"): SPEC is a comma-separated list of ITEM=VALUE, each value a number with its unit
// optional, several numbers joined by ':'.
//   frame_drop=P            a camera frame is lost (the grab fails), probability per frame
//   frame_late=P[:MS]       a frame shows the scene MS ms (default 100) before its time
//   frame_corrupt=P         a frame carries a band of garbage rows or is truncated (tail black)
//   servo_drop=P            a byte of a servo command frame is lost on the link, per frame
//   servo_corrupt=P         a byte of a servo command frame arrives changed, per frame
//   tilt_noise=DEG          white noise of this standard deviation on each tilt reading
//   tilt_stuck=T:D          the tilt sensor repeats its reading from walk time T s for D s
//   push=T:F[:D[:DIR]]      a push of F N on the trunk at walk time T s for D s (default 0.1),
//                           towards DIR deg from the robot's heading then (default 90: its left)
// Rates and tilt_noise are given at most once; tilt_stuck and push may repeat.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "stride/math/se2.h"

namespace stride::sim {

/// The tilt sensor repeating one reading for a while (walk time, s).
struct TiltStuck {
  double start_s = 0.0;
  double duration_s = 0.0;
};

/// A push on the trunk (walk time, s; direction from the robot's heading at its start, + left).
struct Push {
  double start_s = 0.0;
  double force_n = 0.0;
  double duration_s = 0.1;
  double direction_rad = 0.5 * math::kPiDouble;  // towards the robot's left
};

/// What --faults asks for; all zero: nothing injected.
struct FaultSpec {
  double frame_drop = 0.0;
  double frame_late = 0.0;
  double frame_late_s = 0.1;  // how much older a late frame's scene is
  double frame_corrupt = 0.0;
  double servo_drop = 0.0;
  double servo_corrupt = 0.0;
  double tilt_noise_rad = 0.0;
  std::vector<TiltStuck> tilt_stuck;
  std::vector<Push> pushes;

  bool any() const;
  /// Servo commands go through the C3024 framing (a servo fault is asked for).
  bool servo_link() const { return servo_drop > 0.0 || servo_corrupt > 0.0; }
};

/// Parses SPEC (grammar above; "" is no faults). Throws stride::host::Error with one line
/// "--faults: ITEM: reason" naming the first bad item.
FaultSpec parse_fault_spec(const std::string& spec);

/// Fault `stream`'s generator for `seed`: every fault draws from its own, so one fault's rate
/// does not move another's draws.
inline std::mt19937_64 fault_stream(std::uint64_t seed, std::uint32_t stream) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    stream};
  return std::mt19937_64(seq);
}

}  // namespace stride::sim
