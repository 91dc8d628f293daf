// The URDF loader: masses and centres equal the URDF's, fixed joints merge, bad inertias and
// unrepresentable robots are refused with the link or joint named.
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
#include "stride/joints.h"

namespace {

using stride::sim::load_urdf;
using stride::sim::parse_urdf;
using stride::sim::RobotModel;

const std::string kHit2 = STRIDE_SOURCE_DIR "/data/robots/hit2.urdf";
const std::string kKid20 = STRIDE_TEST_DATA_DIR "/sim/kid20.urdf";

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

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
  const std::string xml = read(kHit2);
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
  EXPECT_NEAR(model.total_mass_kg(), text_mass(read(kKid20)), 1e-9);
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

}  // namespace
