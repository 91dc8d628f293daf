// Servo files and robot servo side files: the shipped files load with their figures, every bad
// file is one line naming the file and the key.
#include "stride/host/servo_file.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <fstream>
#include <string>

#include "stride/host/error.h"

namespace stride::host {
namespace {

const std::string kServos = std::string(STRIDE_SOURCE_DIR) + "/data/servos";
constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

const char* const kGood = R"(model: T
ratings:
  - voltage_v: {value: 6.0, source: a}
    stall_torque_nm: {value: 2.0, source: a}
    no_load_speed_rad_s: {value: 6.0, source: a}
    stall_current_a: {value: 2.0, source: a}
proportional_band_deg: {value: 4.0, source: "estimate: b"}
dead_band_deg: {value: 0.1, source: c}
backlash_deg: {value: 0.3, source: c}
rotor_inertia_kg_m2: {value: 0.001, source: c}
friction_nm: {value: 0.05, source: c}
idle_current_a: {value: 0.01, source: c}
)";

std::string error_of(const std::string& text) {
  try {
    parse_servo_file(text, "s.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// kGood with the first occurrence of `from` replaced by `to`.
std::string edited(const std::string& from, const std::string& to) {
  std::string text = kGood;
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path =
      ::testing::TempDir() + "servo_file_" + std::to_string(getpid()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(ServoFile, ShippedFilesLoadWithTheirFigures) {
  const ServoSpec hsr = load_servo_file(kServos + "/hsr-5990tg.yaml");
  EXPECT_EQ(hsr.model, "HSR-5990TG");
  ASSERT_EQ(hsr.ratings.size(), 2u);
  EXPECT_DOUBLE_EQ(hsr.ratings[1].voltage_v, 7.4);
  EXPECT_DOUBLE_EQ(hsr.ratings[1].stall_torque_nm, 2.94);
  EXPECT_NEAR(hsr.ratings[1].no_load_speed_rad_s, (3.14159265358979 / 3.0) / 0.14, 0.01);
  EXPECT_GT(hsr.proportional_band_rad, hsr.dead_band_rad);
  const ServoSpec mx106 = load_servo_file(kServos + "/mx-106.yaml");
  ASSERT_EQ(mx106.ratings.size(), 3u);
  EXPECT_DOUBLE_EQ(mx106.ratings[1].stall_torque_nm, 8.4);
  EXPECT_NEAR(mx106.backlash_rad, 0.33 * kRadPerDeg, 1e-12);
  for (const char* name : {"mx-28", "mx-64"}) {
    EXPECT_EQ(load_servo_file(kServos + "/" + name + ".yaml").ratings.size(), 3u) << name;
  }
}

TEST(ServoFile, GoodTextReadsInSiUnits) {
  const ServoSpec s = parse_servo_file(kGood, "s.yaml");
  EXPECT_EQ(s.source, "s.yaml");
  EXPECT_NEAR(s.proportional_band_rad, 4.0 * kRadPerDeg, 1e-12);
  EXPECT_NEAR(s.backlash_rad, 0.3 * kRadPerDeg, 1e-12);
  EXPECT_DOUBLE_EQ(s.rotor_inertia_kg_m2, 0.001);
}

TEST(ServoFile, BadFilesNameFileAndKey) {
  EXPECT_EQ(error_of("model: [unclosed"),
            "s.yaml: not valid YAML (line 1): end of sequence flow not found");
  EXPECT_EQ(error_of(edited("friction_nm: {value: 0.05, source: c}\n", "")),
            "s.yaml: missing key 'friction_nm'");
  EXPECT_EQ(error_of(edited("{value: 0.05, source: c}", "0.05")),
            "s.yaml: friction_nm: expected {value: NUMBER, source: TEXT}");
  EXPECT_EQ(error_of(edited("{value: 0.05, source: c}", "{value: 0.05, source: ''}")),
            "s.yaml: friction_nm.source: must name where the value comes from, or say "
            "'estimate: why'");
  EXPECT_EQ(error_of(edited("value: 0.05", "value: .nan")),
            "s.yaml: friction_nm.value: '.nan' is not a finite number");
  EXPECT_EQ(error_of(edited("value: 0.05", "value: -0.05")),
            "s.yaml: friction_nm.value: must not be negative");
  EXPECT_EQ(error_of(edited("value: 0.05", "value: lots")),
            "s.yaml: friction_nm.value: 'lots' is not a number");
  EXPECT_EQ(
      error_of(edited("value: 2.0, source: a}\n    no_load", "value: 0, source: a}\n    no_load")),
      "s.yaml: ratings[0]: stall_torque_nm.value: must be positive");
  EXPECT_EQ(error_of(edited("friction_nm:", "frixion_nm: {value: 1, source: x}\nfriction_nm:")),
            "s.yaml: frixion_nm: unknown key");
  EXPECT_EQ(error_of(edited("dead_band_deg: {value: 0.1", "dead_band_deg: {value: 5")),
            "s.yaml: dead_band_deg: must be below proportional_band_deg");
  const std::string second = R"(  - voltage_v: {value: 5.0, source: a}
    stall_torque_nm: {value: 2.0, source: a}
    no_load_speed_rad_s: {value: 6.0, source: a}
    stall_current_a: {value: 2.0, source: a}
proportional_band_deg:)";
  EXPECT_EQ(error_of(edited("proportional_band_deg:", second)),
            "s.yaml: ratings[1]: voltage_v: ratings must be listed by rising voltage");
  EXPECT_EQ(error_of("model: T\n"), "s.yaml: missing key 'ratings'");
}

TEST(RobotServos, SideFileNextToTheUrdf) {
  EXPECT_EQ(robot_servos_path("/a/b/hit2.urdf"), "/a/b/hit2.servos.yaml");
  const RobotServos hit2 = load_robot_servos(
      robot_servos_path(std::string(STRIDE_SOURCE_DIR) + "/data/robots/hit2.urdf"), kServos);
  EXPECT_EQ(hit2.default_servo.model, "HSR-5990TG");
  EXPECT_TRUE(hit2.joint_servos.empty());
  EXPECT_EQ(hit2.battery.cells, 2);
}

TEST(RobotServos, PerJointModelsAndPathsRelativeToTheSideFile) {
  const std::string servo = write_temp("t.yaml", kGood);
  const std::string name = servo.substr(servo.rfind('/') + 1);
  const std::string side =
      write_temp("r.servos.yaml",
                 "servo: mx-64\njoints:\n  knee: " + name +
                     "\nbattery: {cells: 4, capacity_ah: 2.2, internal_resistance_ohm: 0.05}\n");
  const RobotServos r = load_robot_servos(side, kServos);
  EXPECT_EQ(r.default_servo.model, "MX-64");
  ASSERT_EQ(r.joint_servos.size(), 1u);
  EXPECT_EQ(r.joint_servos[0].first, "knee");
  EXPECT_EQ(r.joint_servos[0].second.model, "T");
  EXPECT_EQ(r.battery.cells, 4);
}

TEST(RobotServos, BadSideFilesNameFileAndKey) {
  const auto error = [](const std::string& text) {
    const std::string side = write_temp("bad.servos.yaml", text);
    try {
      load_robot_servos(side, kServos);
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.compare(0, side.size(), side), 0) << what;
      return what.substr(side.size());
    }
    return std::string();
  };
  EXPECT_EQ(error("joints: {}\n"), ": missing key 'servo'");
  EXPECT_EQ(
      error("servo: mx-64\nbattery: {cells: 2, capacity_ah: -1, internal_resistance_ohm: 0.1}\n"),
      ": battery: capacity_ah: must be a positive finite number");
  EXPECT_EQ(
      error("servo: mx-64\nbattery: {cells: 2.5, capacity_ah: 1, internal_resistance_ohm: 0.1}\n"),
      ": battery: cells: must be a whole number 1..24");
  EXPECT_EQ(error("servo: mx-64\nmotors: 3\n"), ": motors: unknown key");
  const std::string missing = error("servo: no-such-servo\n");
  EXPECT_EQ(missing.rfind(": servo: " + kServos + "/no-such-servo.yaml: ", 0), 0u) << missing;
}

}  // namespace
}  // namespace stride::host
