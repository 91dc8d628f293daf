// The V4L2 back-end's clean errors: there is no webcam here, so the missing-device path, a device
// that is not a camera, and grabbing from a closed camera.
#include "stride/hal/linux/v4l2_camera.h"

#include <errno.h>
#include <gtest/gtest.h>

#include "core_errors.h"

namespace stride::hal {
namespace {

class V4l2CameraTest : public stride::test::CoreTest {};

TEST_F(V4l2CameraTest, MissingCameraIsAnIoError) {
  V4l2Camera camera;
  expect_core_error(Status::kIoError);
  EXPECT_EQ(camera.open("/dev/stride-no-such-video", 640, 480), Status::kIoError);
  EXPECT_EQ(camera.last_errno(), ENOENT);
  EXPECT_STREQ(camera.last_error(), "V4l2Camera::open: cannot open device");
  EXPECT_FALSE(camera.is_open());
}

TEST_F(V4l2CameraTest, NonCameraDeviceIsNotSupported) {
  V4l2Camera camera;
  expect_core_error(Status::kNotSupported);
  EXPECT_EQ(camera.open("/dev/null", 640, 480), Status::kNotSupported);
  EXPECT_FALSE(camera.is_open());
}

TEST_F(V4l2CameraTest, GrabOnClosedCameraIsAnIoErrorAndLeavesTheFrame) {
  V4l2Camera camera;
  std::uint8_t pixels[16] = {};
  FrameBuffer frame;
  frame.data = pixels;
  frame.capacity_bytes = sizeof pixels;
  frame.width = 3;
  expect_core_error(Status::kIoError);
  EXPECT_EQ(camera.grab(frame), Status::kIoError);
  EXPECT_EQ(frame.width, 3);
}

}  // namespace
}  // namespace stride::hal
