// Analytic leg IK against a numerical baseline (damped least squares on the FK, the usual
// fallback of walking engines without a closed form), same targets, same process. Items = IK
// solutions per second; also the player's 100 Hz tick.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <vector>

#include "stride/gait/keyframe_player.h"
#include "stride/gait/leg_kinematics.h"
#include "stride/math/se2.h"

namespace {

using namespace stride;
using namespace stride::gait;

constexpr RobotModel kModel = hit2_fixture();

std::vector<FootPose> targets() {
  std::vector<FootPose> out;
  for (int i = 0; i < 64; ++i) {
    FootPose pose;
    const float t = static_cast<float>(i) / 64.0f * stride::math::kTwoPi;
    pose.sole_m = Eigen::Vector3f(0.04f * std::sin(t), -0.037f + 0.01f * std::cos(t),
                                  -0.225f + 0.015f * std::sin(2.0f * t));
    pose.rotation = rotation_ypr(0.2f * std::sin(t), 0.0f, 0.0f);
    out.push_back(pose);
  }
  return out;
}

// Pose error (position, and rotation as the vee of R_target^T R - its transpose).
Eigen::Matrix<float, 6, 1> pose_error(const FootPose& target, const LegAngles& q) {
  const FootPose got = leg_forward(kModel.leg, Side::kRight, q);
  Eigen::Matrix<float, 6, 1> e;
  e.head<3>() = got.sole_m - target.sole_m;
  const Eigen::Matrix3f r = target.rotation.transpose() * got.rotation;
  e.tail<3>() = 0.5f * Eigen::Vector3f(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));
  return e;
}

bool numeric_ik(const FootPose& target, LegAngles& q) {
  q = {0.0f, 0.0f, -0.5f, 1.0f, -0.5f, 0.0f};
  for (int iteration = 0; iteration < 50; ++iteration) {
    const Eigen::Matrix<float, 6, 1> e = pose_error(target, q);
    if (e.head<3>().norm() < 1e-6f && e.tail<3>().norm() < 1e-5f) return true;
    Eigen::Matrix<float, 6, 6> jacobian;
    for (int j = 0; j < 6; ++j) {
      LegAngles dq = q;
      dq[static_cast<std::size_t>(j)] += 1e-3f;
      jacobian.col(j) = (pose_error(target, dq) - e) / 1e-3f;
    }
    const Eigen::Matrix<float, 6, 6> damped =
        jacobian.transpose() * jacobian + 1e-6f * Eigen::Matrix<float, 6, 6>::Identity();
    const Eigen::Matrix<float, 6, 1> step = damped.ldlt().solve(jacobian.transpose() * e);
    for (int j = 0; j < 6; ++j) q[static_cast<std::size_t>(j)] -= step(j);
  }
  return false;
}

void BM_NumericLegIk(benchmark::State& state) {
  const auto poses = targets();
  LegAngles q{};
  std::int64_t solved = 0;
  for (auto _ : state) {
    for (const FootPose& pose : poses) solved += numeric_ik(pose, q) ? 1 : 0;
    benchmark::DoNotOptimize(q);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(poses.size()));
  state.counters["solved_fraction"] =
      static_cast<double>(solved) / static_cast<double>(state.iterations() * 64);
}

void BM_AnalyticLegIk(benchmark::State& state) {
  const auto poses = targets();
  LegAngles q{};
  std::int64_t solved = 0;
  for (auto _ : state) {
    for (const FootPose& pose : poses)
      solved += ok(leg_inverse(kModel, Side::kRight, pose, q)) ? 1 : 0;
    benchmark::DoNotOptimize(q);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(poses.size()));
  state.counters["solved_fraction"] =
      static_cast<double>(solved) / static_cast<double>(state.iterations() * 64);
}

void BM_PlayerTick(benchmark::State& state) {
  Motion motion;
  (void)set_name(motion.name, "wave");
  for (int k = 0; k < 100; ++k) {
    Keyframe frame;
    frame.time_s = 0.02f * static_cast<float>(k);
    for (std::size_t j = 0; j < kNumJoints; ++j)
      frame.angle_rad[j] = 0.1f * std::sin(0.1f * static_cast<float>(k + static_cast<int>(j)));
    (void)add_keyframe(motion, frame);
  }
  motion.duration_s = motion.keyframes[99].time_s;
  KeyframePlayer player(kModel, PlayerParams{});
  JointArray<float> q{};
  for (auto _ : state) {
    if (!player.busy()) (void)player.enqueue(motion);
    player.tick(q);
    benchmark::DoNotOptimize(q);
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_NumericLegIk);
BENCHMARK(BM_AnalyticLegIk);
BENCHMARK(BM_PlayerTick);

}  // namespace

BENCHMARK_MAIN();
