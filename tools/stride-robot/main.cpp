// stride-robot: the marathon on the real robot (docs/robot.md). Camera (V4L2 webcam, or an image
// sequence for bench-top runs) -> vision -> decision + planner -> gait player -> C3024 board,
// configured from the simulator's files, with LCM telemetry and a JSON summary on stdout.
#include "robot_run.h"
#include "stride/host/cli.h"

int main(int argc, char** argv) {
  CLI::App app{"Stride on the robot: camera -> vision -> decision -> planner -> gait -> C3024",
               "stride-robot"};
  stride::robot::RobotOptions o;
  app.add_option("--c3024", o.c3024_path, "C3024 link config (YAML)")->check(CLI::ExistingFile);
  app.add_option("--device", o.device, "serial device (overrides the config's device)");
  app.add_option("--link", o.link, "motion_code or streaming (overrides the config)");
  app.add_option("--motions", o.motions_path, "motion library (YAML)")->check(CLI::ExistingFile);
  app.add_option("--urdf,--robot", o.urdf_path, "robot model (URDF): joint and servo limits")
      ->check(CLI::ExistingFile);
  app.add_option("--colors", o.colors_path, "colour configuration (YAML)")
      ->check(CLI::ExistingFile);
  app.add_option("--camera-model", o.camera_model_path, "camera model and mount (YAML)")
      ->check(CLI::ExistingFile);
  app.add_option("--params", o.params_path,
                 "marathon parameters: decision, perception, plan, loop (YAML; default "
                 "data/marathon.yaml)");
  app.add_option("--camera", o.camera_device, "V4L2 webcam, e.g. /dev/video0");
  app.add_option("--gyro", o.gyro_device,
                 "IIO yaw-rate gyro, e.g. /sys/bus/iio/devices/iio:device0 (default: none)");
  app.add_option("--images", o.images,
                 "frames instead of the webcam: a directory or a glob (.ppm; .png/.jpg on hosts)");
  app.add_flag("--images-loop", o.images_loop, "start the frames again after the last one");
  app.add_option("--frame-size", o.frame_size, "webcam capture size (default 320x240)");
  app.add_option("--motion", o.replay_motion,
                 "replay this motion over and over (servo bring-up: no camera, no decision)");
  app.add_option("--lcm-url", o.lcm_url, "LCM URL for telemetry (default $LCM_DEFAULT_URL)");
  app.add_option("--summary", o.summary_path, "also write the JSON summary to this file");
  app.add_option("--record", o.record_dir,
                 "write each frame looked at to this directory as PPM (replay with --images)");
  app.add_option("--rate-hz", o.rate_hz, "control rate (default 50)")
      ->check(stride::host::FiniteRange(1.0, 200.0));
  app.add_option("--duration-s", o.duration_s, "stop after this long (0: until stopped)")
      ->check(stride::host::FiniteRange(0.0, 1e6));
  app.add_option("--status-every", o.status_every, "READ_STATUS and tilt every N ticks (0: never)")
      ->check(CLI::Range(0, 1000));
  app.add_option("--stand-s", o.stand_s, "time to move to the start pose (default 1)")
      ->check(stride::host::FiniteRange(0.0, 60.0));
  bool no_planner = false, no_markers = false;
  app.add_flag("--no-planner", no_planner, "the intent's motion, without the local planner");
  app.add_flag("--no-markers", no_markers, "do not look for arrow markers");
  // The tuning flags override the parameter file's values when given.
  double tilt_gain = 0.0, look_ahead_s = 0.0, settle_s = 0.0;
  auto* tilt = app.add_option("--tilt-gain", tilt_gain,
                              "gain of the gait's tilt correction (default: the params' "
                              "loop.tilt_gain_*, 0: off)")
                   ->check(stride::host::FiniteRange(0.0, 2.0));
  auto* look_ahead = app.add_option("--look-ahead", look_ahead_s,
                                    "look and decide this long before a motion ends, s "
                                    "(default: the params' loop.look_ahead_s, 0: after it)")
                         ->check(stride::host::FiniteRange(0.0, 2.0));
  auto* settle = app.add_option("--settle", settle_s,
                                "stand this long before looking when idle, s (default: the "
                                "params' loop.settle_s, 0.3)")
                     ->check(stride::host::FiniteRange(0.0, 2.0));
  app.add_flag("--keep-torque", o.keep_torque, "leave the servos powered at exit");
  app.callback([&] {
    if (no_planner) o.use_planner = false;
    if (tilt->count() > 0) o.tilt_gain = tilt_gain;
    if (look_ahead->count() > 0) o.look_ahead_s = look_ahead_s;
    if (settle->count() > 0) o.settle_s = settle_s;
    o.markers = !no_markers;
    const nlohmann::ordered_json summary = stride::robot::run_robot(o);
    stride::host::print_json(summary);
  });
  return stride::host::run_tool(app, argc, argv);
}
