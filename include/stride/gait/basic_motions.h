// The basic motions of the HIT-2 library (docs/method.md §8) as footstep commands, and the whole
// library built from them with the walking-pattern generator: forward, backward, left, right,
// turn_left, turn_right, curve_left, curve_right (arcs for the marathon), step_forward, the
// long walks forward_long, curve_left_long and curve_right_long, forward_short, and the long
// walks on a wide arc veer_left_long and veer_right_long. The chained library plans the walking
// ones to begin and end in the walking handover (walking_pattern.h), so they follow each other
// at walking speed, with walk_start and walk_stop to and from standing, and turn_left_walk and
// turn_right_walk to turn at walking pace with short steps.
#pragma once

#include <array>
#include <cstddef>

#include "stride/gait/footsteps.h"
#include "stride/gait/motion.h"
#include "stride/gait/walking_pattern.h"

namespace stride::gait {

/// Step sizes of the basic motions.
struct LibraryParams {
  float step_length_m = 0.075f;   // forward and curve steps (foot to foot, along x)
  std::size_t forward_steps = 6;  // steps in forward / curve motions (the last closes the stance)
  float back_step_m = 0.04f;
  std::size_t backward_steps = 4;
  float side_step_m = 0.04f;    // left / right
  float turn_rad = 0.349066f;   // turn_left / turn_right (20 deg)
  float curve_radius_m = 1.0f;  // curve_left / curve_right
  // veer_left_long / veer_right_long: a long walk that takes out a heading error of a few
  // degrees on the way, which the 20 deg turns and the 1 m curves can only overshoot.
  float veer_radius_m = 5.0f;
  float short_step_m = 0.04f;   // step_forward
  std::size_t long_steps = 12;  // steps in forward_long / curve_left_long / curve_right_long
  std::size_t short_steps = 3;  // steps in forward_short (closing in on a point, e.g. a marker)
  // The short motions (left, right, turn_left, turn_right, step_forward) are corrections:
  // they take these instead of the gait's double-support ratio and ZMP outward shift (a turn on
  // the spot twists the stance foot, and slips less with a longer double support and the ZMP
  // at the foot's centre).
  float step_double_support_ratio = 0.30f;
  float step_zmp_outward_m = 0.0f;
  // turn_left_walk / turn_right_walk (chained library): each turns by turn_rad over its first
  // two steps, every step but the last advancing this far (foot to foot along x), so the robot
  // turns at walking pace nearly on the spot. In place (0) the stance leg twists against the
  // floor at the servo's torque cap, and a weak servo on a slippery floor falls.
  float turn_walk_step_m = 0.01f;
};

/// The basic motions, in library order.
enum class BasicMotion : std::uint8_t {
  kForward = 0,
  kBackward,
  kLeft,
  kRight,
  kTurnLeft,
  kTurnRight,
  kCurveLeft,
  kCurveRight,
  kStepForward,
  kForwardLong,  // forward and the curves over long_steps: fewer starts and stops
  kCurveLeftLong,
  kCurveRightLong,
  kForwardShort,  // two strides: between step_forward and forward, to close in on a point
  kVeerLeftLong,  // forward_long on a wide arc: heading corrections while walking
  kVeerRightLong,
  kWalkStart,     // the chained library's only: standing -> the walking handover
  kWalkStop,      // and back
  kTurnLeftWalk,  // the chained library's only: turn_left at walking pace, between handovers
  kTurnRightWalk,
};

/// The name of every BasicMotion in a library, in the enum's order.
inline constexpr std::array<const char*, 19> kMotionNames = {
    "forward",         "backward",         "left",           "right",          "turn_left",
    "turn_right",      "curve_left",       "curve_right",    "step_forward",   "forward_long",
    "curve_left_long", "curve_right_long", "forward_short",  "veer_left_long", "veer_right_long",
    "walk_start",      "walk_stop",        "turn_left_walk", "turn_right_walk"};
static_assert(kMotionNames.size() == static_cast<std::size_t>(BasicMotion::kTurnRightWalk) + 1,
              "one name per BasicMotion");

/// How many basic motions the standing library has (kForward..kVeerRightLong).
inline constexpr std::size_t kNumBasicMotions = 15;

/// Their names in the motion library.
inline constexpr std::array<const char*, kNumBasicMotions> kBasicMotionNames = [] {
  std::array<const char*, kNumBasicMotions> names{};
  for (std::size_t i = 0; i < kNumBasicMotions; ++i) names[i] = kMotionNames[i];
  return names;
}();

/// The chained library's motions, in library order: the walks that begin and end in the
/// handover, its start and stop, the corrections that begin and end standing, and the walking
/// turns (the library holds config::kMaxMotions; step_forward's approach is forward_short's and
/// walk_stop's).
inline constexpr std::size_t kNumChainedMotions = 18;
inline constexpr std::array<BasicMotion, kNumChainedMotions> kChainedMotions = {
    BasicMotion::kForward,        BasicMotion::kForwardLong,  BasicMotion::kForwardShort,
    BasicMotion::kCurveLeft,      BasicMotion::kCurveRight,   BasicMotion::kCurveLeftLong,
    BasicMotion::kCurveRightLong, BasicMotion::kVeerLeftLong, BasicMotion::kVeerRightLong,
    BasicMotion::kWalkStart,      BasicMotion::kWalkStop,     BasicMotion::kBackward,
    BasicMotion::kLeft,           BasicMotion::kRight,        BasicMotion::kTurnLeft,
    BasicMotion::kTurnRight,      BasicMotion::kTurnLeftWalk, BasicMotion::kTurnRightWalk};

/// The name of `motion` in a library (kMotionNames).
constexpr const char* basic_motion_name(BasicMotion motion) {
  return kMotionNames[static_cast<std::size_t>(motion)];
}

/// How `motion` begins and ends in the chained library.
PatternEnds chained_motion_ends(BasicMotion motion);

/// The footstep commands of `motion`: which foot swings first and the steps (eq. 4/5). A motion
/// that turns steps out as far as its turned soles (`sole`) need to keep the gait's
/// foot-distance limits over every swing, to 0.1 mm, and closes the stance at its end.
/// kInvalidArgument on non-positive sizes or a step count outside [2, kMaxFootsteps], or for
/// the chained library's own motions (walk_start, walk_stop, the walking turns); kOutOfRange
/// when no opening within reach keeps the limits.
Status basic_motion_steps(BasicMotion motion, const LibraryParams& library, const GaitParams& gait,
                          const SoleSize& sole, Side& first_swing,
                          std::array<StepCommand, kMaxFootsteps>& steps, std::size_t& count);

/// The footstep commands of `motion` in the chained library, the first swinging the left foot.
/// A walk begins and ends in the handover: its step count is the standing library's rounded
/// down to even (the right foot lands last), its turns end two steps early and its last step is
/// the steady one, so the feet are parallel at the handover. walk_start takes two steady steps
/// from standing, walk_stop closes the left foot beside the right one; the corrections are
/// basic_motion_steps'. Errors as basic_motion_steps'.
Status chained_motion_steps(BasicMotion motion, const LibraryParams& library,
                            const GaitParams& gait, const SoleSize& sole, Side& first_swing,
                            std::array<StepCommand, kMaxFootsteps>& steps, std::size_t& count);

/// The gait parameters `motion` is planned with: `gait`, with the short motions' overrides
/// of `library` applied to them.
GaitParams basic_motion_gait(BasicMotion motion, const LibraryParams& library,
                             const GaitParams& gait);

/// Scratch memory for build_motion_library (one pattern; large, so the caller owns it).
struct LibraryScratch {
  WalkingPattern pattern;
  Motion motion;
};

/// Plans `motion`'s pattern with basic_motion_gait's parameters: as the standing library does
/// when `handover` is null, else as the chained library does. The errors of the steps and of
/// plan_walk / plan_chained_walk.
Status plan_basic_motion(const RobotModel& model, const GaitParams& gait,
                         const LibraryParams& library, const PreviewGains& gains,
                         BasicMotion motion, const WalkingHandover* handover,
                         WalkingPattern& pattern);

/// Builds every basic motion into `library` (which is cleared first), with its report.
/// Fails with the first motion's error (`failed` names its index); `library` may then hold the
/// motions before it. A motion whose ZMP margin is not positive fails with kOutOfRange.
Status build_motion_library(const RobotModel& model, const GaitParams& gait,
                            const LibraryParams& params, const PreviewGains& gains,
                            LibraryScratch& scratch, MotionLibrary& library,
                            std::array<MotionReport, kNumBasicMotions>& reports,
                            std::size_t& failed);

/// Builds the chained library (kChainedMotions) into `library` as build_motion_library does,
/// the walks handing over in walking_handover's state for the library's step length.
Status build_chained_library(const RobotModel& model, const GaitParams& gait,
                             const LibraryParams& params, const PreviewGains& gains,
                             LibraryScratch& scratch, MotionLibrary& library,
                             std::array<MotionReport, kNumChainedMotions>& reports,
                             std::size_t& failed);

}  // namespace stride::gait
