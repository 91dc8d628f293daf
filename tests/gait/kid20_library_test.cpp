// stride-gait generate for kid20 (data/robots/kid20.urdf and its joint map): a library for its
// 20 joints and its name, the same as the shipped data/motions/kid20.yaml, whose feet, put
// through the URDF's own forward kinematics (its joint names, signs and offsets), stand where
// the gait's leg model puts them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "stride/gait/basic_motions.h"
#include "stride/gait/leg_kinematics.h"
#include "stride/host/joint_map.h"
#include "stride/host/motion_library.h"
#include "stride/host/robot_model_urdf.h"
#include "stride/host/urdf_reader.h"
#include "test_files.h"
#include "tool_run.h"

namespace stride::host {
namespace {

const std::string kRobots = std::string(STRIDE_SOURCE_DIR) + "/data/robots";

// The sole centre of the foot below URDF joint `ankle_roll`, in the root link's frame, with the
// gait's angles `q` turned into the URDF's by `map`: the URDF's kinematics, not the gait's.
Eigen::Vector3d urdf_sole(const UrdfRobot& urdf, const JointMap& map, const JointArray<float>& q,
                          const std::string& ankle_roll) {
  std::vector<double> angle(urdf.joints.size(), 0.0);
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    if (!has_joint(map.joints, j)) continue;
    const JointBinding& b = map.bindings[j];
    angle[static_cast<std::size_t>(urdf.find_joint(b.urdf_joint))] =
        b.sign * static_cast<double>(q[j]) + b.offset_rad;
  }
  std::vector<Eigen::Isometry3d> pose(urdf.links.size(), Eigen::Isometry3d::Identity());
  for (std::size_t l = 0; l < urdf.links.size(); ++l) {
    for (const int j : urdf.links[l].child_joints) {
      const UrdfJoint& joint = urdf.joints[static_cast<std::size_t>(j)];
      pose[static_cast<std::size_t>(joint.child_link)] =
          pose[l] * joint.origin *
          Eigen::AngleAxisd(angle[static_cast<std::size_t>(j)], joint.axis.normalized());
    }
  }
  const UrdfJoint& joint = urdf.joints[static_cast<std::size_t>(urdf.find_joint(ankle_roll))];
  const auto foot = static_cast<std::size_t>(joint.child_link);
  const UrdfShape& sole = urdf.links[foot].collisions.at(0);
  return pose[foot] * (sole.pose.translation() - Eigen::Vector3d(0.0, 0.0, 0.5 * sole.size.z()));
}

TEST(Kid20Library, GeneratedFromTheUrdfAndItsJointMap) {
  const std::string out = (std::filesystem::temp_directory_path() /
                           ("stride_kid20_" + std::to_string(::getpid()) + ".yaml"))
                              .string();
  const test::ToolRun run =
      test::run_command(std::string(STRIDE_GAIT_BIN) + " generate --robot " + kRobots +
                        "/kid20.urdf --step-time 0.45 --out " + out);
  ASSERT_EQ(run.status, 0) << run.err;
  const auto library = load_motion_library(out);
  std::filesystem::remove(out);
  const auto shipped =
      load_motion_library(std::string(STRIDE_SOURCE_DIR) + "/data/motions/kid20.yaml");
  EXPECT_STREQ(library->robot.data(), "kid20");
  EXPECT_EQ(joint_count(library->joints), 20u);
  EXPECT_FALSE(has_joint(library->joints, index(Joint::kWaistPitch)));
  EXPECT_EQ(shipped->joints, library->joints);
  ASSERT_EQ(library->count, gait::kNumBasicMotions);

  const gait::RobotModel model = load_robot_model_urdf(kRobots + "/kid20.urdf");
  // The URDF as written (parse_urdf applies no robot file) and its map, applied here by hand.
  const UrdfRobot raw =
      parse_urdf(stride::test::read_text_file(kRobots + "/kid20.urdf"), "kid20.urdf", kRobots);
  const JointMap map = load_joint_map(kRobots + "/kid20.robot.yaml");
  ASSERT_LT(raw.find_joint("r_knee"), 0);
  for (std::size_t i = 0; i < library->count; ++i) {
    const gait::Motion& motion = library->motions[i];
    const gait::Motion* current = gait::find_motion(*shipped, motion.name.data());
    ASSERT_NE(current, nullptr) << motion.name.data();
    ASSERT_EQ(current->keyframe_count, motion.keyframe_count) << motion.name.data();
    for (std::size_t k = 0; k < motion.keyframe_count; ++k) {
      const JointArray<float>& q = motion.keyframes[k].angle_rad;
      for (std::size_t j = 0; j < kNumJoints; ++j) {
        ASSERT_NEAR(current->keyframes[k].angle_rad[j], q[j], 1e-5f)
            << motion.name.data() << " keyframe " << k << " " << kJointNames[j]
            << ": data/motions/kid20.yaml is stale; run stride-gait generate (docs/robot.md)";
        if (!has_joint(model.joints, j)) {
          EXPECT_EQ(q[j], 0.0f) << kJointNames[j];
        }
      }
      for (const gait::Side side : {gait::Side::kRight, gait::Side::kLeft}) {
        gait::LegAngles leg{};
        for (std::size_t a = 0; a < leg.size(); ++a) leg[a] = q[gait::first_leg_joint(side) + a];
        const Eigen::Vector3f gait_sole = gait::leg_forward(model.leg, side, leg).sole_m;
        const std::size_t roll = gait::first_leg_joint(side) + 5;
        const Eigen::Vector3d urdf_at = urdf_sole(raw, map, q, map.bindings[roll].urdf_joint);
        ASSERT_LT((urdf_at.cast<float>() - gait_sole).norm(), 1e-5f)
            << motion.name.data() << " keyframe " << k << " side " << static_cast<int>(side)
            << ": URDF " << urdf_at.transpose() << ", gait " << gait_sole.transpose();
      }
    }
  }
  // forward walks: its last keyframe's feet stand side by side at the hips' spacing.
  const gait::Motion* forward = gait::find_motion(*library, "forward");
  ASSERT_NE(forward, nullptr);
  const JointArray<float>& last = forward->keyframes[forward->keyframe_count - 1].angle_rad;
  const Eigen::Vector3d right = urdf_sole(raw, map, last, "j_ankle2_r");
  const Eigen::Vector3d left = urdf_sole(raw, map, last, "j_ankle2_l");
  EXPECT_NEAR(left.y() - right.y(), 2.0 * model.leg.hip_y_m, 1e-4);
  EXPECT_NEAR(left.x() - right.x(), 0.0, 1e-4);
  EXPECT_GT(forward->displacement.dx_m, 0.3f);
}

}  // namespace
}  // namespace stride::host
