// The basic motions' footsteps and the library built from them: each left-hand motion is the
// exact mirror (y -> -y) of its right-hand twin, joint by joint, so a motion that walks on one
// side and falls on the other points at the simulator or the robot, not at the generator.
#include "stride/gait/basic_motions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core_errors.h"
#include "sole_oracle.h"

namespace stride::gait {
namespace {

class BasicMotionsTest : public test::CoreTest {};

constexpr RobotModel kModel = hit2_fixture();
constexpr SoleSize kSole = sole_size(kModel.leg);

// The joint a joint mirrors to (left <-> right) and the sign its angle takes: rotations about
// x (roll) and z (yaw) flip under y -> -y, rotations about y (pitch, knee, elbow) do not.
struct MirroredJoint {
  Joint joint;
  float sign;
};

MirroredJoint mirror_of(Joint joint) {
  switch (joint) {
    case Joint::kRightHipYaw: return {Joint::kLeftHipYaw, -1.0f};
    case Joint::kRightHipRoll: return {Joint::kLeftHipRoll, -1.0f};
    case Joint::kRightHipPitch: return {Joint::kLeftHipPitch, 1.0f};
    case Joint::kRightKnee: return {Joint::kLeftKnee, 1.0f};
    case Joint::kRightAnklePitch: return {Joint::kLeftAnklePitch, 1.0f};
    case Joint::kRightAnkleRoll: return {Joint::kLeftAnkleRoll, -1.0f};
    case Joint::kLeftHipYaw: return {Joint::kRightHipYaw, -1.0f};
    case Joint::kLeftHipRoll: return {Joint::kRightHipRoll, -1.0f};
    case Joint::kLeftHipPitch: return {Joint::kRightHipPitch, 1.0f};
    case Joint::kLeftKnee: return {Joint::kRightKnee, 1.0f};
    case Joint::kLeftAnklePitch: return {Joint::kRightAnklePitch, 1.0f};
    case Joint::kLeftAnkleRoll: return {Joint::kRightAnkleRoll, -1.0f};
    case Joint::kRightShoulderPitch: return {Joint::kLeftShoulderPitch, 1.0f};
    case Joint::kRightShoulderRoll: return {Joint::kLeftShoulderRoll, -1.0f};
    case Joint::kRightUpperArmYaw: return {Joint::kLeftUpperArmYaw, -1.0f};
    case Joint::kRightElbow: return {Joint::kLeftElbow, 1.0f};
    case Joint::kLeftShoulderPitch: return {Joint::kRightShoulderPitch, 1.0f};
    case Joint::kLeftShoulderRoll: return {Joint::kRightShoulderRoll, -1.0f};
    case Joint::kLeftUpperArmYaw: return {Joint::kRightUpperArmYaw, -1.0f};
    case Joint::kLeftElbow: return {Joint::kRightElbow, 1.0f};
    case Joint::kWaistYaw: return {Joint::kWaistYaw, -1.0f};
    case Joint::kWaistPitch: return {Joint::kWaistPitch, 1.0f};
    case Joint::kNeckYaw: return {Joint::kNeckYaw, -1.0f};
    case Joint::kNeckPitch: return {Joint::kNeckPitch, 1.0f};
  }
  return {joint, 1.0f};
}

class MirroredLibrary : public BasicMotionsTest {
 protected:
  // Built once for the suite: the whole library takes seconds under qemu-arm.
  static void SetUpTestSuite() {
    GaitParams gait;
    PreviewGains gains;
    ASSERT_EQ(compute_preview_gains(gait.control_period_s, com_height_m(kModel, gait),
                                    gait.zmp_weight, gait.jerk_weight, 100, gains),
              Status::kOk);
    auto scratch = std::make_unique<LibraryScratch>();
    library_ = std::make_unique<MotionLibrary>();
    std::array<MotionReport, kNumBasicMotions> reports{};
    std::size_t failed = 0;
    ASSERT_EQ(build_motion_library(kModel, gait, LibraryParams{}, gains, *scratch, *library_,
                                   reports, failed),
              Status::kOk);
  }
  static void TearDownTestSuite() { library_.reset(); }

