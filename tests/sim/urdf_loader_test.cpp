// The URDF loader: masses and centres equal the URDF's, fixed joints merge, frames merge and keep
// their names, bad inertias and unrepresentable robots are refused with the link or joint named.
#include "robot/urdf_loader.h"

#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>

#include "stride/host/error.h"
#include "stride/host/robot_model_urdf.h"
#include "stride/host/urdf_reader.h"
#include "stride/joints.h"
#include "test_files.h"

namespace {

using stride::sim::load_urdf;
using stride::sim::parse_urdf;
using stride::sim::RobotModel;

const std::string kHit2 = STRIDE_SOURCE_DIR "/data/robots/hit2.urdf";
const std::string kKid20 = STRIDE_TEST_DATA_DIR "/sim/kid20.urdf";
const std::string kWolfgang = STRIDE_TEST_DATA_DIR "/robots/wolfgang.urdf";
const std::string kSigmaban = STRIDE_TEST_DATA_DIR "/robots/sigmaban.urdf";
const std::string kImplausible = STRIDE_TEST_DATA_DIR "/sim/implausible_inertia.urdf";

// Independent oracle for the mass: the sum of every <mass value=...> in the file's text.
double text_mass(const std::string& xml) {
  const std::regex mass("<mass value=\"([^\"]+)\"");
  double sum = 0.0;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), mass); it != std::sregex_iterator();
       ++it) {
    sum += std::stod((*it)[1]);
  }
  return sum;
}

// Independent oracle for the COM: urdfdom's tree walked with plain translations (every joint
// origin of these robots is rotation-free, checked here).
Eigen::Vector3d urdf_com(const std::string& xml) {
  const auto model = urdf::parseURDF(xml);
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  double mass = 0.0;
  std::function<void(const urdf::LinkConstSharedPtr&, Eigen::Vector3d)> walk =
      [&](const urdf::LinkConstSharedPtr& link, Eigen::Vector3d at) {
        if (link->inertial) {
          const auto& o = link->inertial->origin.position;
          first += link->inertial->mass * (at + Eigen::Vector3d(o.x, o.y, o.z));
          mass += link->inertial->mass;
        }
        for (const auto& j : link->child_joints) {
          const auto& r = j->parent_to_joint_origin_transform.rotation;
          EXPECT_NEAR(std::abs(r.w), 1.0, 1e-12) << j->name;
          const auto& p = j->parent_to_joint_origin_transform.position;
          walk(model->getLink(j->child_link_name), at + Eigen::Vector3d(p.x, p.y, p.z));
        }
      };
  walk(model->getRoot(), Eigen::Vector3d::Zero());
  return first / mass;
}

TEST(UrdfLoader, Hit2MassAndComEqualTheUrdfs) {
  const RobotModel model = load_urdf(kHit2);
  const std::string xml = stride::test::read_text_file(kHit2);
  EXPECT_NEAR(model.total_mass_kg(), text_mass(xml), 1e-9);
  EXPECT_NEAR(model.total_mass_kg(), 3.53, 1e-6);  // docs/method.md §10
  EXPECT_LT((model.com() - urdf_com(xml)).norm(), 1e-9);
  EXPECT_EQ(model.joints.size(), 24u);
  // camera_link and imu_link are merged into their bodies (fixed joints).
  EXPECT_EQ(model.bodies.size(), 25u);
  EXPECT_EQ(model.find_body("camera_link"), model.find_body("head"));
  EXPECT_EQ(model.find_body("imu_link"), model.find_body("torso"));
}

TEST(UrdfLoader, Hit2FollowsTheKinematicSpec) {
  const RobotModel model = load_urdf(kHit2);
  for (const char* name : stride::kJointNames) EXPECT_GE(model.find_joint(name), 0) << name;
  const auto& knee = model.joints[static_cast<std::size_t>(model.find_joint("r_knee"))];
  EXPECT_NEAR(knee.anchor.z(), -0.135, 1e-9);
  EXPECT_NEAR(knee.anchor.y(), -0.037, 1e-9);
  EXPECT_NEAR(knee.lower_rad, 0.0, 1e-12);
  EXPECT_NEAR(knee.upper_rad, 2.3, 1e-12);
  EXPECT_NEAR(knee.effort_nm, 2.94, 1e-12);
  EXPECT_NEAR(knee.velocity_radps, 7.48, 1e-12);
  // Sole 0.265 m below the pelvis origin, head top 0.185 m above (0.45 m tall).
  double lowest = 1e9, highest = -1e9;
  for (const auto& body : model.bodies) {
    for (const auto& g : body.geoms) {
      lowest = std::min(lowest, g.pose.translation().z() - g.size.z() / 2);
      highest = std::max(highest, g.pose.translation().z() + g.size.z() / 2);
    }
  }
  EXPECT_NEAR(lowest, -0.265, 1e-9);
  EXPECT_NEAR(highest, 0.185, 1e-9);
  // Feet no larger than 11 x 7 cm.
  const auto& foot = model.bodies[static_cast<std::size_t>(model.find_body("l_foot"))];
  ASSERT_EQ(foot.geoms.size(), 1u);
  EXPECT_LE(foot.geoms[0].size.x(), 0.11);
  EXPECT_LE(foot.geoms[0].size.y(), 0.07);
}

