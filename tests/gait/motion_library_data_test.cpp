// The shipped libraries, data/motions/hit2.yaml (chained) and hit2_standing.yaml: all their
// motions present, regenerable from the URDF (keyframes match what stride-gait generate makes
// now), inside the URDF's limits, playable at 100 Hz without the servo speed limiter acting,
// energies measured or marked as not.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <string>

#include "stride/gait/basic_motions.h"
#include "stride/gait/keyframe_player.h"
#include "stride/host/motion_library.h"
#include "stride/host/robot_model_urdf.h"

namespace stride::host {
namespace {

using namespace stride::gait;

const std::string kSource = STRIDE_SOURCE_DIR;

struct Generator {
  RobotModel model = load_robot_model_urdf(kSource + "/data/robots/hit2.urdf");
  GaitParams gait;
  PreviewGains gains;
  std::unique_ptr<LibraryScratch> scratch = std::make_unique<LibraryScratch>();
  std::unique_ptr<MotionLibrary> fresh = std::make_unique<MotionLibrary>();
  std::size_t failed = 0;

  Generator() {
    EXPECT_EQ(
        compute_preview_gains(
            gait.control_period_s, com_height_m(model, gait), gait.zmp_weight, gait.jerk_weight,
            static_cast<std::size_t>(std::lround(gait.preview_time_s / gait.control_period_s)),
            gains),
        Status::kOk);
  }
};

// `file`'s motions `names` are what the generator made in `g` now, inside the joint limits,
// played at 100 Hz without the speed limiter, in their stated time.
template <std::size_t N>
void expect_current_and_playable(const Generator& g, const std::string& file,
                                 const std::array<const char*, N>& names) {
  const auto shipped = load_motion_library(kSource + "/data/motions/" + file);
  ASSERT_EQ(shipped->count, N) << file;
  for (const char* name : names) {
    const Motion* motion = find_motion(*shipped, name);
    ASSERT_NE(motion, nullptr) << file << ": " << name;
    const Motion* regenerated = find_motion(*g.fresh, name);
    ASSERT_NE(regenerated, nullptr) << name;
    ASSERT_EQ(motion->keyframe_count, regenerated->keyframe_count) << name;
    for (std::size_t k = 0; k < motion->keyframe_count; ++k) {
      for (std::size_t j = 0; j < kNumJoints; ++j) {
        ASSERT_NEAR(motion->keyframes[k].angle_rad[j], regenerated->keyframes[k].angle_rad[j],
                    1e-5f)
            << name << " keyframe " << k << " " << kJointNames[j] << ": data/motions/" << file
            << " is stale; run stride-gait generate (docs/tools.md)";
        ASSERT_GE(motion->keyframes[k].angle_rad[j], g.model.lower_rad[j]);
        ASSERT_LE(motion->keyframes[k].angle_rad[j], g.model.upper_rad[j]);
      }
    }
    if (motion->has_energy) {
      EXPECT_GT(motion->energy, 0.0f) << name;
    }
    KeyframePlayer player(g.model, PlayerParams{});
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

TEST(MotionLibraryData, ShippedChainedLibraryIsCurrentAndPlayable) {
  Generator g;
  LibraryParams library;
  library.curve_radius_m = 0.8f;  // `stride-gait generate --chained --curve-radius 0.8`
  std::array<MotionReport, kNumChainedMotions> reports{};
  ASSERT_EQ(build_chained_library(g.model, g.gait, library, g.gains, *g.scratch, *g.fresh, reports,
                                  g.failed),
            Status::kOk);
  std::array<const char*, kNumChainedMotions> names{};
  for (std::size_t i = 0; i < kNumChainedMotions; ++i) {
    names[i] = basic_motion_name(kChainedMotions[i]);
  }
  expect_current_and_playable(g, "hit2.yaml", names);
}

TEST(MotionLibraryData, ShippedStandingLibraryIsCurrentAndPlayable) {
  Generator g;
  std::array<MotionReport, kNumBasicMotions> reports{};
  ASSERT_EQ(build_motion_library(g.model, g.gait, LibraryParams{}, g.gains, *g.scratch, *g.fresh,
                                 reports, g.failed),
            Status::kOk);
  expect_current_and_playable(g, "hit2_standing.yaml", kBasicMotionNames);
}

}  // namespace
}  // namespace stride::host
