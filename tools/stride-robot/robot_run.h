// stride-robot's run: the marathon on the real robot, in real time.
//
//   camera (V4L2 webcam, or an image sequence) -> marathon::MarathonLoop (perceive_line -> decision
//   and exact local planner -> keyframe player) -> C3024 board (streaming link: the player's
//   targets every control period; motion-code link: the number of each basic motion as it
//   starts) -> LCM telemetry, and a JSON summary at the end.
//
// The loop and its set-up are the simulator's (marathon::MarathonLoop,
// host/include/stride/host/marathon_setup.h), configured from the same files: motion library,
// colours, camera model, URDF, marathon parameters; plus the C3024 link config.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "stride/host/data_dir.h"

namespace stride::robot {

/// Everything stride-robot takes (flags in main.cpp; docs/robot.md).
struct RobotOptions {
  std::string c3024_path = host::data_path("hal/c3024.yaml");
  std::string device;  // "" = the config's
  std::string link;    // "" = the config's
  std::string motions_path = host::data_path("motions/hit2.yaml");
  std::string urdf_path = host::data_path("robots/hit2.urdf");
  std::string colors_path = host::data_path("colors/marathon.yaml");
  std::string camera_model_path = host::data_path("cameras/pro5000.yaml");
  std::string camera_device;  // V4L2, e.g. /dev/video0
  std::string gyro_device;    // IIO device directory of the yaw-rate gyro ("" = none)
  std::string images;         // directory or glob of frames (instead of the webcam)
  bool images_loop = false;
  std::string frame_size = "320x240";  // the webcam's capture size
  std::string replay_motion;           // replay this motion over and over (no camera, no decision)
  std::string lcm_url;
  std::string summary_path;  // also write the summary here (atomically)
  std::string record_dir;    // write every frame looked at here, as PPM (for --images later)
  double rate_hz = 50.0;
  double duration_s = 0.0;  // 0: until SIGINT/SIGTERM, the decision stops, or the frames end
  int status_every = 10;    // READ_STATUS every N ticks (streaming link; 0 never)
  double stand_s = 1.0;     // time to move to the start pose before walking
  std::string params_path =
      host::data_path("marathon.yaml");  // the marathon's parameters, as stride-sim's
  bool markers = true;
  // Overrides of the parameter file from the tuning flags (unset: the file's value).
  std::optional<bool> use_planner;     // plan.use_planner
  std::optional<double> tilt_gain;     // loop.tilt_gain_pitch and loop.tilt_gain_roll
  std::optional<double> look_ahead_s;  // loop.look_ahead_s
  std::optional<double> settle_s;      // loop.settle_s
  bool keep_torque = false;            // leave the servos powered at exit (streaming link)
};

/// Runs until a stop condition and returns the summary. Throws host::Error (one line,
/// naming the file, flag or device) for bad configuration, devices or frames.
nlohmann::ordered_json run_robot(const RobotOptions& options);

}  // namespace stride::robot