// The simulator and the gait read one description: the same limits, mass and centre.
TEST(UrdfLoader, Hit2AgreesWithTheGaitsModel) {
  const RobotModel model = load_urdf(kHit2);
  const stride::gait::RobotModel gait = stride::host::load_robot_model_urdf(kHit2);
  for (std::size_t j = 0; j < stride::kNumJoints; ++j) {
    const int index = model.find_joint(stride::kJointNames[j]);
    ASSERT_GE(index, 0) << stride::kJointNames[j];
    const auto& joint = model.joints[static_cast<std::size_t>(index)];
    EXPECT_EQ(static_cast<float>(joint.lower_rad), gait.lower_rad[j]) << joint.name;
    EXPECT_EQ(static_cast<float>(joint.upper_rad), gait.upper_rad[j]) << joint.name;
  }
  EXPECT_EQ(static_cast<float>(model.total_mass_kg()), gait.mass_kg);
  EXPECT_NEAR(model.com().x(), gait.com_x_m, 1e-6);
  EXPECT_NEAR(model.com().z(), gait.com_z_m, 1e-6);
}

TEST(UrdfLoader, Kid20Loads) {
  const RobotModel model = load_urdf(kKid20);
  EXPECT_EQ(model.joints.size(), 20u);
  EXPECT_NEAR(model.total_mass_kg(), text_mass(stride::test::read_text_file(kKid20)), 1e-9);
  EXPECT_LE(model.joints[0].effort_nm, stride::sim::Hsr5990tg::kStallTorqueNm);
}

std::string one_link_robot(const std::string& inertia, const std::string& mass = "0.5") {
  return R"(<robot name="t"><link name="base"><inertial><mass value="1"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
      <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
    <link name="bad_link"><inertial><mass value=")" +
         mass + R"("/>)" + inertia + R"(</inertial>
      <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
    <joint name="j" type="revolute"><parent link="base"/><child link="bad_link"/>
      <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>)";
}

void expect_refused(const std::string& xml, const std::string& what) {
  try {
    parse_urdf(xml, "test.urdf");
    FAIL() << "accepted: " << what;
  } catch (const stride::host::Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("test.urdf"), std::string::npos) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
  }
}

TEST(UrdfLoader, RefusesNonPhysicalInertiasNamingTheLink) {
  // Not positive definite.
  expect_refused(
      one_link_robot(R"(<inertia ixx="-0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>)"),
      "link 'bad_link': inertia is not positive definite");
  // Triangle inequality: 0.001 + 0.001 < 0.005.
  expect_refused(
      one_link_robot(R"(<inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.005"/>)"),
      "link 'bad_link': inertia breaks the triangle inequality");
  // 1000x too large for a 10 cm box of 0.5 kg (its true moments are ~8e-4).
  expect_refused(
      one_link_robot(R"(<inertia ixx="0.8" ixy="0" ixz="0" iyy="0.8" iyz="0" izz="0.8"/>)"),
      "link 'bad_link': inertia is implausibly large");
  // 10^5 x too small.
  expect_refused(
      one_link_robot(R"(<inertia ixx="8e-9" ixy="0" ixz="0" iyy="8e-9" iyz="0" izz="8e-9"/>)"),
      "link 'bad_link': inertia is implausibly small");
  // A negative mass.
  expect_refused(
      one_link_robot(R"(<inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>)",
                     "-1"),
      "link 'bad_link'");
  // The physical one loads.
  EXPECT_NO_THROW(parse_urdf(
      one_link_robot(
          R"(<inertia ixx="0.0008" ixy="0" ixz="0" iyy="0.0008" iyz="0" izz="0.0008"/>)"),
      "test.urdf"));
}