  void SetUp() override {
    BasicMotionsTest::SetUp();
    ASSERT_NE(library_, nullptr);
    ASSERT_EQ(library_->count, kNumBasicMotions);
  }

  // Asserts that `a`, mirrored, is `b`: the same keyframe times, every joint angle mirrored.
  static void expect_mirror(const char* a, const char* b) {
    const Motion* left = find_motion(*library_, a);
    const Motion* right = find_motion(*library_, b);
    ASSERT_NE(left, nullptr) << a;
    ASSERT_NE(right, nullptr) << b;
    ASSERT_EQ(left->keyframe_count, right->keyframe_count) << a;
    EXPECT_FLOAT_EQ(left->duration_s, right->duration_s) << a;
    EXPECT_NEAR(left->displacement.dx_m, right->displacement.dx_m, 1e-6f) << a;
    EXPECT_NEAR(left->displacement.dy_m, -right->displacement.dy_m, 1e-6f) << a;
    EXPECT_NEAR(left->displacement.dtheta_rad, -right->displacement.dtheta_rad, 1e-6f) << a;
    float worst = 0.0f;
    for (std::size_t k = 0; k < left->keyframe_count; ++k) {
      ASSERT_EQ(left->keyframes[k].time_s, right->keyframes[k].time_s) << a << " " << k;
      for (std::size_t j = 0; j < kNumJoints; ++j) {
        const MirroredJoint m = mirror_of(static_cast<Joint>(j));
        const float mirrored = m.sign * left->keyframes[k].angle_rad[index(m.joint)];
        const float error = std::fabs(mirrored - right->keyframes[k].angle_rad[j]);
        if (error > worst) worst = error;
        ASSERT_LE(error, 1e-5f) << a << " keyframe " << k << " " << kJointNames[j];
      }
    }
    EXPECT_LE(worst, 1e-5f) << a;
  }

