// stride-gait as users run it: JSON on stdout, one line on stderr and a non-zero exit on bad
// input, and never a half-written or replaced library when generation fails.
#include <gtest/gtest.h>
#include "tool_run.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "stride/gait/basic_motions.h"
#include "stride/host/motion_library.h"
#include "test_files.h"

namespace {

struct ToolRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

ToolRun run(const std::string& args) {
  const stride::test::ToolRun r =
      stride::test::run_command(std::string(STRIDE_GAIT_BIN) + " " + args);
  ToolRun result;
  result.exit_code = r.status;
  result.out = r.out;
  result.err = r.err;
  return result;
}

const std::string kRobot = std::string(STRIDE_SOURCE_DIR) + "/data/robots/hit2.urdf";

TEST(StrideGaitTool, GeneratesTheChainedLibraryAndItsHandover) {
  const std::string out = ::testing::TempDir() + "/stride_gait_tool_chain.yaml";
  const ToolRun r = run("generate --chained --robot " + kRobot + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  ASSERT_EQ(json.at("motions").size(), stride::gait::kNumChainedMotions);
  EXPECT_GT(json.at("handover").at("com_velocity_m_s").at(0).get<double>(), 0.1);
  // No standing in a walk: forward walks a stride per step time.
  EXPECT_NEAR(json.at("forward_speed_m_s").get<double>(), 0.075 / 0.40, 1e-3);
  for (const auto& motion : json.at("motions")) {
    EXPECT_GT(motion.at("zmp_margin_m").get<double>(), 0.015) << motion.at("name");
  }
  const ToolRun checked = run("check --library " + out + " --robot " + kRobot);
  EXPECT_EQ(checked.exit_code, 0) << checked.err;
}

TEST(StrideGaitTool, GeneratesTheLibraryAndReportsIt) {
  const std::string out = ::testing::TempDir() + "/stride_gait_tool_lib.yaml";
  const ToolRun r = run("generate --robot " + kRobot + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_GE(json.at("forward_speed_m_s").get<double>(), 0.1);
  ASSERT_EQ(json.at("motions").size(), stride::gait::kNumBasicMotions);
  for (const auto& motion : json.at("motions")) {
    EXPECT_GT(motion.at("zmp_margin_m").get<double>(), 0.015) << motion.at("name");
    EXPECT_TRUE(motion.at("energy").is_null());
  }
  auto library = stride::host::load_motion_library(out);
  EXPECT_EQ(library->count, stride::gait::kNumBasicMotions);
  const ToolRun checked = run("check --library " + out + " --robot " + kRobot);
  EXPECT_EQ(checked.exit_code, 0) << checked.err;
  EXPECT_TRUE(nlohmann::json::parse(checked.out).at("ok").get<bool>());
  // A knee bent backwards past its limit is caught by check, naming motion, keyframe, joint.
  library->motions[2].keyframes[5].angle_rad[stride::index(stride::Joint::kLeftKnee)] = -0.5f;
  stride::host::save_motion_library(out, *library);
  const ToolRun broken = run("check --library " + out + " --robot " + kRobot);
  EXPECT_EQ(broken.exit_code, 1);
  EXPECT_EQ(broken.err, "stride-gait: " + out +
                            ": motion 'left' keyframe 5: l_knee = -0.500000 rad is outside its "
                            "limits\n");
  // Hips rolled in all through a motion, so that the soles overlap: caught by check, naming
  // motion and keyframe.
  library = stride::host::load_motion_library(out);
  stride::gait::Motion& forward = library->motions[0];
  for (std::size_t k = 0; k < forward.keyframe_count; ++k) {
    forward.keyframes[k].angle_rad[stride::index(stride::Joint::kLeftHipRoll)] -= 0.2f;
    forward.keyframes[k].angle_rad[stride::index(stride::Joint::kRightHipRoll)] += 0.2f;
  }
  stride::host::save_motion_library(out, *library);
  const ToolRun overlapping = run("check --library " + out + " --robot " + kRobot);
  EXPECT_EQ(overlapping.exit_code, 1);
  EXPECT_EQ(overlapping.err.rfind("stride-gait: " + out + ": motion 'forward' keyframe ", 0), 0u)
      << overlapping.err;
  EXPECT_NE(overlapping.err.find(": the soles are -0."), std::string::npos) << overlapping.err;
  EXPECT_FALSE(library->motions[0].has_energy);
  EXPECT_NE(stride::test::read_text_file(out).find("energy: null  # not yet measured"),
            std::string::npos);
  std::remove(out.c_str());
}

TEST(StrideGaitTool, BadInputIsOneLineAndLeavesTheOldFile) {
  const std::string out = ::testing::TempDir() + "/stride_gait_tool_keep.yaml";
  {
    std::ofstream keep(out);
    keep << "previous contents\n";
  }
  const std::string bad = ::testing::TempDir() + "/stride_gait_tool_bad.urdf";
  {
    std::ofstream file(bad);
    file << "<robot name=\"x\"><link name=\"a\"/>";  // truncated XML
  }
  ToolRun r = run("generate --robot " + bad + " --out " + out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "stride-gait: " + bad + ": not a valid URDF (urdfdom could not parse it)\n");
  // Steps the servos cannot make fast enough: refused, nothing written.
  r = run("generate --robot " + kRobot + " --out " + out + " --step-length 0.12 --step-time 0.2");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.rfind("stride-gait: motion '", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
  // Out of range, NaN or infinite: the flag is named, nothing written.
  for (const char* value : {"5", "nan", "-inf"}) {
    r = run("generate --robot " + kRobot + " --out " + out + " --step-length " + value);
    EXPECT_EQ(r.exit_code, 2) << value;
    EXPECT_NE(r.err.find("--step-length"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_EQ(stride::test::read_text_file(out), "previous contents\n");
  std::remove(out.c_str());
  std::remove(bad.c_str());
}

}  // namespace
