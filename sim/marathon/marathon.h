// `stride-sim marathon` (docs/tools.md): the whole loop, honestly closed.
//
//   SimCamera (rendered frame) -> perceive_line (core vision) -> control_step (core decision +
//   exact local planner) -> KeyframePlayer (core gait, raised-cosine joins) -> SimServoBus (HAL)
//   -> ODE.
//
// The controller sees only the camera frame and the tilt sensor. The ground truth is used by the
// referee alone (deviation from the line, progress, the finish whistle, falls) and for the
// outputs, plus once before the start to calibrate the camera's mounting on the standing robot,
// as a team does with a checkerboard.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "track/track.h"
#include "world/randomize.h"
#include "world/simulation.h"

namespace stride::sim {

/// Everything `stride-sim marathon` takes (defaults as in its --help, docs/tools.md).
struct MarathonOptions {
  std::string track = "circle";  // a built-in name or a track YAML file
  bool strict = false;           // track law breaches are errors, not warnings
  std::uint64_t light_seed = 0;  // the renderer's lighting (0: clean light)
  std::uint64_t seed = 1;        // physics and sensor noise
  double max_seconds = 3600.0;   // simulated time limit (the laws' hour)
  std::string out_dir = "marathon-out";
  std::string lcm_url;        // "" = file://OUT/telemetry.lcm?mode=w
  std::string robot;          // URDF
  std::string motions;        // motion library YAML
  std::string colors;         // colour configuration YAML
  std::string camera;         // camera model YAML
  std::string lens;           // camera model the renderer draws with; "" = camera
  std::string video;          // "" = none; else an MJPEG AVI of top view + camera view
  int camera_width_px = 320;  // frames the vision gets
  int camera_height_px = 240;
  bool progress = false;  // a progress line on stderr
  // The marathon's parameter file (host::load_marathon_params); "" = the core's defaults,
  // which equal the shipped data/marathon.yaml.
  std::string params;
  // The servo controller's command period: the C3024 streaming link at 115200 baud closes a
  // set-targets-and-read loop at about 50 Hz (docs/c3024-protocol.md).
  double command_period_s = 0.02;
  // The physics solver (step, QuickStep iterations or the exact solver); seed and command
  // period come from the fields above.
  WorldConfig world;
  // Overrides of the parameter file from the tuning flags (unset: the file's value): the exact
  // local planner (plan.use_planner; durations stand in for unmeasured energies), both gains of
  // the gait's on-line tilt correction (loop.tilt_gain_*), and when the robot looks and
  // decides (loop.look_ahead_s, loop.settle_s, loop.watch_period_s).
  std::optional<bool> use_planner;
  std::optional<double> tilt_gain;
  std::optional<double> look_ahead_s;
  std::optional<double> settle_s;
  std::optional<double> watch_period_s;
  // Simulated time from a frame to its perception's result (MarathonLoopConfig::
  // perception_delay_s): perceive_line's 24 ms on the HIT-2's 400 MHz ARM9 at the simulator's
  // 320x240 RGB frames, plus a frame period at 30 fps from the exposure to the frame in memory.
  double perception_ms = 60.0;
  // The randomised world (world/randomize.h; 0: the nominal world).
  std::uint64_t randomize = 0;
  // The camera calibration's error; unset: world K's draw, or in the nominal world drawn from
  // the seed. Tests set a zero error for the exact calibration.
  std::optional<CalibrationError> calibration_error;
  // Faults injected into the loop (faults/fault_spec.h; "": none, the devices untouched).
  std::string faults;
  // Colours calibrated on the spot from the standing robot's first frames instead of `colors`
  // (which then gives only the lambda table and the marker colours unseen; auto_colors.h).
  bool auto_colors = false;
};

/// A point of the run for the outputs (ground truth).
struct PathSample {
  double t_s = 0.0, x_m = 0.0, y_m = 0.0;
  double deviation_m = 0.0;
  double s_m = 0.0;  // the referee's progress along the track (laps included)
};

/// One gap crossed: what the robot turned from its first decision in the gap to the line found
/// again (truth, the gyro's sensor frame), and what the integrated heading got wrong of it.
struct GapTurn {
  double t_s = 0.0;  // when the line was found again
  std::string marker;
  double turned_deg = 0.0;
  double heading_error_deg = 0.0;
};

/// A footprint: where a foot stood when it took weight.
struct Footprint {
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
  bool right = false;
};

/// What the run did (the JSON of docs/formats.md, plus details).
struct MarathonResult {
  bool finished = false;
  double time_s = 0.0;      // simulated time at the finish (or at the end of the run)
  double distance_m = 0.0;  // progress along the track's centre line
  double max_deviation_m = 0.0;
  bool left_track = false;  // deviation beyond 0.50 m at any time
  int falls = 0;
  int steps = 0;                   // footsteps: a foot's touchdowns after the start (footprints)
  int motions = 0;                 // basic motions played
  double energy = 0.0;             // E = P_av + D_av + P_L of docs/method.md §7 over the whole run
  double p_av_w = 0.0;             // its P_av: mean absolute mechanical power of the leg joints
  double work_j = 0.0;             // P_av x run time: the leg joints' absolute mechanical work
  double wall_s = 0.0;             // the walk's wall time (setup and the closing files excluded)
  double realtime_factor = 0.0;    // simulated seconds walked per wall second
  double loop_cpu_s = 0.0;         // the process's CPU time over the walk (setup excluded)
  int warnings = 0;                // decision cycles that raised the warning band
  int lost_cycles = 0;             // decision cycles without the line in view
  int gaps_crossed = 0;            // crossings that ended with the new line followed
  int lines_refused = 0;           // decision cycles that refused the line in view as off course
  int planned_cycles = 0;          // decision cycles the local planner chose the motion
  std::string end_mode;            // the decision's last mode, or "time_limit"
  std::vector<GapTurn> gap_turns;  // every gap crossed, with the heading's error
  double heading_error_deg = 0.0;  // the integrated heading's error at the end of the run
  bool measured_energies = false;  // planner costs: measured energies (else durations)
  std::vector<std::string> track_warnings;
  std::vector<PathSample> path;
  std::vector<Footprint> footprints;
  std::vector<PathSample> warning_points, violation_points;
  double perception_ms = 0.0;
  nlohmann::ordered_json world;  // world_json() of the run's world and calibration error
  // With --faults: what was injected (FaultInjector::summary()); else null.
  nlohmann::ordered_json faults;

  // --auto-colors: what the calibration chose (null without it).
  nlohmann::ordered_json auto_colors;
};

/// Runs the marathon and writes OUT/summary.json, OUT/trajectory.png (each atomically) and,
/// unless options.lcm_url says otherwise, OUT/telemetry.lcm, creating OUT. Throws
/// stride::host::Error for bad input (files, flags) or an output that cannot be written.
MarathonResult run_marathon(const MarathonOptions& options);

/// The summary of docs/formats.md as JSON text (one object, fields in the contract's order, then
/// the extras).
std::string summary_json(const MarathonResult& result);

}  // namespace stride::sim
