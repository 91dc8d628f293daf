// Oracles and baselines for the exact planner.
//
// brute_force_plan(): enumerate every sequence of 0..horizon motions (an odometer over the motion
// indices), compose its end pose left to right from the identity in the planner's arithmetic
// (end_pose()), sum its energy in micro-units (energy_units()), judge it by the planner's own
// goal_error() and miss_um(), and keep the best of those that hold only motions
// request.motions allows and open with one request.first_motions allows, by docs/method.md §8
// written out as one comparison of keys. No pruning.
//
// exhaustive_dfs_plan(): the same answer by a depth-first walk that reuses each prefix's pose
// (still no pruning): the fair speed baseline for the branch and bound.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

#include "stride/planner/local_planner.h"

namespace stride::planner::test {

/// One sequence and its outcome.
struct Candidate {
  std::array<std::uint8_t, config::kMaxHorizon> motions{};
  std::size_t count = 0;
  FixedPose end_pose{};
  std::int64_t energy = 0;  // micro-units
  GoalError error{};
  std::int64_t miss_um = 0;
};

inline void judge(Candidate& c, const GoalRule& rule) {
  c.error = goal_error(c.end_pose, rule);
  c.miss_um = miss_um(c.error, rule);
}

/// Best by docs/method.md §8: reaching beats not; among reaching, (energy, count, indices);
/// among the rest, (miss, energy, count, indices).
inline bool oracle_better(const Candidate& a, const Candidate& b) {
  if (a.error.reached != b.error.reached) return a.error.reached;
  if (!a.error.reached && a.miss_um != b.miss_um) return a.miss_um < b.miss_um;
  if (a.energy != b.energy) return a.energy < b.energy;
  if (a.count != b.count) return a.count < b.count;
  return std::lexicographical_compare(a.motions.begin(), a.motions.begin() + a.count,
                                      b.motions.begin(), b.motions.begin() + b.count);
}

/// The brute-force answer; `enumerated` (optional) receives the number of sequences examined.
inline Candidate brute_force_plan(const MotionTable& table, const PlanRequest& request,
                                  std::size_t* enumerated = nullptr) {
  const GoalRule rule = make_goal_rule(request);
  Candidate best;
  judge(best, rule);
  std::size_t seen = 1;
  for (std::size_t length = 1; length <= request.horizon; ++length) {
    std::array<std::uint8_t, config::kMaxHorizon> digits{};
    bool more = true;
    while (more) {
      Candidate c;
      c.motions = digits;
      c.count = length;
      c.end_pose = end_pose(table, digits.data(), length);
      for (std::size_t i = 0; i < length; ++i)
        c.energy += energy_units(table.motions[digits[i]].energy);
      judge(c, rule);
      ++seen;
      bool allowed = may_open_with(request, digits[0]);
      for (std::size_t i = 1; i < length; ++i) allowed = allowed && may_hold(request, digits[i]);
      if (allowed && oracle_better(c, best)) best = c;
      // Next index tuple: add one at the last digit, carrying to the left.
      more = false;
      for (std::size_t pos = length; pos-- > 0;) {
        if (++digits[pos] < table.count) {
          more = true;
          break;
        }
        digits[pos] = 0;
      }
    }
  }
  if (enumerated != nullptr) *enumerated = seen;
  return best;
}

namespace detail {
inline void dfs(const MotionTable& table, const PlanRequest& request, const GoalRule& rule,
                Candidate& node, Candidate& best, std::size_t& seen) {
  if (node.count == request.horizon) return;
  const CosSin cs = cos_sin(node.end_pose.theta_bam);
  const Candidate parent = node;
  for (std::size_t k = 0; k < table.count; ++k) {
    if (!may_place(request, k, parent.count)) continue;
    const BasicMotion& m = table.motions[k];
    node.end_pose = compose(parent.end_pose, cs, fixed_step(m));
    node.energy = parent.energy + energy_units(m.energy);
    node.motions[parent.count] = static_cast<std::uint8_t>(k);
    node.count = parent.count + 1;
    judge(node, rule);
    ++seen;
    if (oracle_better(node, best)) best = node;
    dfs(table, request, rule, node, best, seen);
  }
  node = parent;
}
}  // namespace detail

/// The same answer as brute_force_plan(), by an unpruned depth-first walk.
inline Candidate exhaustive_dfs_plan(const MotionTable& table, const PlanRequest& request,
                                     std::size_t* enumerated = nullptr) {
  const GoalRule rule = make_goal_rule(request);
  Candidate node;
  judge(node, rule);
  Candidate best = node;
  std::size_t seen = 1;
  detail::dfs(table, request, rule, node, best, seen);
  if (enumerated != nullptr) *enumerated = seen;
  return best;
}

}  // namespace stride::planner::test
