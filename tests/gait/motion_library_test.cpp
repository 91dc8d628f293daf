// The motion-library YAML reader/writer (host/motion_library): round trips and one-line
// errors that name the file and the field.
#include "stride/host/motion_library.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>

#include "stride/host/error.h"
#include "stride/math/se2.h"

namespace stride::host {
namespace {

std::unique_ptr<gait::MotionLibrary> random_library(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> angle(-1.5f, 1.5f);
  auto library = std::make_unique<gait::MotionLibrary>();
  EXPECT_EQ(gait::set_name(library->robot, "hit2"), Status::kOk);
  const char* names[] = {"forward", "turn_left", "curve_right"};
  for (const char* name : names) {
    gait::Motion motion;
    EXPECT_EQ(gait::set_name(motion.name, name), Status::kOk);
    const int frames = 5 + static_cast<int>(rng() % 20);
    for (int k = 0; k < frames; ++k) {
      gait::Keyframe frame;
      frame.time_s = 0.02f * static_cast<float>(k);
      for (float& a : frame.angle_rad) a = angle(rng);
      EXPECT_EQ(gait::add_keyframe(motion, frame), Status::kOk);
    }
    motion.duration_s = motion.keyframes[motion.keyframe_count - 1].time_s;
    motion.displacement = {angle(rng) * 0.1f, angle(rng) * 0.1f, angle(rng) * 0.3f};
    motion.has_energy = library->count == 1;
    motion.energy = motion.has_energy ? 12.345678f : 0.0f;
    motion.has_measured = library->count == 2;
    if (motion.has_measured) motion.measured = {0.0297f, -0.0031f, -0.0628f};
    EXPECT_EQ(gait::add_motion(*library, motion), Status::kOk);
  }
  return library;
}

std::string error_of(const std::string& yaml) {
  try {
    parse_motion_library(yaml, "lib.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kHeader = "robot: hit2\nmotions:\n";

std::string frame(double t, int n = 24, const char* value = "0.1") {
  std::string q;
  for (int j = 0; j < n; ++j) q += std::string(j == 0 ? "" : ", ") + value;
  return "      - {t: " + std::to_string(t) + ", q_rad: [" + q + "]}\n";
}

std::string motion(const std::string& name, const std::string& extra_frames = "",
                   const std::string& duration = "0.02") {
  return "  - name: " + name + "\n    duration_s: " + duration +
         "\n    displacement: {dx: 0.05, dy: 0.0, dtheta_deg: 10}\n    energy: null\n"
         "    keyframes:\n" +
         frame(0.0) + frame(0.02) + extra_frames;
}

TEST(MotionLibrary, RoundTripIsExact) {
  const auto library = random_library(7);
  const std::string text = motion_library_to_yaml(*library);
  const auto back = parse_motion_library(text, "mem");
  ASSERT_EQ(back->count, library->count);
  EXPECT_STREQ(back->robot.data(), "hit2");
  for (std::size_t i = 0; i < library->count; ++i) {
    const gait::Motion& a = library->motions[i];
    const gait::Motion& b = back->motions[i];
    EXPECT_STREQ(a.name.data(), b.name.data());
    EXPECT_EQ(a.duration_s, b.duration_s);
    EXPECT_EQ(a.displacement.dx_m, b.displacement.dx_m);
    EXPECT_EQ(a.displacement.dy_m, b.displacement.dy_m);
    EXPECT_NEAR(a.displacement.dtheta_rad, b.displacement.dtheta_rad, 1e-6);
    EXPECT_EQ(a.has_energy, b.has_energy);
    EXPECT_EQ(a.energy, b.energy);
    EXPECT_EQ(a.has_measured, b.has_measured);
    EXPECT_EQ(a.measured.dx_m, b.measured.dx_m);
    EXPECT_EQ(a.measured.dy_m, b.measured.dy_m);
    EXPECT_NEAR(a.measured.dtheta_rad, b.measured.dtheta_rad, 1e-6);
    ASSERT_EQ(a.keyframe_count, b.keyframe_count);
    for (std::size_t k = 0; k < a.keyframe_count; ++k) {
      EXPECT_EQ(a.keyframes[k].time_s, b.keyframes[k].time_s);
      EXPECT_EQ(a.keyframes[k].angle_rad, b.keyframes[k].angle_rad) << a.name.data() << " " << k;
    }
  }
  EXPECT_NE(text.find("energy: null  # not yet measured"), std::string::npos)
      << text.substr(0, 600);
  EXPECT_EQ(motion_library_to_yaml(*back), text) << "a second round trip changes nothing";
}

TEST(MotionLibrary, SaveAndLoadThroughAFile) {
  const auto library = random_library(11);
  const std::string path = ::testing::TempDir() + "/stride_motion_library_test.yaml";
  save_motion_library(path, *library);
  const auto back = load_motion_library(path);
  EXPECT_EQ(back->count, library->count);
  EXPECT_EQ(back->motions[2].keyframes[3].angle_rad, library->motions[2].keyframes[3].angle_rad);
  std::remove(path.c_str());
  EXPECT_THROW(load_motion_library(path), Error);
  try {
    load_motion_library(path);
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot open (missing)");
  }
}

TEST(MotionLibrary, JointColumnsMayBeReordered) {
  std::string yaml = "robot: hit2\njoints: [";
  for (std::size_t c = 0; c < kNumJoints; ++c) {
    yaml += std::string(c ? ", " : "") + kJointNames[kNumJoints - 1 - c];
  }
  std::string q;
  for (std::size_t c = 0; c < kNumJoints; ++c) q += (c ? ", " : "") + std::to_string(c);
  yaml +=
      "]\nmotions:\n  - name: m\n    duration_s: 0.1\n    displacement: {dx: 0, dy: 0, "
      "dtheta_deg: 0}\n    keyframes:\n      - {t: 0, q_rad: [" +
      q +
      "]}\n      - {t: 0.1, "
      "q_rad: [" +
      q + "]}\n";
  const auto library = parse_motion_library(yaml, "mem");
  // Column 0 is neck_pitch (the last joint), column 23 is r_hip_yaw.
  EXPECT_EQ(library->motions[0].keyframes[1].angle_rad[index(Joint::kNeckPitch)], 0.0f);
  EXPECT_EQ(library->motions[0].keyframes[1].angle_rad[index(Joint::kRightHipYaw)], 23.0f);
  EXPECT_FALSE(library->motions[0].has_energy) << "a missing energy is not measured";
}

TEST(MotionLibrary, MeasuredEnergyIsRead) {
  std::string yaml = std::string(kHeader) + motion("forward");
  yaml.replace(yaml.find("energy: null"), 12, "energy: 3.5");
  const auto library = parse_motion_library(yaml, "mem");
  EXPECT_TRUE(library->motions[0].has_energy);
  EXPECT_FLOAT_EQ(library->motions[0].energy, 3.5f);
  EXPECT_NEAR(library->motions[0].displacement.dtheta_rad, 10.0 * math::kPiDouble / 180.0, 1e-7);
}

TEST(MotionLibrary, MeasuredDisplacementIsReadAndOptional) {
  std::string yaml = std::string(kHeader) + motion("forward") + motion("turn");
  yaml.replace(yaml.find("energy: null"), 12,
               "measured: {dx: 0.031, dy: -0.002, dtheta_deg: -3.5}\n    energy: 3.5");
  const auto library = parse_motion_library(yaml, "mem");
  const gait::Motion& walked = library->motions[0];
  ASSERT_TRUE(walked.has_measured);
  EXPECT_FLOAT_EQ(walked.measured.dx_m, 0.031f);
  EXPECT_FLOAT_EQ(walked.measured.dy_m, -0.002f);
  EXPECT_NEAR(walked.measured.dtheta_rad, -3.5 * math::kPiDouble / 180.0, 1e-7);
  EXPECT_FLOAT_EQ(walked.displacement.dx_m, 0.05f) << "the nominal displacement stays";
  EXPECT_FALSE(library->motions[1].has_measured) << "a missing measurement is not measured";
  std::string bad = yaml;
  bad.replace(bad.find("dx: 0.031"), 9, "dx: far");
  EXPECT_EQ(error_of(bad), "lib.yaml: motions[0].measured.dx: 'far' is not a number");
  bad = yaml;
  bad.replace(bad.find("measured: {"), 11, "measured: [");
  bad.replace(bad.find("-3.5}"), 5, "-3.5]");
  EXPECT_EQ(error_of(bad), "lib.yaml: motions[0].measured: expected {dx, dy, dtheta_deg}");
}

TEST(MotionLibrary, ChainStateIsReadWrittenAndOptional) {
  std::string yaml = std::string(kHeader) + motion("walk_start") + motion("forward") +
                     motion("walk_stop") + motion("turn_left");
  yaml.replace(yaml.find("name: walk_start\n"), 17, "name: walk_start\n    chain: start\n");
  yaml.replace(yaml.find("name: forward\n"), 14, "name: forward\n    chain: walk\n");
  yaml.replace(yaml.find("name: walk_stop\n"), 16, "name: walk_stop\n    chain: stop\n");
  const auto library = parse_motion_library(yaml, "mem");
  EXPECT_EQ(library->motions[0].chain, gait::Chain::kStart);
  EXPECT_EQ(library->motions[1].chain, gait::Chain::kWalk);
  EXPECT_EQ(library->motions[2].chain, gait::Chain::kStop);
  EXPECT_EQ(library->motions[3].chain, gait::Chain::kStand) << "no key: a standing motion";
  const std::string text = motion_library_to_yaml(*library);
  EXPECT_NE(text.find("name: forward\n    chain: walk\n"), std::string::npos) << text;
  EXPECT_EQ(text.find("name: turn_left\n    chain:"), std::string::npos)
      << "a standing motion is written without the key";
  const auto back = parse_motion_library(text, "mem");
  for (std::size_t i = 0; i < library->count; ++i) {
    EXPECT_EQ(back->motions[i].chain, library->motions[i].chain) << i;
  }
  std::string bad = yaml;
  bad.replace(bad.find("chain: walk"), 11, "chain: run");
  EXPECT_EQ(error_of(bad),
            "lib.yaml: motions[1].chain: expected stand, start, walk or stop, got 'run'");
}

TEST(MotionLibrary, MalformedFilesGiveOneLineNamingTheField) {
  EXPECT_EQ(error_of(std::string(kHeader) + motion("a") + motion("b")), "(no error)");
  EXPECT_EQ(error_of("robot: [unclosed\n").rfind("lib.yaml: not valid YAML (line", 0), 0u);
  EXPECT_EQ(error_of("- 1\n- 2\n"), "lib.yaml: not a motion library (expected a YAML map)");
  EXPECT_EQ(error_of("motions: []\n"), "lib.yaml: robot: missing");
  EXPECT_EQ(error_of("robot: hit2\n"), "lib.yaml: motions: missing");
  EXPECT_EQ(error_of(std::string(kHeader) + motion("a") + motion("a")),
            "lib.yaml: motions[1].name: duplicate motion name 'a'");
  std::string bad_number = std::string(kHeader) + motion("a");
  bad_number.replace(bad_number.find("dx: 0.05"), 8, "dx: fast");
  EXPECT_EQ(error_of(bad_number), "lib.yaml: motions[0].displacement.dx: 'fast' is not a number");
  EXPECT_EQ(error_of(std::string(kHeader) + motion("a", frame(0.04, 23), "0.04")),
            "lib.yaml: motions[0].keyframes[2].q_rad: expected 24 numbers, got 23");
  EXPECT_EQ(error_of(std::string(kHeader) + motion("a", frame(0.01))),
            "lib.yaml: motions[0].keyframes[2].t: not after the previous keyframe's time");
  EXPECT_EQ(error_of(std::string(kHeader) + motion("a", "", "0.5"))
                .rfind("lib.yaml: motions[0].keyframes: last keyframe at t = 0.02", 0),
            0u);
  EXPECT_EQ(error_of(std::string(kHeader) + motion("a", frame(0.04, 24, ".nan"), "0.04")),
            "lib.yaml: motions[0].keyframes[2].q_rad[0]: '.nan' is not a finite number");
  EXPECT_EQ(error_of(std::string(kHeader) + motion("a", "", "-1")),
            "lib.yaml: motions[0].duration_s: must be > 0");
  std::string no_disp = std::string(kHeader) + motion("a");
  const std::size_t at = no_disp.find("    displacement");
  no_disp.erase(at, no_disp.find('\n', at) + 1 - at);
  EXPECT_EQ(error_of(no_disp), "lib.yaml: motions[0].displacement: missing");
  std::string many;
  for (std::size_t i = 0; i <= config::kMaxMotions; ++i) many += motion("m" + std::to_string(i));
  EXPECT_EQ(error_of(std::string(kHeader) + many),
            "lib.yaml: motions: 19 motions, more than the capacity 18");
  EXPECT_EQ(error_of("robot: hit2\njoints: [r_hip_yaw]\nmotions: []\n"),
            "lib.yaml: joints: expected 12 to 24 names, got 1");
  // A robot without arms lists its 12 leg joints; each must be there.
  EXPECT_EQ(
      error_of("robot: r\njoints: [r_hip_yaw, r_hip_roll, r_hip_pitch, r_knee, r_ankle_pitch, "
               "r_ankle_roll, l_hip_yaw, l_hip_roll, l_hip_pitch, l_knee, l_ankle_pitch, "
               "neck_pitch]\nmotions: []\n"),
      "lib.yaml: joints: leg joint 'l_ankle_roll' missing");
  EXPECT_EQ(error_of(std::string(kHeader) + motion("this_name_is_far_too_long_for_the_core")),
            "lib.yaml: motions[0].name: longer than 31 characters: "
            "'this_name_is_far_too_long_for_the_core'");
}

TEST(MotionLibrary, FailedSaveLeavesTheOldFile) {
  const auto library = random_library(3);
  gait::MotionLibrary broken = *library;
  broken.motions[1].duration_s = -1.0f;
  const std::string path = ::testing::TempDir() + "/stride_motion_library_keep.yaml";
  save_motion_library(path, *library);
  EXPECT_THROW(save_motion_library(path, broken), Error);
  EXPECT_EQ(load_motion_library(path)->count, 3u);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace stride::host
