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

/// Faults between the simulated devices and the loop (stride-sim marathon --faults, sim/faults):
/// a device given a hook passes what it receives or measures through it.
class DeviceFaults {
 public:
  virtual ~DeviceFaults() = default;
  /// A servo command on its way to the servos, once per control period. False: it does not
  /// reach them (they hold the previous targets); true: the arguments hold what arrived.
  virtual bool servo_command(JointArray<float>& target_rad, std::uint16_t& move_time_ms) = 0;
  /// Before a frame is rendered at `pose`, exposed at `time_s`: false loses the frame; the
  /// hook may move both to an earlier exposure.
  virtual bool camera_exposure(vision::CameraPose& pose, double& time_s) = 0;
  /// A rendered frame before the loop reads it (its bytes may be changed).
  virtual void camera_frame(hal::FrameBuffer& frame) = 0;
  /// A tilt reading before the loop gets it.
  virtual void tilt_reading(hal::Tilt& tilt) = 0;
};

class SimServoBus : public hal::ServoBus {
 public:
  explicit SimServoBus(Simulation& sim);
  Status set_targets(const JointArray<float>& target_rad, std::uint16_t move_time_ms) override;
  Status read_status(JointArray<hal::ServoStatus>& status) override;
  Status set_torque(bool on) override;
  /// Commands pass through `faults` (null: none) before they reach the servos.
  void set_faults(DeviceFaults* faults) { faults_ = faults; }

 private:
  void apply(const JointArray<float>& target_rad, std::uint16_t move_time_ms);

  Simulation* sim_;
  std::array<int, kNumJoints> map_;
  bool torque_on_ = true;
  DeviceFaults* faults_ = nullptr;
};

class SimTiltSensor : public hal::TiltSensor {
 public:
  explicit SimTiltSensor(const Simulation& sim) : sim_(&sim) {}
  Status read(hal::Tilt& tilt) override;
  /// Readings pass through `faults` (null: none).
  void set_faults(DeviceFaults* faults) { faults_ = faults; }

 private:
  const Simulation* sim_;
  DeviceFaults* faults_ = nullptr;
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
  /// Frames pass through `faults` (null: none).
  void set_faults(DeviceFaults* faults) { faults_ = faults; }

 private:
  const Simulation* sim_;
  const FloorRenderer* renderer_;
  vision::CameraIntrinsics intrinsics_;
  int frame_ = -1;
  std::uint64_t count_ = 0;
  cv::Mat image_;
  DeviceFaults* faults_ = nullptr;
};

}  // namespace stride::sim
