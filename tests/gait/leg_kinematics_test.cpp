// Leg IK against FK over a grid of reachable foot poses; unreachable and out-of-limit poses.
#include "stride/gait/leg_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core_errors.h"

namespace stride::gait {
namespace {

class LegKinematicsTest : public test::CoreTest {};

constexpr RobotModel kModel = hit2_fixture();

TEST_F(LegKinematicsTest, ZeroPoseSoleIsBelowTheHip) {
  // Independent oracle: docs/method.md §10 says the sole is 0.265 m below the pelvis origin.
  const FootPose pose = leg_forward(kModel.leg, Side::kLeft, LegAngles{});
  EXPECT_NEAR(pose.sole_m.x(), 0.0f, 1e-7f);
  EXPECT_NEAR(pose.sole_m.y(), 0.037f, 1e-7f);
  EXPECT_NEAR(pose.sole_m.z(), -0.265f, 1e-7f);
}

TEST_F(LegKinematicsTest, SignsFollowTheSpec) {
  // Positive hip pitch swings the leg backward; a crouch -a, 2a, -a keeps the foot flat.
  LegAngles q{};
  q[2] = 0.3f;
  EXPECT_LT(leg_forward(kModel.leg, Side::kRight, q).sole_m.x(), -0.05f);
  const float a = 0.4f;
  const LegAngles crouch = {0.0f, 0.0f, -a, 2.0f * a, -a, 0.0f};
  const FootPose pose = leg_forward(kModel.leg, Side::kRight, crouch);
  EXPECT_NEAR(pose.sole_m.x(), 0.0f, 1e-6f);
  EXPECT_NEAR(pose.sole_m.z(), -0.035f - 0.2f * std::cos(a) - 0.03f, 1e-6f);
  EXPECT_TRUE(pose.rotation.isApprox(Eigen::Matrix3f::Identity(), 1e-6f));
  LegAngles back{};
  ASSERT_EQ(leg_inverse(kModel, Side::kRight, pose, back), Status::kOk);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_NEAR(back[i], crouch[i], 1e-4f) << i;
}

TEST_F(LegKinematicsTest, ForwardOfInverseIsIdentityOverAGrid) {
  int solved = 0;
  float worst_m = 0.0f, worst_rot = 0.0f;
  for (Side side : {Side::kRight, Side::kLeft}) {
    const float y0 = side == Side::kLeft ? 0.037f : -0.037f;
    for (int ix = -2; ix <= 2; ++ix) {
      for (int iy = -2; iy <= 2; ++iy) {
        for (int iz = 0; iz <= 2; ++iz) {
          for (int iyaw = -2; iyaw <= 2; ++iyaw) {
            for (int iroll = -1; iroll <= 1; ++iroll) {
              FootPose target;
              target.sole_m = Eigen::Vector3f(0.02f * static_cast<float>(ix),
                                              y0 + 0.015f * static_cast<float>(iy),
                                              -0.245f + 0.02f * static_cast<float>(iz));
              target.rotation =
                  rotation_ypr(0.2f * static_cast<float>(iyaw), 0.1f * static_cast<float>(iroll),
                               0.1f * static_cast<float>(iroll));
              LegAngles q{};
              ASSERT_EQ(leg_inverse(kModel, side, target, q), Status::kOk)
                  << target.sole_m.transpose();
              const FootPose got = leg_forward(kModel.leg, side, q);
              worst_m = std::fmax(worst_m, (got.sole_m - target.sole_m).norm());
              worst_rot =
                  std::fmax(worst_rot, (got.rotation - target.rotation).cwiseAbs().maxCoeff());
              ++solved;
            }
          }
        }
      }
    }
  }
  EXPECT_EQ(solved, 2 * 5 * 5 * 3 * 5 * 3);
  EXPECT_LT(worst_m, 1e-6f);
  EXPECT_LT(worst_rot, 1e-5f);
}

TEST_F(LegKinematicsTest, UnreachableAndOutOfLimitAreReportedNotClamped) {
  LegAngles q = {9.0f, 9.0f, 9.0f, 9.0f, 9.0f, 9.0f};
  const LegAngles untouched = q;
  FootPose far;
  far.sole_m = Eigen::Vector3f(0.0f, -0.037f, -0.30f);  // 3.5 cm beyond full reach
  EXPECT_EQ(leg_inverse(kModel, Side::kRight, far, q), Status::kUnreachable);
  FootPose above;
  above.sole_m = Eigen::Vector3f(0.0f, -0.037f, 0.05f);
  EXPECT_EQ(leg_inverse(kModel, Side::kRight, above, q), Status::kUnreachable);
  FootPose twisted;
  twisted.sole_m = Eigen::Vector3f(0.0f, -0.037f, -0.24f);
  twisted.rotation = rotation_ypr(1.2f, 0.0f, 0.0f);  // hip yaw limit is 1.0 rad
  EXPECT_EQ(leg_inverse(kModel, Side::kRight, twisted, q), Status::kOutOfRange);
  FootPose tipped;
  tipped.sole_m = Eigen::Vector3f(0.0f, -0.037f, -0.24f);
  tipped.rotation = rotation_ypr(0.0f, 0.0f, 1.0f);  // ankle roll limit is 0.8 rad
  EXPECT_EQ(leg_inverse(kModel, Side::kRight, tipped, q), Status::kOutOfRange);
  EXPECT_EQ(q, untouched);
}

}  // namespace
}  // namespace stride::gait