TEST(UrdfLoader, RefusesWhatItCannotRepresent) {
  expect_refused(R"(<robot name="t"><link name="a"><inertial><mass value="1"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link></robot>)",
                 "no movable");
  std::string prismatic = one_link_robot(
      R"(<inertia ixx="0.0008" ixy="0" ixz="0" iyy="0.0008" iyz="0" izz="0.0008"/>)");
  prismatic.replace(prismatic.find("revolute"), 8, "prismatic");
  expect_refused(prismatic, "joint 'j'");
  expect_refused("<robot name='t'><link name='a'/><joint name='x' type='revolute'/></robot>",
                 "not a valid URDF");
  EXPECT_THROW(load_urdf("/nonexistent/robot.urdf"), stride::host::Error);
}

TEST(UrdfLoader, UnreadableMeshBecomesAnInertiaMatchedBox) {
  std::string xml = one_link_robot(
      R"(<inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/>)");
  const std::string box =
      R"(<collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
    <joint)";
  const auto at = xml.find(box);
  ASSERT_NE(at, std::string::npos);
  xml.replace(
      at, box.size(),
      R"(<collision><geometry><mesh filename="package://x/none.stl"/></geometry></collision></link>
    <joint)");
  const RobotModel model = parse_urdf(xml, "test.urdf");
  const auto& body = model.bodies[1];
  ASSERT_EQ(body.geoms.size(), 1u);
  EXPECT_TRUE(body.geoms[0].from_mesh);
  // A solid box with those moments: a^2 = 6 (Iyy + Izz - Ixx) / m etc.
  std::vector<double> sides{body.geoms[0].size.x(), body.geoms[0].size.y(), body.geoms[0].size.z()};
  std::sort(sides.begin(), sides.end());
  EXPECT_NEAR(sides[2], std::sqrt(6.0 * (0.0005 + 0.0005 - 0.0002) / 0.5), 1e-9);
  EXPECT_NEAR(sides[0], std::sqrt(6.0 * (0.0002 + 0.0005 - 0.0005) / 0.5), 1e-9);
  EXPECT_FALSE(model.warnings.empty());
}

// A ROS-style robot: a massless root (1e-9 kg, zero inertia) above the trunk, an IMU frame
// without <inertial>, a camera frame, and a sole frame with a toe frame below it on the leg.
const char* const kFramesRobot = R"(<robot name="frames">
  <link name="base_link"><inertial><mass value="1e-9"/>
    <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <link name="trunk"><inertial><origin xyz="0 0 0.05"/><mass value="1"/>
    <inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial>
    <collision><origin xyz="0 0 0.05"/><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="base_to_trunk" type="fixed"><parent link="base_link"/><child link="trunk"/>
    <origin xyz="0 0 0.2"/></joint>
  <link name="imu_link"/>
  <joint name="imu_joint" type="fixed"><parent link="trunk"/><child link="imu_link"/>
    <origin xyz="0.01 0 0.03"/></joint>
  <link name="camera"><inertial><mass value="1e-9"/>
    <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <joint name="camera_joint" type="fixed"><parent link="trunk"/><child link="camera"/>
    <origin xyz="0.04 0 0.09" rpy="0 0.6 0"/></joint>
  <link name="leg"><inertial><origin xyz="0 0 -0.1"/><mass value="0.3"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.0001"/></inertial>
    <collision><origin xyz="0 0 -0.1"/><geometry><box size="0.04 0.04 0.2"/></geometry></collision>
  </link>
  <joint name="hip" type="revolute"><parent link="trunk"/><child link="leg"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="2" velocity="5"/></joint>
  <link name="l_sole"><inertial><mass value="1e-9"/>
    <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <joint name="sole_joint" type="fixed"><parent link="leg"/><child link="l_sole"/>
    <origin xyz="0 0 -0.2"/></joint>
  <link name="l_toe"/>
  <joint name="toe_joint" type="fixed"><parent link="l_sole"/><child link="l_toe"/>
    <origin xyz="0.05 0 0"/></joint>
</robot>)";

