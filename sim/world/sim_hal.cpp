// HAL back-ends of the simulated robot (see sim_hal.h).
#include "sim_hal.h"

#include <cmath>
#include <cstring>
#include <string>

namespace stride::sim {

std::array<int, kNumJoints> map_joints(const RobotModel& model) {
  std::array<int, kNumJoints> map{};
  for (std::size_t i = 0; i < kNumJoints; ++i) map[i] = model.find_joint(kJointNames[i]);
  return map;
}

SimServoBus::SimServoBus(Simulation& sim) : sim_(&sim), map_(map_joints(sim.model())) {}

Status SimServoBus::set_targets(const JointArray<float>& target_rad, std::uint16_t move_time_ms) {
  for (const float t : target_rad) {
    if (!std::isfinite(t)) return Status::kInvalidArgument;
  }
  if (faults_ != nullptr) {
    // A one-way stream: a command lost on the link is not known to the sender.
    JointArray<float> arrived = target_rad;
    std::uint16_t arrived_ms = move_time_ms;
    if (faults_->servo_command(arrived, arrived_ms)) apply(arrived, arrived_ms);
    return Status::kOk;
  }
  apply(target_rad, move_time_ms);
  return Status::kOk;
}

void SimServoBus::apply(const JointArray<float>& target_rad, std::uint16_t move_time_ms) {
  std::vector<double> q(sim_->joint_count());
  for (std::size_t j = 0; j < q.size(); ++j) q[j] = sim_->joint_setpoint(j);
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    if (map_[i] >= 0) q[static_cast<std::size_t>(map_[i])] = static_cast<double>(target_rad[i]);
  }
  sim_->command(q, move_time_ms / 1000.0);
}

Status SimServoBus::read_status(JointArray<hal::ServoStatus>& status) {
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    hal::ServoStatus s;
    if (map_[i] >= 0) {
      const auto j = static_cast<std::size_t>(map_[i]);
      s.responding = true;
      s.torque_on = torque_on_;
      s.position_rad = static_cast<float>(sim_->joint_angle(j));
      s.torque_nm = static_cast<float>(sim_->joint_torque(j));
    }
    status[i] = s;
  }
  return Status::kOk;
}

Status SimServoBus::set_torque(bool on) {
  torque_on_ = on;
  sim_->set_torque(on);
  return Status::kOk;
}

Status SimTiltSensor::read(hal::Tilt& tilt) {
  const TiltReading r = sim_->tilt();
  tilt.roll_rad = static_cast<float>(r.roll_rad);
  tilt.pitch_rad = static_cast<float>(r.pitch_rad);
  if (faults_ != nullptr) faults_->tilt_reading(tilt);
  return Status::kOk;
}

std::uint64_t SimClock::now_us() const {
  return static_cast<std::uint64_t>(std::llround(sim_->time_s() * 1e6));
}

vision::CameraPose camera_pose(const Simulation& sim, int camera_frame) {
  const Eigen::Isometry3d link = sim.frame_pose(camera_frame);
  Eigen::Matrix3d optical_to_body;
  optical_to_body << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  vision::CameraPose pose;
  pose.position_m = link.translation().cast<float>();
  pose.optical_to_ground = (link.linear() * optical_to_body).cast<float>();
  return pose;
}

SimCamera::SimCamera(const Simulation& sim, const FloorRenderer& renderer,
                     const vision::CameraIntrinsics& intrinsics)
    : sim_(&sim),
      renderer_(&renderer),
      intrinsics_(intrinsics),
      frame_(sim.model().find_frame("camera_link")) {}

Status SimCamera::grab(hal::FrameBuffer& frame) {
  const auto w = static_cast<std::size_t>(intrinsics_.width_px);
  const auto h = static_cast<std::size_t>(intrinsics_.height_px);
  const std::size_t bytes = hal::row_bytes(hal::PixelFormat::kRgb24, w) * h;
  if (frame.data == nullptr || frame.capacity_bytes < bytes) return Status::kCapacityExceeded;
  if (frame_ < 0) return Status::kNotSupported;
  vision::CameraPose pose = camera_pose(*sim_, frame_);
  double exposure_s = sim_->time_s();
  if (faults_ != nullptr && !faults_->camera_exposure(pose, exposure_s)) return Status::kTimeout;
  renderer_->render(intrinsics_, pose, image_, count_++);
  std::memcpy(frame.data, image_.data, bytes);
  frame.width = static_cast<std::uint16_t>(w);
  frame.height = static_cast<std::uint16_t>(h);
  frame.format = hal::PixelFormat::kRgb24;
  frame.timestamp_us = static_cast<std::uint64_t>(std::llround(exposure_s * 1e6));
  if (faults_ != nullptr) faults_->camera_frame(frame);
  return Status::kOk;
}

}  // namespace stride::sim
