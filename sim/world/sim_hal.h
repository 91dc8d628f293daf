// The simulated robot behind the core's HAL interfaces (include/stride/hal/*.h): the servo bus
// (ODE joint motors through the C3024 command latch), the tilt sensor, the head camera (the
// floor renderer at the camera_link's pose) and simulated time.
#pragma once

#include <array>

#include "render/render.h"
#include "stride/hal/camera.h"
#include "stride/hal/clock.h"
#include "stride/hal/servo_bus.h"
#include "stride/hal/tilt_sensor.h"
#include "world/simulation.h"

namespace stride::sim {

/// Model joint index of each stride::Joint (by kJointNames); -1 where the URDF lacks it.
std::array<int, kNumJoints> map_joints(const RobotModel& model);

class SimServoBus : public hal::ServoBus {
 public:
  explicit SimServoBus(Simulation& sim);
  Status set_targets(const JointArray<float>& target_rad, std::uint16_t move_time_ms) override;
  Status read_status(JointArray<hal::ServoStatus>& status) override;
  Status set_torque(bool on) override;

 private:
  Simulation* sim_;
  std::array<int, kNumJoints> map_;
  bool torque_on_ = true;
};

class SimTiltSensor : public hal::TiltSensor {
 public:
  explicit SimTiltSensor(const Simulation& sim) : sim_(&sim) {}
  Status read(hal::Tilt& tilt) override;

 private:
  const Simulation* sim_;
};

class SimClock : public hal::Clock {
 public:
  explicit SimClock(const Simulation& sim) : sim_(&sim) {}
  std::uint64_t now_us() const override;

 private:
  const Simulation* sim_;
};

/// Pose of the camera's optical frame for the current state of `sim` (camera_link: x along
/// the optical axis, y left, z up).
vision::CameraPose camera_pose(const Simulation& sim, int camera_frame);

class SimCamera : public hal::Camera {
 public:
  /// Renders `renderer`'s scene at the pose of the URDF's camera_link.
  SimCamera(const Simulation& sim, const FloorRenderer& renderer,
            const vision::CameraIntrinsics& intrinsics);
  Status grab(hal::FrameBuffer& frame) override;
  const cv::Mat& last_image() const { return image_; }

 private:
  const Simulation* sim_;
  const FloorRenderer* renderer_;
  vision::CameraIntrinsics intrinsics_;
  int frame_ = -1;
  std::uint64_t count_ = 0;
  cv::Mat image_;
};

}  // namespace stride::sim
