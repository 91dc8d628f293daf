// The URDF reader against docs/method.md §10's numbers, and its one-line errors.
#include "stride/host/robot_model_urdf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "stride/host/error.h"
#include "test_files.h"

namespace stride::host {
namespace {

const std::string kUrdf = std::string(STRIDE_SOURCE_DIR) + "/data/robots/hit2.urdf";

std::string error_of(const std::string& xml) {
  try {
    parse_robot_model_urdf(xml, "r.urdf");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RobotModelUrdf, Hit2MatchesTheSpec) {
  const gait::RobotModel model = load_robot_model_urdf(kUrdf);
  const gait::LegGeometry& leg = model.leg;
  EXPECT_NEAR(leg.hip_x_m, 0.0f, 1e-6f);
  EXPECT_NEAR(leg.hip_y_m, 0.037f, 1e-6f);
  EXPECT_NEAR(leg.hip_z_m, -0.035f, 1e-6f);
  EXPECT_NEAR(leg.thigh_length_m, 0.100f, 1e-6f);
  EXPECT_NEAR(leg.shank_length_m, 0.100f, 1e-6f);
  EXPECT_NEAR(leg.ankle_to_sole_m, 0.030f, 1e-6f);
  EXPECT_NEAR(leg.foot_length_m, 0.100f, 1e-6f);
  EXPECT_NEAR(leg.foot_width_m, 0.064f, 1e-6f);
  EXPECT_NEAR(model.mass_kg, 3.53f, 0.01f);
  // The centre of mass sits near the pelvis, on the midline.
  EXPECT_NEAR(model.com_y_m, 0.0f, 1e-4f);
  EXPECT_LT(std::fabs(model.com_x_m), 0.02f);
  EXPECT_LT(std::fabs(model.com_z_m), 0.05f);
  // Limits agree with the fixture of docs/method.md §10.
  const gait::RobotModel fixture = gait::hit2_fixture();
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    EXPECT_NEAR(model.lower_rad[j], fixture.lower_rad[j], 1e-6f) << kJointNames[j];
    EXPECT_NEAR(model.upper_rad[j], fixture.upper_rad[j], 1e-6f) << kJointNames[j];
    EXPECT_NEAR(model.max_velocity_rad_s[j], gait::kHsr5990VelocityRadS, 1e-4f);
    EXPECT_NEAR(model.max_effort_nm[j], gait::kHsr5990EffortNm, 1e-4f);
  }
}

TEST(RobotModelUrdf, BadFilesGiveOneLine) {
  EXPECT_THROW(load_robot_model_urdf("/nonexistent/x.urdf"), Error);
  EXPECT_EQ(error_of("not xml at all"), "r.urdf: not a valid URDF (urdfdom could not parse it)");
  const std::string good = stride::test::read_text_file(kUrdf);
  ASSERT_EQ(error_of(good), "(no error)");
  std::string renamed = good;
  const std::string knee = "<joint name=\"l_knee\"";
  ASSERT_NE(renamed.find(knee), std::string::npos);
  renamed.replace(renamed.find(knee), knee.size(), "<joint name=\"l_knee2\"");
  EXPECT_EQ(error_of(renamed), "r.urdf: joint 'l_knee': missing");
  std::string axis = good;
  const std::size_t at = axis.find("<axis", axis.find("<joint name=\"r_hip_roll\""));
  axis.replace(at, std::string("<axis xyz=\"1 0 0\"/>").size(), "<axis xyz=\"0 1 0\"/>");
  EXPECT_EQ(error_of(axis), "r.urdf: joint 'r_hip_roll': axis differs from the HIT-2's");
  // The gait reads through host::read_urdf, so a non-physical inertia is refused here too.
  std::string inertia = good;
  const std::string torso = "ixx=\"0.00146329\"";
  ASSERT_NE(inertia.find(torso), std::string::npos);
  inertia.replace(inertia.find(torso), torso.size(), "ixx=\"-0.00146329\"");
  EXPECT_EQ(error_of(inertia).rfind("r.urdf: link 'torso': inertia is not positive definite", 0),
            0u)
      << error_of(inertia);
}

}  // namespace
}  // namespace stride::host
