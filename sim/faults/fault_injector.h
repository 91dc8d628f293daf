// Seeded fault injection into the simulated marathon loop (stride-sim marathon --faults SPEC,
// faults/fault_spec.h): the HAL's simulated devices pass what they receive or measure through
// the injector, which drops, delays or corrupts camera frames, sends servo commands over a
// faulty C3024 link (faults/servo_line.h), makes the tilt sensor noisy or stuck, and pushes the
// trunk. Every fault is counted, in summary.json and on host::kChannelFaults (stride.fault_t).
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <utility>
#include <vector>

#include "faults/fault_spec.h"
#include "faults/servo_line.h"
#include "stride/host/telemetry.h"
#include "world/sim_hal.h"
#include "world/simulation.h"

namespace stride::sim {

/// What the injector did, cumulative.
struct FaultCounters {
  std::uint64_t frames = 0, frames_dropped = 0, frames_late = 0, frames_corrupted = 0,
                frames_truncated = 0;  // of the corrupted: the tail cut off
  ServoLineCounters servo{};
  std::uint64_t tilt_reads = 0, tilt_stuck_reads = 0, tilt_noisy_reads = 0;
  std::uint64_t pushes = 0;
};

class FaultInjector : public DeviceFaults {
 public:
  /// Faults of `spec` drawn from `seed`, into the devices of `sim` from now on (walk time 0).
  /// `camera_frame_index`: the URDF frame of the camera (late frames' earlier poses).
  FaultInjector(const FaultSpec& spec, std::uint64_t seed, Simulation& sim, int camera_frame_index);

  /// Hooks the injector into the devices (each stays hooked while the injector lives).
  void attach(SimServoBus& servos, SimTiltSensor& tilt, SimCamera& camera);
  /// Publishes the counters on host::kChannelFaults every control period (null: not).
  void publish_to(host::Telemetry* telemetry) { telemetry_ = telemetry; }

  bool servo_command(JointArray<float>& target_rad, std::uint16_t& move_time_ms) override;
  bool camera_exposure(vision::CameraPose& pose, double& time_s) override;
  void camera_frame(hal::FrameBuffer& frame) override;
  void tilt_reading(hal::Tilt& tilt) override;

  FaultCounters counters() const;
  /// The counters as summary.json's "faults" object.
  nlohmann::ordered_json summary() const;

 private:
  double walk_time_s() const { return sim_.time_s() - t0_s_; }
  void update_push();
  void publish();

  FaultSpec spec_;
  Simulation& sim_;
  int camera_frame_index_;
  double t0_s_;
  std::unique_ptr<ServoLine> servo_line_;
  std::mt19937_64 frame_drop_rng_, frame_late_rng_, frame_corrupt_rng_, garbage_rng_, tilt_rng_;
  // Camera poses of the last control periods (time, pose), for late frames.
  std::deque<std::pair<double, vision::CameraPose>> poses_;
  // Tilt readings latched by each stuck window (unset until its first read inside it).
  std::vector<std::optional<hal::Tilt>> stuck_reading_;
  std::vector<bool> push_started_;
  std::vector<Eigen::Vector3d> push_force_n_;  // each push's force, fixed at its start
  Eigen::Vector3d push_now_n_ = Eigen::Vector3d::Zero();
  bool corrupt_next_ = false;  // the frame being grabbed is to be corrupted
  FaultCounters counters_{};
  host::Telemetry* telemetry_ = nullptr;
};

/// The injector for `spec` hooked into the devices, or null when the spec asks for nothing (the
/// devices untouched).
std::unique_ptr<FaultInjector> attach_faults(const FaultSpec& spec, std::uint64_t seed,
                                             Simulation& sim, int camera_frame_index,
                                             SimServoBus& servos, SimTiltSensor& tilt,
                                             SimCamera& camera, host::Telemetry& telemetry);

}  // namespace stride::sim
