// The marathon run the simulator tests start from: the HIT-2 with its shipped library, colours,
// camera and parameters on `track`, telemetry in process, at most 60 s.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "marathon/marathon.h"

namespace stride::sim {

inline MarathonOptions shipped_marathon_options(const std::string& track) {
  MarathonOptions o;
  o.track = track;
  o.robot = STRIDE_SOURCE_DIR "/data/robots/hit2.urdf";
  o.motions = STRIDE_SOURCE_DIR "/data/motions/hit2.yaml";
  o.colors = STRIDE_SOURCE_DIR "/data/colors/marathon.yaml";
  o.camera = STRIDE_SOURCE_DIR "/data/cameras/pro5000.yaml";
  o.params = STRIDE_SOURCE_DIR "/data/marathon.yaml";
  o.out_dir = ::testing::TempDir();
  o.lcm_url = "memq://";
  o.max_seconds = 60.0;
  return o;
}

}  // namespace stride::sim
