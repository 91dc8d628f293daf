// The marathon loop through a distorting lens: a short course is walked to the end whether the
// vision undistorts (--camera names the lens) or assumes a pinhole (--lens renders it alone).
#include <gtest/gtest.h>

#include <string>

#include "marathon/marathon.h"
#include "shipped_marathon_options.h"

namespace stride::sim {
namespace {

MarathonOptions short_straight() {
  return shipped_marathon_options(STRIDE_TEST_DATA_DIR "/marathon/short-straight.yaml");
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
