// Setting up the core's marathon loop (stride/marathon/marathon_loop.h) from the project's YAML
// files: the motion library as the planner's table, the controller's intent -> motion map and
// tuning, and the line perception. One setup for the simulator and the robot, so both walk the
// same way.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "stride/decision/line_perception.h"
#include "stride/gait/motion.h"
#include "stride/host/color_config.h"
#include "stride/marathon/marathon_loop.h"
#include "stride/marathon/marathon_params.h"
#include "stride/vision/camera_model.h"
#include "stride/vision/color_table.h"

namespace stride::host {

/// The motions the marathon may play, as the planner's table. A motion whose energy has been
/// measured by `stride-sim motion --update` has been walked in the simulator (which refuses to
/// record a motion that fell): only those are played. A library with none measured is played
/// whole, durations standing in for the energies, so the planner picks the quickest sequence.
/// The table's displacements are the measured ones where the library has them. A chained
/// library's start and stop (`chain: start`, `chain: stop`) are not in the table: the loop plays
/// them around its walks.
struct MarathonLibrary {
  std::unique_ptr<gait::MotionLibrary> motions;
  std::vector<planner::BasicMotion> table;
  std::vector<std::size_t> library_index;    // table entry -> index in `motions`
  bool energies = false;                     // the table's costs are measured energies
  const gait::Motion* walk_start = nullptr;  // in `motions`; null without one
  const gait::Motion* walk_stop = nullptr;
  const gait::Motion& motion(std::int16_t entry) const {
    return motions->motions[library_index[static_cast<std::size_t>(entry)]];
  }
};

/// Loads `path` (Error naming it when unreadable, invalid or without playable motions, with two
/// starts or two stops, or with walks and no start or stop to walk them with).
MarathonLibrary load_marathon_library(const std::string& path);

/// Which table entry carries out each intent (decision::kNoMotion: none).
using IntentMotions = std::array<std::int16_t, decision::kIntentCount>;

/// The intents mapped to `lib`'s motions by name (forward, turn_left, turn_right, left, right,
/// curve_left, curve_right); the turns stand in for missing curves. Error naming `path` when
/// it has no forward motion.
IntentMotions map_intents(const MarathonLibrary& lib, const std::string& path);

/// The one place the decision's view of the motions is derived from the library (the table's
/// displacements, measured where measured): the forward step is forward's advance (at least
/// 1 cm), the side step left's reach; from turn_left's angle, when it turns more than 0.01 rad,
/// the turns that make a quarter turn (rounded) and those that make `search_angle_rad` (at
/// least one). A step whose motion is missing keeps the default.
decision::MotionSteps derive_motion_steps(const MarathonLibrary& lib, const IntentMotions& intents,
                                          float search_angle_rad);

/// The controller for `lib` under `params`: map_intents(), the decision's params with the
/// steps derive_motion_steps() gives, and the plan's params.
decision::ControllerConfig make_marathon_controller(const MarathonLibrary& lib,
                                                    const marathon::MarathonParams& params,
                                                    const std::string& path);

/// The motion whose first keyframe the robot stands in at the start: `controller`'s forward
/// motion, or walk_start when that is a chained walk (it begins walking).
const gait::Motion& start_motion(const MarathonLibrary& lib,
                                 const decision::ControllerConfig& controller);

/// The line perception's colour setup, owning the colours and table the core's config points
/// to (so it stays where it is made: held by unique_ptr).
struct MarathonVision {
  ColorConfigFile colors;
  std::unique_ptr<vision::ColorTable> table;
  decision::PerceptionConfig perception;
};

/// Builds the perception from a colour config (its "line" colour; "marker_dark" and
/// "marker_light" when `detect_markers`), frames of `intrinsics`, the camera's calibrated
/// pose and the perception's params. Error naming the file or flag on any problem.
std::unique_ptr<MarathonVision> make_marathon_vision(const std::string& colors_path,
                                                     const vision::CameraIntrinsics& intrinsics,
                                                     const vision::CameraPose& camera,
                                                     bool detect_markers,
                                                     const decision::PerceptionParams& params,
                                                     const std::string& camera_path);

/// The loop's configuration for `lib`, `controller` and `vision` (which must outlive it), with
/// the loop's params.
/// Error naming `motions_path` when the library holds more motions than the core's table;
/// the rest is checked by marathon::MarathonLoop::validate() once the loop is made.
marathon::MarathonLoopConfig make_marathon_loop_config(const MarathonLibrary& lib,
                                                       const decision::ControllerConfig& controller,
                                                       const MarathonVision& vision,
                                                       const marathon::LoopParams& loop,
                                                       float control_period_s,
                                                       const std::string& motions_path);

}  // namespace stride::host
