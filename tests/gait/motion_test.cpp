// Invariants of the motion struct and the library container (stride/gait/motion.h).
#include "stride/gait/motion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "core_errors.h"

namespace stride::gait {
namespace {

class MotionTest : public test::CoreTest {};

Motion make_motion(const char* name, int frames, float step_s) {
  Motion motion;
  EXPECT_EQ(set_name(motion.name, name), Status::kOk);
  for (int k = 0; k < frames; ++k) {
    Keyframe frame;
    frame.time_s = static_cast<float>(k) * step_s;
    frame.angle_rad[index(Joint::kNeckPitch)] = 0.7f;
    EXPECT_EQ(add_keyframe(motion, frame), Status::kOk);
  }
  motion.duration_s = static_cast<float>(frames - 1) * step_s;
  return motion;
}

TEST_F(MotionTest, NamesAreBoundedAndCompared) {
  Name name{};
  EXPECT_EQ(set_name(name, "forward"), Status::kOk);
  EXPECT_TRUE(name_equals(name, "forward"));
  EXPECT_FALSE(name_equals(name, "forwards"));
  EXPECT_FALSE(name_equals(name, "forwar"));
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(set_name(name, ""), Status::kInvalidArgument);
  expect_core_error(Status::kCapacityExceeded);
  EXPECT_EQ(set_name(name, "a_name_that_is_much_longer_than_31_chars"), Status::kCapacityExceeded);
  EXPECT_TRUE(name_equals(name, "forward")) << "a failed set_name leaves the name untouched";
  const char exact[] = "0123456789012345678901234567890";  // 31 characters
  EXPECT_EQ(set_name(name, exact), Status::kOk);
  EXPECT_TRUE(name_equals(name, exact));
}

TEST_F(MotionTest, KeyframesMustAdvanceInTime) {
  Motion motion = make_motion("m", 3, 0.1f);
  Keyframe late;
  late.time_s = 0.2f;  // equal to the last one
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(add_keyframe(motion, late), Status::kInvalidArgument);
  late.time_s = std::numeric_limits<float>::quiet_NaN();
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(add_keyframe(motion, late), Status::kInvalidArgument);
  EXPECT_EQ(motion.keyframe_count, 3u);
}

TEST_F(MotionTest, KeyframeCapacityIsAnError) {
  auto motion = std::make_unique<Motion>();
  Keyframe frame;
  for (std::size_t k = 0; k < config::kMaxKeyframes; ++k) {
    frame.time_s = static_cast<float>(k) * 0.01f;
    ASSERT_EQ(add_keyframe(*motion, frame), Status::kOk);
  }
  frame.time_s = 100.0f;
  expect_core_error(Status::kCapacityExceeded);
  EXPECT_EQ(add_keyframe(*motion, frame), Status::kCapacityExceeded);
  EXPECT_EQ(motion->keyframe_count, config::kMaxKeyframes);
}

TEST_F(MotionTest, ValidateChecksTimesAndValues) {
  Motion motion = make_motion("m", 4, 0.1f);
  EXPECT_EQ(validate(motion), Status::kOk);
  Motion longer = motion;
  longer.duration_s = 0.5f;  // last keyframe at 0.3 s
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(validate(longer), Status::kInvalidArgument);
  Motion late_start = motion;
  late_start.keyframes[0].time_s = 0.05f;
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(validate(late_start), Status::kInvalidArgument);
  Motion nan_angle = motion;
  nan_angle.keyframes[2].angle_rad[3] = std::numeric_limits<float>::infinity();
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(validate(nan_angle), Status::kInvalidArgument);
  Motion bad_energy = motion;
  bad_energy.has_energy = true;
  bad_energy.energy = std::numeric_limits<float>::quiet_NaN();
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(validate(bad_energy), Status::kInvalidArgument);
  bad_energy.has_energy = false;  // an unmeasured energy is not looked at
  EXPECT_EQ(validate(bad_energy), Status::kOk);
  Motion unnamed = motion;
  unnamed.name = {};
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(validate(unnamed), Status::kInvalidArgument);
}

TEST_F(MotionTest, LibraryRejectsDuplicatesAndOverflow) {
  auto library = std::make_unique<MotionLibrary>();
  const Motion base = make_motion("m", 3, 0.2f);
  for (std::size_t i = 0; i < config::kMaxMotions; ++i) {
    Motion motion = base;
    char name[8] = {'m', static_cast<char>('a' + i), '\0'};
    ASSERT_EQ(set_name(motion.name, name), Status::kOk);
    ASSERT_EQ(add_motion(*library, motion), Status::kOk);
  }
  Motion again = base;
  ASSERT_EQ(set_name(again.name, "ma"), Status::kOk);
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(add_motion(*library, again), Status::kInvalidArgument);
  ASSERT_EQ(set_name(again.name, "zz"), Status::kOk);
  expect_core_error(Status::kCapacityExceeded);
  EXPECT_EQ(add_motion(*library, again), Status::kCapacityExceeded);
  EXPECT_EQ(library->count, config::kMaxMotions);
  std::size_t index = 99;
  EXPECT_EQ(find_motion_index(*library, "mc", index), Status::kOk);
  EXPECT_EQ(index, 2u);
  expect_core_error(Status::kOutOfRange);
  EXPECT_EQ(find_motion_index(*library, "zz", index), Status::kOutOfRange);
  EXPECT_EQ(index, 2u);
  ASSERT_NE(find_motion(*library, "md"), nullptr);
  EXPECT_TRUE(name_equals(find_motion(*library, "md")->name, "md"));
  EXPECT_EQ(find_motion(*library, "nope"), nullptr);
}

}  // namespace
}  // namespace stride::gait
