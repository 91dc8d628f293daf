// The marathon loop through a distorting lens: a short course is walked to the end whether the
// vision undistorts (--camera names the lens) or assumes a pinhole (--lens renders it alone).
#include <gtest/gtest.h>

#include <string>

#include "marathon/marathon.h"

namespace stride::sim {
namespace {

MarathonOptions short_straight() {
  MarathonOptions o;
  o.track = STRIDE_TEST_DATA_DIR "/marathon/short-straight.yaml";
  o.robot = STRIDE_SOURCE_DIR "/data/robots/hit2.urdf";
  o.motions = STRIDE_SOURCE_DIR "/data/motions/hit2.yaml";
  o.colors = STRIDE_SOURCE_DIR "/data/colors/marathon.yaml";
  o.params = STRIDE_SOURCE_DIR "/data/marathon.yaml";
  o.out_dir = ::testing::TempDir();
  o.lcm_url = "memq://";
  o.max_seconds = 60.0;
  return o;
}

TEST(LensMarathon, ShortStraightIsFinishedThroughABarrelLens) {
  MarathonOptions undistorting = short_straight();
  undistorting.camera = STRIDE_SOURCE_DIR "/data/cameras/pro5000-barrel.yaml";
  MarathonOptions pinhole_vision = short_straight();
  pinhole_vision.camera = STRIDE_SOURCE_DIR "/data/cameras/pro5000.yaml";
  pinhole_vision.lens = STRIDE_SOURCE_DIR "/data/cameras/pro5000-barrel.yaml";
  for (const MarathonOptions* o : {&undistorting, &pinhole_vision}) {
    const MarathonResult r = run_marathon(*o);
    EXPECT_TRUE(r.finished) << o->camera << " along " << r.distance_m << " m in " << r.time_s
                            << " s, mode " << r.end_mode;
    EXPECT_EQ(r.falls, 0);
    EXPECT_LT(r.max_deviation_m, 0.25);
  }
}

}  // namespace
}  // namespace stride::sim
