// The local planners of docs/method.md §8 on the paper's six basic motions, against brute force in
// the same process. Each iteration plans one goal of a fixed set of 64 (about two thirds
// reachable), so times are means per plan; "nodes" is the mean number of poses computed per plan.
//
//   BM_Exact/H           branch and bound (stride::planner::plan_exact)
//   BM_BruteForce/H      every sequence composed from scratch (the test oracle)
//   BM_ExhaustiveDfs/H   every sequence, reusing prefix poses (the fair unpruned baseline)
//   BM_Random/H/S        the paper's random planner with a budget of S draws; counters gap_pct
//                        (mean energy above the optimum where both reach), miss_pct (goals the
//                        exact planner reaches and the random one does not), over the 64 goals.
#include <benchmark/benchmark.h>

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "../../planner/brute_force_planner.h"
#include "stride/planner/local_planner.h"

namespace {

using stride::math::deg_to_rad;
using stride::math::Pose2;
using stride::planner::BasicMotion;
using stride::planner::MotionTable;
using stride::planner::Plan;
using stride::planner::PlanRequest;

const std::array<BasicMotion, 6> kMotions = {{
    {0.06f, 0.0f, 0.0f, 0.8f, 12.0f},              // forward
    {-0.04f, 0.0f, 0.0f, 0.8f, 11.0f},             // backward
    {0.0f, 0.03f, 0.0f, 0.8f, 10.0f},              // left
    {0.0f, -0.03f, 0.0f, 0.8f, 10.0f},             // right
    {0.0f, 0.0f, deg_to_rad(20.0f), 0.8f, 9.0f},   // turn left
    {0.0f, 0.0f, deg_to_rad(-20.0f), 0.8f, 9.0f},  // turn right
}};
const MotionTable kTable{kMotions.data(), kMotions.size()};

// 64 goals for horizon h: two of three near the end of a random h-motion walk (with noise, so
// some of those are out of reach too), one of three anywhere within 0.1 h metres.
std::vector<PlanRequest> goals(std::size_t horizon) {
  std::mt19937 rng(static_cast<unsigned>(1000 + horizon));
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::uniform_int_distribution<std::size_t> pick(0, kMotions.size() - 1);
  std::vector<PlanRequest> out;
  for (int i = 0; i < 64; ++i) {
    PlanRequest r;
    r.horizon = horizon;
    if (i % 3 != 2) {
      Pose2 pose;
      for (std::size_t k = 0; k < horizon; ++k) {
        const BasicMotion& m = kMotions[pick(rng)];
        pose = stride::math::compose(pose, Pose2{m.dx_m, m.dy_m, m.dtheta_rad});
      }
      r.goal = Pose2{pose.x_m + 0.02f * unit(rng), pose.y_m + 0.02f * unit(rng),
                     stride::math::wrap_angle(pose.theta_rad + 0.1f * unit(rng))};
    } else {
      const float reach = 0.1f * static_cast<float>(horizon);
      r.goal = Pose2{reach * unit(rng), reach * unit(rng), stride::math::kPi * unit(rng)};
    }
    out.push_back(r);
  }
  return out;
}

void BM_Exact(benchmark::State& state) {
  const auto requests = goals(static_cast<std::size_t>(state.range(0)));
  std::size_t i = 0;
  std::uint64_t nodes = 0;
  std::uint64_t reached = 0;
  for (auto _ : state) {
    Plan plan;
    if (!stride::ok(stride::planner::plan_exact(kTable, requests[i], plan))) {
      state.SkipWithError("plan_exact failed");
      break;
    }
    benchmark::DoNotOptimize(plan);
    nodes += plan.evaluated;
    reached += plan.reached ? 1u : 0u;
    i = (i + 1) % requests.size();
  }
  const auto n = static_cast<double>(state.iterations());
  state.counters["nodes"] = static_cast<double>(nodes) / n;
  state.counters["reached_pct"] = 100.0 * static_cast<double>(reached) / n;
  // Mean nodes over the goal set, split by outcome (the fallback runs a second search).
  double sum[2] = {0.0, 0.0};
  int count[2] = {0, 0};
  for (const PlanRequest& r : requests) {
    Plan plan;
    if (!stride::ok(stride::planner::plan_exact(kTable, r, plan))) break;
    sum[plan.reached ? 1 : 0] += plan.evaluated;
    ++count[plan.reached ? 1 : 0];
  }
  state.counters["nodes_reached"] = count[1] > 0 ? sum[1] / count[1] : 0.0;
  state.counters["nodes_fallback"] = count[0] > 0 ? sum[0] / count[0] : 0.0;
  state.SetItemsProcessed(state.iterations());
}

template <typename Baseline>
void run_baseline(benchmark::State& state, Baseline baseline) {
  const auto requests = goals(static_cast<std::size_t>(state.range(0)));
  std::size_t i = 0;
  std::uint64_t nodes = 0;
  for (auto _ : state) {
    std::size_t seen = 0;
    auto best = baseline(kTable, requests[i], &seen);
    benchmark::DoNotOptimize(best);
    nodes += seen;
    i = (i + 1) % requests.size();
  }
  state.counters["nodes"] = static_cast<double>(nodes) / static_cast<double>(state.iterations());
  state.SetItemsProcessed(state.iterations());
}

void BM_BruteForce(benchmark::State& state) {
  run_baseline(state, [](const MotionTable& t, const PlanRequest& r, std::size_t* seen) {
    return stride::planner::test::brute_force_plan(t, r, seen);
  });
}

void BM_ExhaustiveDfs(benchmark::State& state) {
  run_baseline(state, [](const MotionTable& t, const PlanRequest& r, std::size_t* seen) {
    return stride::planner::test::exhaustive_dfs_plan(t, r, seen);
  });
}

void BM_Random(benchmark::State& state) {
  const auto requests = goals(static_cast<std::size_t>(state.range(0)));
  stride::planner::RandomPlannerParams params;
  params.samples = static_cast<std::uint32_t>(state.range(1));
  // Quality over the whole goal set, seeds 1..8 per goal, outside the timed loop.
  double gap_sum = 0.0;
  int both = 0;
  int missed = 0;
  int exact_reached = 0;
  for (const PlanRequest& r : requests) {
    Plan exact;
    if (!stride::ok(stride::planner::plan_exact(kTable, r, exact))) state.SkipWithError("exact");
    if (!exact.reached) continue;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      params.seed = seed;
      Plan random;
      if (!stride::ok(stride::planner::plan_random(kTable, r, params, random))) {
        state.SkipWithError("random");
      }
      ++exact_reached;
      if (random.reached) {
        gap_sum += static_cast<double>(random.energy - exact.energy) /
                   static_cast<double>(exact.energy > 0.0f ? exact.energy : 1.0f);
        ++both;
      } else {
        ++missed;
      }
    }
  }
  std::size_t i = 0;
  std::uint64_t draws = 0;
  params.seed = 1;
  for (auto _ : state) {
    Plan plan;
    if (!stride::ok(stride::planner::plan_random(kTable, requests[i], params, plan))) {
      state.SkipWithError("plan_random failed");
      break;
    }
    benchmark::DoNotOptimize(plan);
    draws += plan.evaluated;
    i = (i + 1) % requests.size();
    ++params.seed;
  }
  state.counters["gap_pct"] = both > 0 ? 100.0 * gap_sum / both : 0.0;
  state.counters["miss_pct"] = exact_reached > 0 ? 100.0 * missed / exact_reached : 0.0;
  state.counters["nodes"] = static_cast<double>(draws) / static_cast<double>(state.iterations());
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_Exact)->Arg(3)->Arg(6)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ExhaustiveDfs)->Arg(3)->Arg(6)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BruteForce)->Arg(3)->Arg(6)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Random)
    ->ArgsProduct({{3, 6}, {25, 50, 100, 200, 400, 800, 1600, 3200, 6400}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
