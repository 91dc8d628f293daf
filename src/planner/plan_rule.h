// What both local planners share (local_planner.h): the answer rule's comparisons and the
// recording of a sequence as a plan. Internal to src/planner.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "stride/planner/local_planner.h"

namespace stride::planner::detail {

inline bool finite(float v) { return std::isfinite(v); }

// True when a is lexicographically before b (same length n).
inline bool lex_less(const std::uint8_t* a, const std::uint8_t* b, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    if (a[i] != b[i]) return a[i] < b[i];
  }
  return false;
}

// The answer rule among reaching sequences: energy (micro-units), then count, then indices.
inline bool better_reaching(std::int64_t energy, std::size_t count, const std::uint8_t* seq,
                            const Plan& best) {
  if (energy != best.energy_units) return energy < best.energy_units;
  if (count != best.count) return count < best.count;
  return lex_less(seq, best.motion.data(), count);
}

// The fallback rule: miss, then energy, count, indices.
inline bool better_nearest(std::int64_t miss, std::int64_t energy, std::size_t count,
                           const std::uint8_t* seq, const Plan& best) {
  if (miss != best.miss_um) return miss < best.miss_um;
  return better_reaching(energy, count, seq, best);
}

inline void record(Plan& plan, const std::uint8_t* seq, std::size_t count, std::int64_t energy,
                   const FixedPose& pose, const GoalError& error, std::int64_t miss) {
  for (std::size_t i = 0; i < count; ++i) plan.motion[i] = seq[i];
  for (std::size_t i = count; i < plan.motion.size(); ++i) plan.motion[i] = 0;
  plan.count = count;
  plan.energy_units = energy;
  plan.energy = energy_of_units(energy);
  plan.end_fixed = pose;
  plan.end_pose = to_float(pose);
  plan.miss_um = miss;
  plan.miss = static_cast<float>(static_cast<double>(miss) * 1e-6);
  plan.reached = error.reached;
}

}  // namespace stride::planner::detail