  static std::unique_ptr<MotionLibrary> library_;
};

std::unique_ptr<MotionLibrary> MirroredLibrary::library_;

TEST_F(MirroredLibrary, CurveLeftIsTheMirrorOfCurveRight) {
  expect_mirror("curve_left", "curve_right");
}

TEST_F(MirroredLibrary, LongCurveLeftIsTheMirrorOfLongCurveRight) {
  expect_mirror("curve_left_long", "curve_right_long");
}

TEST_F(MirroredLibrary, VeerLeftIsTheMirrorOfVeerRight) {
  expect_mirror("veer_left_long", "veer_right_long");
}

TEST_F(MirroredLibrary, TurnLeftIsTheMirrorOfTurnRight) {
  expect_mirror("turn_left", "turn_right");
}

TEST_F(MirroredLibrary, LeftIsTheMirrorOfRight) { expect_mirror("left", "right"); }

TEST_F(MirroredLibrary, TheMirrorTestSeesAnAsymmetry) {
  // The oracle is not blind: forward starts with the left foot, so it is not its own mirror.
  const Motion* forward = find_motion(*library_, "forward");
  ASSERT_NE(forward, nullptr);
  float worst = 0.0f;
  for (std::size_t k = 0; k < forward->keyframe_count; ++k) {
    for (std::size_t j = 0; j < kNumJoints; ++j) {
      const MirroredJoint m = mirror_of(static_cast<Joint>(j));
      worst = std::fmax(worst, std::fabs(m.sign * forward->keyframes[k].angle_rad[index(m.joint)] -
                                         forward->keyframes[k].angle_rad[j]));
    }
  }
  EXPECT_GT(worst, 0.05f);
}

TEST_F(BasicMotionsTest, MirroredMotionsSwingOppositeFeetFirstWithMirroredSteps) {
  const LibraryParams library;
  const GaitParams gait;
  const BasicMotion pairs[5][2] = {{BasicMotion::kCurveLeft, BasicMotion::kCurveRight},
                                   {BasicMotion::kCurveLeftLong, BasicMotion::kCurveRightLong},
                                   {BasicMotion::kVeerLeftLong, BasicMotion::kVeerRightLong},
                                   {BasicMotion::kTurnLeft, BasicMotion::kTurnRight},
                                   {BasicMotion::kLeft, BasicMotion::kRight}};
  for (const auto& pair : pairs) {
    Side first_a = Side::kRight, first_b = Side::kRight;
    std::array<StepCommand, kMaxFootsteps> a{}, b{};
    std::size_t count_a = 0, count_b = 0;
    ASSERT_EQ(basic_motion_steps(pair[0], library, gait, kSole, first_a, a, count_a), Status::kOk);
    ASSERT_EQ(basic_motion_steps(pair[1], library, gait, kSole, first_b, b, count_b), Status::kOk);
    EXPECT_EQ(first_a, Side::kLeft);
    EXPECT_EQ(first_b, Side::kRight);
    ASSERT_EQ(count_a, count_b);
    for (std::size_t i = 0; i < count_a; ++i) {
      // s_y is a magnitude towards the swing foot's side, so it stays; the turn flips.
      EXPECT_EQ(a[i].s_x_m, b[i].s_x_m) << i;
      EXPECT_EQ(a[i].s_y_m, b[i].s_y_m) << i;
      EXPECT_EQ(a[i].turn_rad, -b[i].turn_rad) << i;
    }
  }
}

// A veer is forward_long's strides on the wide arc: each stride turns by step / veer radius
// (all but the closing one), so it takes out a few degrees where a curve takes tens.
TEST_F(BasicMotionsTest, AVeerTurnsItsStridesByTheVeerRadius) {
  LibraryParams library;
  library.veer_radius_m = 4.0f;
  const GaitParams gait;
  Side first = Side::kRight;
  std::array<StepCommand, kMaxFootsteps> veer{}, straight{};
  std::size_t veer_n = 0, straight_n = 0;
  ASSERT_EQ(
      basic_motion_steps(BasicMotion::kVeerLeftLong, library, gait, kSole, first, veer, veer_n),
      Status::kOk);
  ASSERT_EQ(basic_motion_steps(BasicMotion::kForwardLong, library, gait, kSole, first, straight,
                               straight_n),
            Status::kOk);
  ASSERT_EQ(veer_n, library.long_steps);
  ASSERT_EQ(straight_n, veer_n);
  float turned = 0.0f;
  for (std::size_t i = 0; i < veer_n; ++i) {
    EXPECT_EQ(veer[i].s_x_m, straight[i].s_x_m) << i;
    turned += veer[i].turn_rad;
  }
  EXPECT_NEAR(turned, static_cast<float>(library.long_steps - 1) * library.step_length_m / 4.0f,
              1e-5f);
  library.veer_radius_m = 0.0f;
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(
      basic_motion_steps(BasicMotion::kVeerRightLong, library, gait, kSole, first, veer, veer_n),
      Status::kInvalidArgument);
}

// The footprints `steps` place from the standing feet, unclipped, and the least clearance of
// the soles by the oracle over every swing (129 points each) and at the footholds.
struct Walked {
  FootstepList footholds;
  double least_swing_m = 1e9;
  double least_foothold_m = 1e9;
  float max_distance_m = 0.0f;
};

Walked walk_from(const StartFeet& start, const std::array<StepCommand, kMaxFootsteps>& steps,
                 std::size_t count) {
  Footstep stance = start.stance, from = start.swing;
  Walked walked;
  for (std::size_t i = 0; i < count; ++i) {
    const Footstep to = place_footstep(stance, steps[i]);
    walked.footholds.steps[i] = to;
    walked.least_swing_m = std::fmin(
        walked.least_swing_m, sole_oracle::oracle_swing_clearance(from, to, stance, kSole, 129));
    walked.least_foothold_m =
        std::fmin(walked.least_foothold_m, sole_oracle::oracle_clearance(to, stance, kSole));
    walked.max_distance_m = std::fmax(walked.max_distance_m, foot_distance_m(to, stance));
    from = stance;
    stance = to;
  }
  walked.footholds.count = count;
  return walked;
}

Walked walk(const GaitParams& gait, Side first, const std::array<StepCommand, kMaxFootsteps>& steps,
            std::size_t count) {
  return walk_from(standing_feet(gait, first), steps, count);
}

TEST_F(BasicMotionsTest, EveryMotionKeepsTheSolesApartAlongEverySwing) {
  const LibraryParams library;
  const GaitParams gait;
  for (std::size_t i = 0; i < kNumBasicMotions; ++i) {
    const auto motion = static_cast<BasicMotion>(i);
    Side first = Side::kRight;
    std::array<StepCommand, kMaxFootsteps> steps{};
    std::size_t count = 0;
    ASSERT_EQ(basic_motion_steps(motion, library, basic_motion_gait(motion, library, gait), kSole,
                                 first, steps, count),
              Status::kOk);
    const Walked walked = walk(gait, first, steps, count);
    const float clearance = gait.foot_distance.clearance_m;
    EXPECT_GE(walked.least_foothold_m, clearance - 1e-5) << kBasicMotionNames[i];
    // Between the generator's 65 points a swing may dip a little below them.
    EXPECT_GE(walked.least_swing_m, clearance - 3e-4) << kBasicMotionNames[i];
    EXPECT_LE(walked.max_distance_m, gait.foot_distance.max_m) << kBasicMotionNames[i];
  }
}

// The walking turns, from the handover's feet: the soles clear along every swing, the turn is
// turn_rad, the strides are short and the last step hands over (straight, a stride ahead).
TEST_F(BasicMotionsTest, WalkingTurnsClearTheSolesTurnTheTurnAndHandOver) {
  const LibraryParams library;
  const GaitParams gait;
  const StartFeet start = walking_feet(gait, library.step_length_m);
  for (BasicMotion motion : {BasicMotion::kTurnLeftWalk, BasicMotion::kTurnRightWalk}) {
    const float sign = motion == BasicMotion::kTurnLeftWalk ? 1.0f : -1.0f;
    Side first = Side::kRight;
    std::array<StepCommand, kMaxFootsteps> steps{};
    std::size_t count = 0;
    ASSERT_EQ(chained_motion_steps(motion, library, gait, kSole, first, steps, count), Status::kOk);
    EXPECT_EQ(first, Side::kLeft);
    ASSERT_EQ(count, 4u);
    const Walked walked = walk_from(start, steps, count);
    EXPECT_GE(walked.least_foothold_m, gait.foot_distance.clearance_m - 1e-5)
        << basic_motion_name(motion);
    EXPECT_GE(walked.least_swing_m, gait.foot_distance.clearance_m - 3e-4)
        << basic_motion_name(motion);
    EXPECT_LE(walked.max_distance_m, gait.foot_distance.max_m);
    const Footstep& before = walked.footholds.steps[2];
    const Footstep& last = walked.footholds.steps[3];
    EXPECT_NEAR(before.yaw_rad, sign * library.turn_rad, 1e-6f);
    EXPECT_NEAR(last.yaw_rad, sign * library.turn_rad, 1e-6f);
    EXPECT_EQ(steps[3].s_x_m, library.step_length_m);
    EXPECT_EQ(steps[3].s_y_m, gait.foot_separation_m);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(steps[i].s_x_m, library.turn_walk_step_m);
  }
  // The standing library has no walking turn.
  Side first = Side::kLeft;
  std::array<StepCommand, kMaxFootsteps> steps{};
  std::size_t count = 0;
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(
      basic_motion_steps(BasicMotion::kTurnLeftWalk, library, gait, kSole, first, steps, count),
      Status::kInvalidArgument);
}

TEST_F(BasicMotionsTest, TurnsStepOutTurnInPlaceAndCloseTheStance) {
  LibraryParams library;
  const GaitParams gait;
  const float w = gait.foot_separation_m;
  float opening_m[2] = {};
  const float turns_rad[2] = {library.turn_rad, 0.5f * library.turn_rad};
  for (int k = 0; k < 2; ++k) {
    library.turn_rad = turns_rad[k];
    for (BasicMotion motion : {BasicMotion::kTurnLeft, BasicMotion::kTurnRight}) {
      const float sign = motion == BasicMotion::kTurnLeft ? 1.0f : -1.0f;
      Side first = Side::kRight;
      std::array<StepCommand, kMaxFootsteps> steps{};
      std::size_t count = 0;
      ASSERT_EQ(basic_motion_steps(motion, library, gait, kSole, first, steps, count), Status::kOk);
      ASSERT_EQ(count, 3u);
      opening_m[k] = steps[1].s_y_m - w;
      EXPECT_EQ(steps[2].s_y_m, w) << "the last step closes the stance";
      const Walked walked = walk(gait, first, steps, count);
      EXPECT_GE(walked.least_swing_m, gait.foot_distance.clearance_m - 3e-4);
      // Ends turned in place: the feet's midpoint back at the start, both feet at the heading.
      const Footstep& a = walked.footholds.steps[1];
      const Footstep& b = walked.footholds.steps[2];
      EXPECT_NEAR(0.5f * (a.x_m + b.x_m), 0.0f, 1e-6f);
      EXPECT_NEAR(0.5f * (a.y_m + b.y_m), 0.0f, 1e-6f);
      EXPECT_NEAR(a.yaw_rad, sign * turns_rad[k], 1e-6f);
      EXPECT_NEAR(b.yaw_rad, sign * turns_rad[k], 1e-6f);
      EXPECT_NEAR(foot_distance_m(a, b), w, 1e-6f);
    }
  }
  // The least opening that clears: a turn of half the angle swings the heel in about half as
  // far, and every opening is positive (no turn of the soles clears at the standing gap).
  EXPECT_GT(opening_m[1], 0.0f);
  EXPECT_GT(opening_m[0], 1.5f * opening_m[1]);
  EXPECT_LT(opening_m[0], 0.03f);
}

// The oracle of the tests above is not blind: the two-step turn about the feet's midpoint (the
// leading foot turns, the other follows) lands the turned heel on the stance foot.
TEST_F(BasicMotionsTest, TheTwoStepTurnInPlaceFailsTheClearance) {
  const GaitParams gait;
  const LibraryParams library;
  const float w = gait.foot_separation_m, turn = library.turn_rad;
  std::array<StepCommand, kMaxFootsteps> steps{};
  steps[0] = {-0.5f * w * std::sin(turn), 0.5f * w * (1.0f + std::cos(turn)), turn};
  steps[1] = {0.0f, w, 0.0f};
  const Walked walked = walk(gait, Side::kLeft, steps, 2);
  EXPECT_LT(walked.least_foothold_m, -0.005) << "about 7 mm onto the stance heel";
  EXPECT_LT(walked.least_swing_m, gait.foot_distance.clearance_m - 0.01);
}

TEST_F(BasicMotionsTest, TwoStepMotionsTakeTheirOwnDoubleSupportAndZmpShift) {
  LibraryParams library;
  library.step_double_support_ratio = 0.3f;
  library.step_zmp_outward_m = 0.002f;
  GaitParams gait;
  gait.double_support_ratio = 0.1f;
  gait.zmp_outward_m = 0.004f;
  for (BasicMotion m : {BasicMotion::kLeft, BasicMotion::kRight, BasicMotion::kTurnLeft,
                        BasicMotion::kTurnRight, BasicMotion::kStepForward}) {
    const GaitParams p = basic_motion_gait(m, library, gait);
    EXPECT_EQ(p.double_support_ratio, 0.3f);
    EXPECT_EQ(p.zmp_outward_m, 0.002f);
    EXPECT_EQ(p.step_time_s, gait.step_time_s);
  }
  for (BasicMotion m :
       {BasicMotion::kForward, BasicMotion::kBackward, BasicMotion::kCurveLeft,
        BasicMotion::kCurveRight, BasicMotion::kForwardLong, BasicMotion::kCurveLeftLong,
        BasicMotion::kCurveRightLong, BasicMotion::kVeerLeftLong, BasicMotion::kVeerRightLong}) {
    const GaitParams p = basic_motion_gait(m, library, gait);
    EXPECT_EQ(p.double_support_ratio, 0.1f);
    EXPECT_EQ(p.zmp_outward_m, 0.004f);
  }
}

}  // namespace
}  // namespace stride::gait
