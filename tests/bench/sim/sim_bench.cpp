// Simulator speed: the real-time factor of `stand` with and without the head camera rendering
// at 30 Hz (target >= 5 on one core with it), and the renderer's frames per second.
#include <benchmark/benchmark.h>

#include "render/render.h"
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
