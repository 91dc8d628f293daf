// The IIO gyro back-end against a fake sysfs tree in a temporary directory: counts scaled (and
// offset) to rad/s, a new sample read on each read(), and one clear status for every way the
// device can be missing or broken.
#include "stride/hal/linux/iio_gyro.h"

#include <errno.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core_errors.h"

namespace stride::hal {
namespace {

// The scale inv_mpu6050 gives at +-250 deg/s: 1/131 deg/s per count, in rad/s.
constexpr const char* kMpu6050Scale = "0.000133090\n";
constexpr float kMpu6050ScaleRadS = 0.000133090f;

class IioGyroTest : public stride::test::CoreTest {
 protected:
  void SetUp() override {
    CoreTest::SetUp();
    char dir[] = "/tmp/stride-iio-XXXXXX";
    ASSERT_NE(mkdtemp(dir), nullptr);
    root_ = dir;
    device_ = root_ + "/iio:device0";
    std::filesystem::create_directory(device_);
  }
  void TearDown() override {
    std::filesystem::remove_all(root_);
    CoreTest::TearDown();
  }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(device_ + "/" + name) << text;
  }

  std::string root_, device_;
};

TEST_F(IioGyroTest, ReadsCountsTimesScale) {
  write("in_anglvel_z_raw", "131\n");
  write("in_anglvel_scale", kMpu6050Scale);
  IioGyro gyro;
  ASSERT_EQ(gyro.open(device_.c_str()), Status::kOk);
  EXPECT_TRUE(gyro.is_open());
  EXPECT_FLOAT_EQ(gyro.scale_rad_s(), kMpu6050ScaleRadS);
  YawRate rate;
  ASSERT_EQ(gyro.read(rate), Status::kOk);
  EXPECT_NEAR(rate.rate_rad_s, 131.0f * kMpu6050ScaleRadS, 1e-7f);  // 1 deg/s
  // Each read is a new sample of the same open file.
  write("in_anglvel_z_raw", "-262\n");
  ASSERT_EQ(gyro.read(rate), Status::kOk);
  EXPECT_NEAR(rate.rate_rad_s, -262.0f * kMpu6050ScaleRadS, 1e-7f);
}

TEST_F(IioGyroTest, PerAxisScaleAndOffset) {
  write("in_anglvel_z_raw", "100");
  write("in_anglvel_z_scale", "0.001");
  write("in_anglvel_z_offset", "-20\n");
  IioGyro gyro;
  ASSERT_EQ(gyro.open(device_.c_str()), Status::kOk);
  YawRate rate;
  ASSERT_EQ(gyro.read(rate), Status::kOk);
  EXPECT_NEAR(rate.rate_rad_s, 0.08f, 1e-6f);
}

TEST_F(IioGyroTest, AbsentDeviceIsNotSupported) {
  IioGyro gyro;
  expect_core_error(Status::kNotSupported);
  EXPECT_EQ(gyro.open((root_ + "/iio:device7").c_str()), Status::kNotSupported);
  EXPECT_EQ(gyro.last_errno(), ENOENT);
  EXPECT_FALSE(gyro.is_open());
}

TEST_F(IioGyroTest, DeviceWithoutGyroChannelIsNotSupported) {
  write("in_accel_z_raw", "100\n");  // an accelerometer
  IioGyro gyro;
  expect_core_error(Status::kNotSupported);
  EXPECT_EQ(gyro.open(device_.c_str()), Status::kNotSupported);
  EXPECT_FALSE(gyro.is_open());
}

TEST_F(IioGyroTest, MissingScaleIsNotSupported) {
  write("in_anglvel_z_raw", "1\n");
  IioGyro gyro;
  expect_core_error(Status::kNotSupported);
  EXPECT_EQ(gyro.open(device_.c_str()), Status::kNotSupported);
  EXPECT_FALSE(gyro.is_open());
}

TEST_F(IioGyroTest, MalformedScaleIsCorrupt) {
  write("in_anglvel_z_raw", "1\n");
  for (const char* bad : {"fast\n", "0\n", "-0.001\n", "0.001 0.002\n", "nan\n"}) {
    write("in_anglvel_scale", bad);
    IioGyro gyro;
    expect_core_error(Status::kCorrupt);
    EXPECT_EQ(gyro.open(device_.c_str()), Status::kCorrupt) << bad;
    EXPECT_FALSE(gyro.is_open());
  }
}

TEST_F(IioGyroTest, MalformedSampleIsCorruptAndLeavesTheRate) {
  write("in_anglvel_z_raw", "12x\n");
  write("in_anglvel_scale", kMpu6050Scale);
  IioGyro gyro;
  ASSERT_EQ(gyro.open(device_.c_str()), Status::kOk);
  YawRate rate;
  rate.rate_rad_s = 0.5f;
  expect_core_error(Status::kCorrupt);
  EXPECT_EQ(gyro.read(rate), Status::kCorrupt);
  EXPECT_EQ(rate.rate_rad_s, 0.5f);
}

TEST_F(IioGyroTest, ClosedGyroIsAnIoError) {
  IioGyro gyro;
  YawRate rate;
  expect_core_error(Status::kIoError);
  EXPECT_EQ(gyro.read(rate), Status::kIoError);
}

TEST_F(IioGyroTest, OverlongPathIsInvalid) {
  const std::string long_dir(300, 'd');
  IioGyro gyro;
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(gyro.open(long_dir.c_str()), Status::kInvalidArgument);
}

}  // namespace
}  // namespace stride::hal
