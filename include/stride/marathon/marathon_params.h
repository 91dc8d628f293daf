// The marathon's parameter set: every tuning constant of the decision, the perception, the
// plans and the loop's timing, in one struct whose defaults are the tuning that runs. The
// shipped file data/marathon.yaml holds the same values (host::load_marathon_params() reads it
// over these defaults; a test checks that they are equal). Each group's fields, keys and ranges
// are listed by its visit_params() (stride/decision/param_ranges.h).
#pragma once

#include "stride/decision/line_perception.h"
#include "stride/decision/marathon_controller.h"
#include "stride/decision/marathon_decision.h"
#include "stride/decision/param_ranges.h"
#include "stride/gait/keyframe_player.h"
#include "stride/status.h"

namespace stride::marathon {

/// When the loop looks and decides, and the gait's on-line tilt correction, each in its closed
/// range [min, max]. The defaults are the tuning that runs (data/marathon.yaml, `loop:`).
struct LoopParams {
  /// Look this long before the playing motion ends (its final double support, when the feet
  /// are down) and queue the next motion, so it follows without a stop and the decision's
  /// computing time is hidden. 0: look only once the motion has ended and settle_s has passed
  /// (in the simulator the HIT-2's motions need the rest; docs/simulator.md). s [0, 2]
  float look_ahead_s = 0.0f;
  /// The same for a walk that ends walking (gait::Chain::kWalk, kStart): the next walk must be
  /// queued before it ends, or the robot halts mid-stride. s [0, 2]
  float walk_look_ahead_s = 0.3f;
  /// When idle (at the start, or after a motion), stand this long before looking. s [0, 2]
  float settle_s = 0.3f;
  /// While a motion plays, look this often for a gap's arrow marker (0: never). A long motion
  /// walks farther than the camera sees ahead, past a marker the look before it could not see
  /// yet; one seen on the way is handed to the next decision, carried to where the robot is.
  /// s [0, 5]
  float watch_period_s = 0.25f;
  /// On-line tilt correction of the player's targets, rad of joint per rad of tilt (gains 0:
  /// off; with the tilt sensor's lag, positive gains made the simulated walk oscillate and
  /// fall), gains [0, 2], the largest correction rad [0, 0.5].
  gait::TiltCorrection tilt_correction{0.0f, 0.0f, 0.08f};
};

/// Key, field and range of each LoopParams field (see param_ranges.h).
template <class P, class F>
decision::if_params_t<P, LoopParams> visit_params(P& p, F&& f) {
  f("look_ahead_s", p.look_ahead_s, 0.0f, 2.0f);
  f("walk_look_ahead_s", p.walk_look_ahead_s, 0.0f, 2.0f);
  f("settle_s", p.settle_s, 0.0f, 2.0f);
  f("watch_period_s", p.watch_period_s, 0.0f, 5.0f);
  f("tilt_gain_pitch", p.tilt_correction.gain_pitch, 0.0f, 2.0f);
  f("tilt_gain_roll", p.tilt_correction.gain_roll, 0.0f, 2.0f);
  f("tilt_max_correction_rad", p.tilt_correction.max_correction_rad, 0.0f, 0.5f);
}

/// kOutOfRange naming the first field outside its range.
Status validate(const LoopParams& params);

/// The whole set, grouped as data/marathon.yaml is.
struct MarathonParams {
  decision::DecisionParams decision{};
  decision::PerceptionParams perception{};
  decision::PlanParams plan{};
  LoopParams loop{};
};

/// Calls visit(group, params) for each group: "decision", "perception", "plan", "loop".
template <class P, class G>
decision::if_params_t<P, MarathonParams> visit_groups(P& p, G&& visit) {
  visit("decision", p.decision);
  visit("perception", p.perception);
  visit("plan", p.plan);
  visit("loop", p.loop);
}

/// Every group's validate().
Status validate(const MarathonParams& params);

}  // namespace stride::marathon