TEST(UrdfLoader, FramesMergeIntoTheirLinksAndKeepTheirNames) {
  const RobotModel model = parse_urdf(kFramesRobot, "frames.urdf");
  ASSERT_EQ(model.bodies.size(), 2u);
  // The massless root merges into the trunk below it; the body is named after the trunk.
  EXPECT_EQ(model.bodies[0].name, "trunk");
  for (const char* frame : {"base_link", "trunk", "imu_link", "camera"}) {
    EXPECT_EQ(model.find_body(frame), 0) << frame;
  }
  EXPECT_EQ(model.find_body("l_sole"), 1);
  EXPECT_EQ(model.find_body("l_toe"), 1);
  // Frame poses in the zero pose, through chains of fixed joints.
  const auto& camera = model.frames[static_cast<std::size_t>(model.find_frame("camera"))].pose;
  EXPECT_LT((camera.translation() - Eigen::Vector3d(0.04, 0, 0.29)).norm(), 1e-12);
  EXPECT_NEAR(std::asin(-camera.linear()(2, 0)), 0.6, 1e-12);
  const auto& toe = model.frames[static_cast<std::size_t>(model.find_frame("l_toe"))].pose;
  EXPECT_LT((toe.translation() - Eigen::Vector3d(0.05, 0, 0.0)).norm(), 1e-12);
  // The frames' 1e-9 kg are kept; the bodies are their links with mass.
  EXPECT_NEAR(model.total_mass_kg(), 1.3 + 3e-9, 1e-12);
  EXPECT_LT((model.bodies[0].com - Eigen::Vector3d(0, 0, 0.25)).norm(), 1e-8);
  EXPECT_LT((model.bodies[0].inertia - 0.0017 * Eigen::Matrix3d::Identity()).norm(), 1e-9);
}

TEST(UrdfLoader, FramesAreNotLinksWithMass) {
  const stride::host::UrdfRobot urdf = stride::host::parse_urdf(kFramesRobot, "frames.urdf");
  for (const char* frame : {"base_link", "imu_link", "camera", "l_sole", "l_toe"}) {
    EXPECT_TRUE(urdf.links[static_cast<std::size_t>(urdf.find_link(frame))].frame) << frame;
  }
  for (const char* link : {"trunk", "leg"}) {
    EXPECT_FALSE(urdf.links[static_cast<std::size_t>(urdf.find_link(link))].frame) << link;
  }
  // Near-zero: 1e-4 of the robot's mass, at least 1e-6 kg.
  EXPECT_DOUBLE_EQ(stride::host::frame_mass_limit_kg(6.0), 6e-4);
  EXPECT_DOUBLE_EQ(stride::host::frame_mass_limit_kg(0.001), 1e-6);
}

// What is not a frame is checked on its own, as before.
TEST(UrdfLoader, LinksThatAreNotFramesAreStillChecked) {
  const auto with_camera = [](const std::string& mass, const std::string& moment) {
    std::string xml = kFramesRobot;
    const std::string camera = R"(<link name="camera"><inertial><mass value="1e-9"/>
    <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>)";
    const auto at = xml.find(camera);
    EXPECT_NE(at, std::string::npos);
    xml.replace(at, camera.size(),
                R"(<link name="camera"><inertial><mass value=")" + mass + R"("/><inertia ixx=")" +
                    moment + R"(" ixy="0" ixz="0" iyy=")" + moment + R"(" iyz="0" izz=")" + moment +
                    R"("/></inertial></link>)");
    return xml;
  };
  // A point mass of 10 g is no frame: zero inertia is not positive definite.
  expect_refused(with_camera("0.01", "0"), "link 'camera': inertia is not positive definite");
  // Near-zero mass with a real inertia is no frame either: a radius of gyration of 1000 m.
  expect_refused(with_camera("1e-9", "1e-3"), "link 'camera': inertia is implausible");
  // A negative mass never makes a frame.
  expect_refused(with_camera("-1e-9", "0"), "link 'camera': mass -1e-09 kg is not positive");
}

// Links with mass fixed together are checked again as one body: two plausible 1 kg links 3 m
// apart (no geometry to size them) make a body with a radius of gyration of 1.5 m.
TEST(UrdfLoader, RefusesAnImplausibleMergedBody) {
  const std::string mass = R"(<inertial><mass value="1"/>
      <inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>)";
  const std::string xml = "<robot name='t'><link name='a'>" + mass + "</link><link name='b'>" +
                          mass + "</link><link name='c'>" + mass + "</link>" + R"(
      <joint name="ab" type="fixed"><parent link="a"/><child link="b"/>
        <origin xyz="3 0 0"/></joint>
      <joint name="ac" type="revolute"><parent link="a"/><child link="c"/>
        <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>)";
  expect_refused(xml, "merged body 'a': inertia is implausible for a kid-size robot's link");
}

