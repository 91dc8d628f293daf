// Robot files (stride/host/joint_map.h): kid20's map read as written, one-line errors naming the
// file and the key, and the map applied: a URDF whose knees stand bent at its zero reads, through
// offsets, as the straight-legged kid20; a library checked against the robot it is for.
#include "stride/host/joint_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "stride/host/error.h"
#include "stride/host/motion_library.h"
#include "stride/host/robot_model_urdf.h"
#include "test_files.h"

namespace stride::host {
namespace {

const std::string kRobots = std::string(STRIDE_SOURCE_DIR) + "/data/robots";

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// `text` with `from` replaced once by `to`; fails the test when `from` is not there.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string map_error(const std::string& yaml) {
  try {
    parse_joint_map(yaml, "r.robot.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(JointMap, Kid20MapsTwentyJoints) {
  const JointMap map = load_joint_map(kRobots + "/kid20.robot.yaml");
  EXPECT_EQ(joint_count(map.joints), 20u);
  EXPECT_FALSE(has_joint(map.joints, index(Joint::kWaistYaw)));
  EXPECT_FALSE(has_joint(map.joints, index(Joint::kRightUpperArmYaw)));
  const JointBinding& knee = map.bindings[index(Joint::kLeftKnee)];
  EXPECT_EQ(knee.urdf_joint, "j_tibia_l");
  EXPECT_EQ(knee.sign, -1.0);
  EXPECT_EQ(knee.offset_rad, 0.0);
  EXPECT_EQ(map.bindings[index(Joint::kRightKnee)].sign, 1.0);
}

TEST(JointMap, BadFilesFailInOneLineNamingTheKey) {
  const std::string legs =
      "  r_hip_yaw: {urdf: a}\n  r_hip_roll: {urdf: b}\n  r_hip_pitch: {urdf: c}\n"
      "  r_knee: {urdf: d}\n  r_ankle_pitch: {urdf: e}\n  r_ankle_roll: {urdf: f}\n"
      "  l_hip_yaw: {urdf: g}\n  l_hip_roll: {urdf: h}\n  l_hip_pitch: {urdf: i}\n"
      "  l_knee: {urdf: j}\n  l_ankle_pitch: {urdf: k}\n";
  const std::string full = "joints:\n" + legs + "  l_ankle_roll: {urdf: l}\n";
  EXPECT_EQ(map_error(full), "");
  const std::pair<std::string, std::string> cases[] = {
      {"- 1", "r.robot.yaml: expected a mapping at the top"},
      {"robot: x\n" + full.substr(0), "r.robot.yaml: robot: unknown key (joints, gait)"},
      {"joints: [a]", "r.robot.yaml: joints: expected a mapping joint -> {urdf, ...}"},
      {"joints:\n" + legs,
       "r.robot.yaml: joints.l_ankle_roll: missing (every leg joint needs a URDF joint)"},
      {full + "  tail: {urdf: t}\n",
       "r.robot.yaml: joints.tail: not one of the gait's joints (docs/formats.md)"},
      {full + "  neck_pitch: {urdf: a}\n",
       "r.robot.yaml: joints.neck_pitch.urdf: 'a' already plays r_hip_yaw"},
      {full + "  neck_pitch: {urdf: n, sign: 2}\n",
       "r.robot.yaml: joints.neck_pitch.sign: must be 1 or -1"},
      {full + "  neck_pitch: {urdf: n, offset_rad: .nan}\n",
       "r.robot.yaml: joints.neck_pitch.offset_rad: '.nan' is not a finite number"},
      {full + "  neck_pitch: {urdf: n, offset_rad: 4}\n",
       "r.robot.yaml: joints.neck_pitch.offset_rad: 4 is out of range [-3.14159, 3.14159]"},
      {full + "  neck_pitch: {urdf: n, gain: 1}\n",
       "r.robot.yaml: joints.neck_pitch.gain: unknown key (urdf, sign, offset_rad)"},
      {full + "  neck_pitch: {sign: 1}\n", "r.robot.yaml: joints.neck_pitch.urdf: missing"},
      {full + "  neck_pitch: n\n",
       "r.robot.yaml: joints.neck_pitch: expected {urdf: NAME, sign: 1|-1, offset_rad: X}"},
  };
  for (const auto& [yaml, message] : cases) {
    const std::string error = map_error(yaml);
    EXPECT_EQ(error, message) << yaml;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
}

// A scratch folder holding a robot (URDF and robot file) under one stem.
class RobotDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::filesystem::temp_directory_path() /
        ("stride_joint_map_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string robot(const std::string& urdf, const std::string& map) {
    write((dir_ / "r.robot.yaml").string(), map);
    write((dir_ / "r.urdf").string(), urdf);
    return (dir_ / "r.urdf").string();
  }

  std::string load_error(const std::string& path) {
    try {
      load_robot_model_urdf(path);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }

  std::filesystem::path dir_;
};

// The joint line of `name` in `urdf` with `from` replaced by `to` in it.
std::string edit_joint(const std::string& urdf, const std::string& name, const std::string& from,
                       const std::string& to) {
  const std::size_t at = urdf.find("<joint name=\"" + name + "\"");
  EXPECT_NE(at, std::string::npos) << name;
  const std::size_t end = urdf.find('\n', at);
  return urdf.substr(0, at) + replaced(urdf.substr(at, end - at), from, to) + urdf.substr(end);
}

TEST_F(RobotDir, OffsetsStraightenKneesThatStandBentAtTheUrdfsZero) {
  const gait::RobotModel straight = load_robot_model_urdf(kRobots + "/kid20.urdf");
  // The knees' frames pitched by 0.3 rad, the ankles' back: the URDF's zero is a bent leg with
  // a level foot, which offsets turn into the gait's straight zero.
  std::string urdf = stride::test::read_text_file(kRobots + "/kid20.urdf");
  std::string map = stride::test::read_text_file(kRobots + "/kid20.robot.yaml");
  for (const char* side : {"r", "l"}) {
    const std::string s(side);
    urdf = edit_joint(urdf, "j_tibia_" + s, "xyz=\"0 0 -0.093\"",
                      "xyz=\"0 0 -0.093\" rpy=\"0 0.3 0\"");
    urdf = edit_joint(urdf, "j_ankle1_" + s, "xyz=\"0 0 -0.093\"",
                      "xyz=\"0 0 -0.093\" rpy=\"0 -0.3 0\"");
  }
  // urdf = sign * gait + offset, the frames turned about the joints' own axes (left: -y).
  map = replaced(map, "r_knee: {urdf: j_tibia_r}", "r_knee: {urdf: j_tibia_r, offset_rad: -0.3}");
  map = replaced(map, "r_ankle_pitch: {urdf: j_ankle1_r}",
                 "r_ankle_pitch: {urdf: j_ankle1_r, offset_rad: 0.3}");
  map = replaced(map, "l_knee: {urdf: j_tibia_l, sign: -1}",
                 "l_knee: {urdf: j_tibia_l, sign: -1, offset_rad: 0.3}");
  map = replaced(map, "l_ankle_pitch: {urdf: j_ankle1_l, sign: -1}",
                 "l_ankle_pitch: {urdf: j_ankle1_l, sign: -1, offset_rad: -0.3}");
  const std::string path = robot(urdf, map);
  const gait::RobotModel bent = load_robot_model_urdf(path);
  EXPECT_NEAR(bent.leg.thigh_length_m, straight.leg.thigh_length_m, 1e-6f);
  EXPECT_NEAR(bent.leg.shank_length_m, straight.leg.shank_length_m, 1e-6f);
  EXPECT_NEAR(bent.leg.hip_y_m, straight.leg.hip_y_m, 1e-6f);
  EXPECT_NEAR(bent.leg.ankle_to_sole_m, straight.leg.ankle_to_sole_m, 1e-6f);
  EXPECT_NEAR(bent.com_x_m, straight.com_x_m, 1e-6f);
  EXPECT_NEAR(bent.com_z_m, straight.com_z_m, 1e-6f);
  EXPECT_EQ(bent.joints, straight.joints);
  // The limits move with the zero: the right knee's URDF [0, 2.3] is the gait's [0.3, 2.6].
  EXPECT_NEAR(bent.lower_rad[index(Joint::kRightKnee)], 0.3f, 1e-6f);
  EXPECT_NEAR(bent.upper_rad[index(Joint::kRightKnee)], 2.6f, 1e-6f);
  EXPECT_NEAR(bent.lower_rad[index(Joint::kLeftKnee)], 0.3f, 1e-6f);
  EXPECT_NEAR(bent.upper_rad[index(Joint::kLeftKnee)], 2.6f, 1e-6f);

  // Without the offsets the bent knee is read as it stands, and refused.
  const std::string unmapped =
      robot(urdf, stride::test::read_text_file(kRobots + "/kid20.robot.yaml"));
  EXPECT_NE(load_error(unmapped).find("knee and ankle must lie straight below the hip"),
            std::string::npos)
      << load_error(unmapped);
}

TEST_F(RobotDir, MapErrorsNameTheRobotFile) {
  const std::string urdf = stride::test::read_text_file(kRobots + "/kid20.urdf");
  const std::string map = stride::test::read_text_file(kRobots + "/kid20.robot.yaml");
  const std::string file = (dir_ / "r.robot.yaml").string();
  const std::string urdf_file = (dir_ / "r.urdf").string();
  EXPECT_EQ(load_error(robot(urdf, replaced(map, "{urdf: j_tibia_r}", "{urdf: j_tibia_x}"))),
            file + ": joints.r_knee.urdf: " + urdf_file + " has no joint 'j_tibia_x'");
  EXPECT_EQ(load_error(robot(urdf, replaced(map, "{urdf: j_tibia_r}", "{urdf: j_camera}"))),
            file + ": joints.r_knee.urdf: 'j_camera' in " + urdf_file + " does not turn");
  EXPECT_EQ(load_error(robot(replaced(urdf, "\"j_pan\"", "\"waist_yaw\""),
                             replaced(map, "  neck_yaw: {urdf: j_pan}\n", ""))),
            file + ": joints.waist_yaw: " + urdf_file +
                "'s joint 'waist_yaw' carries the gait's name but does not play it");
  // A robot file that is not YAML is refused by name.
  EXPECT_NE(load_error(robot(urdf, "joints: [")).find(file), std::string::npos);
}

TEST(JointMap, ALibraryIsCheckedAgainstItsRobot) {
  const gait::RobotModel kid20 = load_robot_model_urdf(kRobots + "/kid20.urdf");
  const gait::RobotModel hit2 = load_robot_model_urdf(kRobots + "/hit2.urdf");
  EXPECT_EQ(joint_count(kid20.joints), 20u);
  EXPECT_EQ(hit2.joints, kAllJoints);
  const auto kid20_library =
      load_motion_library(std::string(STRIDE_SOURCE_DIR) + "/data/motions/kid20.yaml");
  const auto hit2_library =
      load_motion_library(std::string(STRIDE_SOURCE_DIR) + "/data/motions/hit2_standing.yaml");
  EXPECT_EQ(kid20_library->joints, kid20.joints);
  EXPECT_NO_THROW(check_library_robot(*kid20_library, "k.yaml", kid20, "kid20", "k.urdf"));
  EXPECT_NO_THROW(check_library_robot(*hit2_library, "h.yaml", hit2, "hit2", "h.urdf"));
  try {
    check_library_robot(*hit2_library, "h.yaml", kid20, "kid20", "k.urdf");
    ADD_FAILURE() << "a HIT-2 library accepted for kid20";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "h.yaml: is for robot 'hit2', not k.urdf's 'kid20'");
  }
  try {
    check_library_robot(*hit2_library, "h.yaml", kid20, "hit2", "k.urdf");
    ADD_FAILURE() << "a library driving joints the robot lacks accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("(lacks r_upper_arm_yaw, l_upper_arm_yaw, waist_yaw, "
                                         "waist_pitch)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace stride::host
