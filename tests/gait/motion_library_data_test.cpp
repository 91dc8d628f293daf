// The shipped data/motions/hit2.yaml: all basic motions present, regenerable from the URDF
// (keyframes match what stride-gait generate makes now), inside the URDF's limits, playable
// at 100 Hz without the servo speed limiter acting, energies measured or marked as not.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "stride/gait/basic_motions.h"
#include "stride/gait/keyframe_player.h"
#include "stride/host/motion_library.h"
#include "stride/host/robot_model_urdf.h"

namespace stride::host {
namespace {

using namespace stride::gait;

const std::string kSource = STRIDE_SOURCE_DIR;

TEST(MotionLibraryData, ShippedLibraryIsCurrentAndPlayable) {
  const RobotModel model = load_robot_model_urdf(kSource + "/data/robots/hit2.urdf");
  const auto shipped = load_motion_library(kSource + "/data/motions/hit2.yaml");
  ASSERT_EQ(shipped->count, kNumBasicMotions);
  const GaitParams gait;
  PreviewGains gains;
  ASSERT_EQ(compute_preview_gains(
                gait.control_period_s, com_height_m(model, gait), gait.zmp_weight, gait.jerk_weight,
                static_cast<std::size_t>(std::lround(gait.preview_time_s / gait.control_period_s)),
                gains),
            Status::kOk);
  auto scratch = std::make_unique<LibraryScratch>();
  auto fresh = std::make_unique<MotionLibrary>();
  std::array<MotionReport, kNumBasicMotions> reports{};
  std::size_t failed = 0;
  ASSERT_EQ(
      build_motion_library(model, gait, LibraryParams{}, gains, *scratch, *fresh, reports, failed),
      Status::kOk);
  for (const char* name : kBasicMotionNames) {
    const Motion* motion = find_motion(*shipped, name);
    ASSERT_NE(motion, nullptr) << name;
    const Motion* regenerated = find_motion(*fresh, name);
    ASSERT_EQ(motion->keyframe_count, regenerated->keyframe_count) << name;
    for (std::size_t k = 0; k < motion->keyframe_count; ++k) {
      for (std::size_t j = 0; j < kNumJoints; ++j) {
        ASSERT_NEAR(motion->keyframes[k].angle_rad[j], regenerated->keyframes[k].angle_rad[j],
                    1e-5f)
            << name << " keyframe " << k << " " << kJointNames[j]
            << ": data/motions/hit2.yaml is stale; run stride-gait generate";
        ASSERT_GE(motion->keyframes[k].angle_rad[j], model.lower_rad[j]);
        ASSERT_LE(motion->keyframes[k].angle_rad[j], model.upper_rad[j]);
      }
    }
    if (motion->has_energy) {
      EXPECT_GT(motion->energy, 0.0f) << name;
    }
    KeyframePlayer player(model, PlayerParams{});
    player.reset(motion->keyframes[0].angle_rad);
    ASSERT_EQ(player.play_now(*motion), Status::kOk);
    JointArray<float> q{};
    int ticks = 0;
    while (player.busy()) {
      player.tick(q);
      ++ticks;
    }
    EXPECT_EQ(player.speed_limited_ticks(), 0u) << name;
    EXPECT_EQ(ticks, static_cast<int>(std::lround(motion->duration_s / 0.01f))) << name;
  }
}

}  // namespace
}  // namespace stride::host