TEST(UrdfLoader, AMovingBodyOfFramesOnlyIsRefused) {
  std::string xml = kFramesRobot;
  const std::string leg_mass = R"(<mass value="0.3"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.0001"/>)";
  const auto at = xml.find(leg_mass);
  ASSERT_NE(at, std::string::npos);
  xml.replace(at, leg_mass.size(),
              R"(<mass value="1e-9"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>)");
  expect_refused(xml, "link 'leg' has no mass");
}

// The Darwin-OP's fault: its frames are taken, the trunk's metres of gyration are not.
TEST(UrdfLoader, RefusesAnImplausibleTrunkBehindFrames) {
  try {
    load_urdf(kImplausible);
    FAIL() << "accepted " << kImplausible;
  } catch (const stride::host::Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("implausible_inertia.urdf: link 'body': inertia is implausibly large"),
              std::string::npos)
        << message;
  }
}

// The Bit-Bots robots: 20 hinges, their frames merged, masses the files' sums, body 0 named after
// the link with mass below the massless root.
RobotModel load_bitbots_robot(const std::string& path, double mass_kg, const std::string& trunk) {
  RobotModel model = load_urdf(path);
  EXPECT_EQ(model.joints.size(), 20u);
  EXPECT_EQ(model.bodies.size(), 21u);
  EXPECT_NEAR(model.total_mass_kg(), text_mass(stride::test::read_text_file(path)), 1e-9);
  EXPECT_NEAR(model.total_mass_kg(), mass_kg, 0.01);
  EXPECT_EQ(model.bodies[0].name, trunk);
  EXPECT_EQ(model.find_body("base_link"), 0);
  return model;
}

TEST(UrdfLoader, WolfgangLoads) {
  const RobotModel model = load_bitbots_robot(kWolfgang, 6.12, "torso");  // base_link: 0.1 g
  EXPECT_EQ(model.find_body("imu_frame_uncalibrated"), 0);
  EXPECT_EQ(model.find_body("camera"), model.find_body("head"));
  EXPECT_EQ(model.find_body("l_sole"), model.find_body("l_foot"));
  EXPECT_EQ(model.find_body("rlb"), model.find_body("r_foot"));  // a 1.7 g cleat, with inertia
}

TEST(UrdfLoader, SigmabanLoads) {
  const RobotModel model = load_bitbots_robot(kSigmaban, 7.57, "torso_2023");  // no <inertial>
  EXPECT_EQ(model.find_body("camera"), model.find_body("head_2023__field_of_view_false"));
  EXPECT_EQ(model.find_body("l_sole"), model.find_body("left_foot_cleat_front_right"));
  EXPECT_EQ(model.find_body("trunk"), 0);
}

// Wolfgang's zero pose stands on feet pitched 15 deg (its shank links lean); levelling turns its
// ankles only, and leaves robots with level soles (Sigmaban) or without sole frames (HIT-2) alone.
TEST(UrdfLoader, LevelSolesTurnsOnlyTheAnkles) {
  const RobotModel wolfgang = load_urdf(kWolfgang);
  const std::vector<double> zero(wolfgang.joints.size(), 0.0);
  const std::vector<double> q = stride::sim::level_soles(wolfgang, zero);
  for (std::size_t j = 0; j < q.size(); ++j) {
    const std::string& name = wolfgang.joints[j].name;
    if (name.find("Ankle") == std::string::npos) {
      EXPECT_EQ(q[j], 0.0) << name;
    }
  }
  const double pitch = q[static_cast<std::size_t>(wolfgang.find_joint("LAnklePitch"))];
  EXPECT_NEAR(std::fabs(pitch), 15.0 * M_PI / 180.0, 0.02) << pitch;
  // The soles' z axes point up: rotate each by its chain of hinges.
  for (const char* sole : {"l_sole", "r_sole"}) {
    const auto& frame = wolfgang.frames[static_cast<std::size_t>(wolfgang.find_frame(sole))];
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    for (int b = frame.body; b > 0; b = wolfgang.bodies[static_cast<std::size_t>(b)].parent) {
      const auto j = static_cast<std::size_t>(wolfgang.bodies[static_cast<std::size_t>(b)].joint);
      r = Eigen::AngleAxisd(q[j], wolfgang.joints[j].axis).toRotationMatrix() * r;
    }
    EXPECT_GT((r * frame.pose.linear()).col(2).z(), std::cos(1e-6)) << sole;
  }
  for (const std::string& path : {kSigmaban, kHit2}) {
    const RobotModel model = load_urdf(path);
    const std::vector<double> start(model.joints.size(), path == kHit2 ? 0.1 : 0.0);
    EXPECT_EQ(stride::sim::level_soles(model, start), start) << path;
  }
}

}  // namespace
