// Simulator speed: the real-time factor of `stand` with and without the head camera rendering
// at 30 Hz, the world stepping the walking robot at the default solver settings against the
// previous ones, the whole marathon loop (target >= 5 on one core) with the servos' rows folded
// and bounded, and the renderer's frames per second.
#include <benchmark/benchmark.h>

#include <ctime>
#include <filesystem>

#include "marathon/marathon.h"
#include "render/render.h"
#include "stride/gait/keyframe_player.h"
#include "stride/host/motion_library.h"
#include "stride/host/robot_model_urdf.h"
#include "world/servo.h"
#include "world/sim_hal.h"
#include "world/simulation.h"

namespace {

using namespace stride::sim;

std::vector<double> crouch(const RobotModel& model) {
  std::vector<double> q(model.joints.size(), 0.0);
  for (std::size_t j = 0; j < q.size(); ++j) {
    const std::string& n = model.joints[j].name;
    if (n.find("hip_pitch") != std::string::npos) q[j] = -0.15;
    if (n.find("knee") != std::string::npos) q[j] = 0.3;
    if (n.find("ankle_pitch") != std::string::npos) q[j] = -0.15;
    if (n == "neck_pitch") q[j] = 0.61;
  }
  return q;
}

// Baseline: physics alone. Items = simulated seconds, so items/s is the real-time factor.
void BM_StandPhysicsOnly(benchmark::State& state) {
  const RobotModel model = load_urdf(STRIDE_DATA_DIR "/robots/hit2.urdf");
  Simulation sim(model);
  sim.place(crouch(model));
  for (auto _ : state) {
    sim.run(1.0);
    benchmark::DoNotOptimize(sim.com());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["realtime_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StandPhysicsOnly)->Unit(benchmark::kMillisecond)->UseRealTime();

// The world stepping the robot walking `forward` over and over, commanded by the core's keyframe
// player every 10 ms as the marathon does; items = simulated seconds, so items/s is the
// real-time factor. Arguments: step in us, QuickStep iterations (0: the exact solver), contact
// points per geom pair, the servos' rows folded (WorldConfig::fold_servo_rows); the exact solver
// at WorldConfig{}'s step with folded rows is ours (the default), with bounded rows and 1000 us /
// 60 iterations / 8 points (the cheapest QuickStep setting at which `forward` converges,
// docs/simulator.md) the baselines.
void BM_WalkPhysics(benchmark::State& state) {
  const RobotModel model = load_urdf(STRIDE_DATA_DIR "/robots/hit2.urdf");
  const auto library =
      stride::host::load_motion_library(STRIDE_DATA_DIR "/motions/hit2_standing.yaml");
  const stride::gait::Motion& forward = *stride::gait::find_motion(*library, "forward");
  WorldConfig world;
  world.step_s = static_cast<double>(state.range(0)) * 1e-6;
  world.solver = state.range(1) > 0 ? WorldConfig::Solver::kQuickStep : WorldConfig::Solver::kExact;
  world.quickstep_iterations = static_cast<int>(std::max<std::int64_t>(state.range(1), 1));
  world.max_contacts_per_pair = static_cast<int>(state.range(2));
  world.fold_servo_rows = state.range(3) != 0;
  load_robot_servos(model, world.servo);
  Simulation sim(model, world);
  const auto map = map_joints(model);
  std::vector<double> q = crouch(model);
  for (std::size_t i = 0; i < stride::kNumJoints; ++i) {
    q[static_cast<std::size_t>(map[i])] = static_cast<double>(forward.keyframes[0].angle_rad[i]);
  }
  sim.place(q);
  stride::gait::KeyframePlayer player(
      stride::host::load_robot_model_urdf(STRIDE_DATA_DIR "/robots/hit2.urdf"),
      stride::gait::PlayerParams{});
  player.reset(forward.keyframes[0].angle_rad);
  stride::JointArray<float> targets{};
  const double period_s = 0.01;  // the player's default tick, the marathon's
  for (auto _ : state) {
    for (int tick = 0; tick < 100; ++tick) {  // one simulated second
      if (!player.busy()) (void)player.play_now(forward);
      player.tick(targets);
      for (std::size_t i = 0; i < stride::kNumJoints; ++i) {
        q[static_cast<std::size_t>(map[i])] = static_cast<double>(targets[i]);
      }
      sim.command(q, period_s);
      sim.run(period_s);
    }
    if (sim.fallen()) state.SkipWithError("the robot fell");
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["realtime_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  // Solver runs per step: above 1 where the folded rows' guesses failed and a step was retaken.
  state.counters["solves_per_step"] = static_cast<double>(sim.solves()) /
                                      static_cast<double>(std::max<std::uint64_t>(sim.steps(), 1));
}
const std::int64_t kOurStepUs = static_cast<std::int64_t>(WorldConfig{}.step_s * 1e6);
const std::int64_t kOurIterations =
    WorldConfig{}.solver == WorldConfig::Solver::kExact ? 0 : WorldConfig{}.quickstep_iterations;
BENCHMARK(BM_WalkPhysics)
    ->ArgNames({"step_us", "iterations", "contacts", "fold"})
    ->Args({1000, 60, 8, 0})
    ->Args({kOurStepUs, kOurIterations, WorldConfig{}.max_contacts_per_pair, 0})
    ->Args({kOurStepUs, kOurIterations, WorldConfig{}.max_contacts_per_pair, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The whole loop as `stride-sim marathon` runs it (physics, camera, perception, decision, gait,
// telemetry into memq://) on the circle in seeded light, 30 simulated seconds an iteration.
// Process CPU time, so that other processes on the machine do not count; the real-time factor
// is simulated seconds per CPU second of the walk (MarathonResult::loop_cpu_s), a lap's cost.
// The one-off setup and closing (loading the files, settling the robot, the top view) is
// `setup_cpu_s`, per run. The argument folds the servos' rows (1, ours, the default world) or
// leaves them bounded (0, the baseline).
void BM_MarathonLoop(benchmark::State& state) {
  MarathonOptions options;
  options.robot = STRIDE_DATA_DIR "/robots/hit2.urdf";
  options.motions = STRIDE_DATA_DIR "/motions/hit2.yaml";
  options.colors = STRIDE_DATA_DIR "/colors/marathon.yaml";
  options.camera = STRIDE_DATA_DIR "/cameras/pro5000.yaml";
  options.params = STRIDE_DATA_DIR "/marathon.yaml";
  options.light_seed = 7;
  options.max_seconds = 30.0;
  options.lcm_url = "memq://";
  options.out_dir = (std::filesystem::temp_directory_path() / "stride-bench-marathon").string();
  options.world.fold_servo_rows = state.range(0) != 0;
  double simulated_s = 0.0, loop_cpu_s = 0.0, setup_cpu_s = 0.0;
  for (auto _ : state) {
    const std::clock_t start = std::clock();
    const MarathonResult result = run_marathon(options);
    const double cpu_s = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    if (result.falls > 0) state.SkipWithError("the robot fell");
    simulated_s += result.time_s;
    loop_cpu_s += result.loop_cpu_s;
    setup_cpu_s += cpu_s - result.loop_cpu_s;
  }
  state.counters["realtime_factor"] = simulated_s / std::max(loop_cpu_s, 1e-9);
  state.counters["setup_cpu_s"] = setup_cpu_s / static_cast<double>(state.iterations());
}
BENCHMARK(BM_MarathonLoop)
    ->ArgName("fold")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

// Ours: physics plus the head camera at 30 Hz (width x height from the arguments).
void BM_StandWithCamera30Hz(benchmark::State& state) {
  const RobotModel model = load_urdf(STRIDE_DATA_DIR "/robots/hit2.urdf");
  Simulation sim(model);
  sim.place(crouch(model));
  const Track track = Track::builtin("circle");
  RenderOptions options;
  options.light_seed = 7;
  options.distractors = 10;
  FloorRenderer renderer(track, options);
  SimCamera camera(
      sim, renderer,
      head_camera_intrinsics(static_cast<int>(state.range(0)), static_cast<int>(state.range(1))));
  std::vector<std::uint8_t> buffer(static_cast<std::size_t>(state.range(0) * state.range(1) * 3));
  stride::hal::FrameBuffer frame;
  frame.data = buffer.data();
  frame.capacity_bytes = buffer.size();
  for (auto _ : state) {
    for (int k = 0; k < 30; ++k) {
      for (int i = 0; i < 33; ++i) sim.step();
      if (camera.grab(frame) != stride::Status::kOk) state.SkipWithError("grab failed");
    }
    sim.run(0.01);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["realtime_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StandWithCamera30Hz)
    ->Args({320, 240})
    ->Args({640, 480})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The renderer alone, clean light vs the full seeded variation (blur, noise, shadows, patches).
void BM_Render(benchmark::State& state) {
  const Track track = Track::builtin("s-curve");
  RenderOptions options;
  options.light_seed = static_cast<std::uint64_t>(state.range(2));
  options.distractors = state.range(2) != 0 ? 10 : 0;
  options.tile_culling = state.range(3) != 0;
  FloorRenderer renderer(track, options);
  const auto intr =
      head_camera_intrinsics(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const auto pose = stride::vision::make_camera_pose(0.3f, 0.02f, 0.405f, 0.05f, 0.61f, 0.0f);
  cv::Mat img;
  std::uint64_t n = 0;
  for (auto _ : state) {
    renderer.render(intr, pose, img, n++);
    benchmark::DoNotOptimize(img.data);
  }
  state.SetItemsProcessed(state.iterations());
}
// Arguments: width, height, light seed, tile culling (0: the every-piece-at-every-pixel
// baseline, 1: ours).
BENCHMARK(BM_Render)
    ->ArgNames({"w", "h", "light", "cull"})
    ->Args({320, 240, 0, 0})
    ->Args({320, 240, 0, 1})
    ->Args({320, 240, 7, 0})
    ->Args({320, 240, 7, 1})
    ->Args({640, 480, 7, 0})
    ->Args({640, 480, 7, 1})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
