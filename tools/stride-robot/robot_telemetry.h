// stride-robot's telemetry (docs/formats.md channels): each look of the marathon loop
// (STRIDE_VISION, STRIDE_DECISION, STRIDE_PLAN through host::publish_look, the code the
// simulator publishes with), each tick's servo command (STRIDE_SERVO_CMD) and the tilt
// (STRIDE_IMU). A build without LCM (cmake -DSTRIDE_WITH_LCM=OFF, docs/robot.md) compiles this
// to nothing: the robot still runs, it only stays silent.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "stride/hal/c3024/c3024_bus.h"
#include "stride/hal/servo_bus.h"
#include "stride/hal/tilt_sensor.h"
#include "stride/joints.h"
#include "stride/marathon/marathon_loop.h"

namespace stride::robot {

/// One tick's servo command, for STRIDE_SERVO_CMD.
struct ServoSample {
  std::int64_t utime = 0;
  JointArray<float> target_rad{};
  std::uint16_t move_time_ms = 0;
  std::int16_t motion_code = -1;  // motion-code link: the code sent this tick, -1 none
  Status status = Status::kOk;    // of the send
  /// Read-back positions, when read this tick (else NaN in the message).
  const JointArray<hal::ServoStatus>* measured = nullptr;
};

class RobotTelemetry {
 public:
  /// The build publishes LCM telemetry (STRIDE_WITH_LCM).
  static bool enabled();

  /// Opens LCM at `url` ("" = $LCM_DEFAULT_URL, else LCM's default). Throws Error naming
  /// the URL when LCM cannot start, and (build without LCM) when a URL is given at all.
  explicit RobotTelemetry(const std::string& url);
  ~RobotTelemetry();
  RobotTelemetry(const RobotTelemetry&) = delete;
  RobotTelemetry& operator=(const RobotTelemetry&) = delete;

  /// One look of the loop (tick.looked), as frame number `frame`.
  void look(std::int64_t utime, std::int32_t frame, const marathon::MarathonLoop& loop,
            const marathon::MarathonLoopConfig& config, const decision::PerceptionWork& work,
            const marathon::LoopTick& tick);
  /// One tick's servo command with the link's counters.
  void servo(const ServoSample& sample, const hal::c3024::C3024Bus& bus);
  /// A tilt reading.
  void imu(std::int64_t utime, const hal::Tilt& tilt);

  std::uint64_t published() const;
  std::uint64_t errors() const;

  /// Microseconds since the Unix epoch (LCM's utime convention).
  static std::int64_t now_utime();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace stride::robot
