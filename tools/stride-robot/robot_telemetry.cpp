#include "robot_telemetry.h"

#include <chrono>
#include <limits>

#include "stride/host/error.h"
#if STRIDE_ROBOT_WITH_LCM
#include "stride/host/marathon_telemetry.h"
#include "stride/host/telemetry.h"
#include "stride/imu_t.hpp"
#include "stride/servo_cmd_t.hpp"
#endif

namespace stride::robot {

#if STRIDE_ROBOT_WITH_LCM

struct RobotTelemetry::Impl {
  explicit Impl(const std::string& url) : lcm(url) {}
  host::Telemetry lcm;
};

bool RobotTelemetry::enabled() { return true; }

RobotTelemetry::RobotTelemetry(const std::string& url) : impl_(std::make_unique<Impl>(url)) {}

void RobotTelemetry::look(std::int64_t utime, std::int32_t frame,
                          const marathon::MarathonLoop& loop,
                          const marathon::MarathonLoopConfig& config,
                          const decision::PerceptionWork& work, const marathon::LoopTick& tick) {
  host::publish_look(impl_->lcm, utime, frame, loop, config, work, tick);
}

void RobotTelemetry::servo(const ServoSample& s, const hal::c3024::C3024Bus& bus) {
  servo_cmd_t cmd{};
  cmd.utime = s.utime;
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    cmd.target_rad[j] = s.target_rad[j];
    cmd.measured_rad[j] = s.measured != nullptr ? (*s.measured)[j].position_rad
                                                : std::numeric_limits<float>::quiet_NaN();
    cmd.responding[j] = s.measured != nullptr && (*s.measured)[j].responding;
  }
  cmd.move_time_ms = static_cast<std::int16_t>(s.move_time_ms);
  cmd.motion_code = s.motion_code;
  cmd.status = static_cast<std::int8_t>(s.status);
  if (bus.supports_targets()) {
    cmd.link = servo_cmd_t::LINK_STREAMING;
    host::fill_link_counters(bus.streaming().counters(), cmd);
  } else {
    cmd.link = servo_cmd_t::LINK_MOTION_CODE;
    const auto& c = bus.motion_code().counters();
    cmd.requests = static_cast<std::int32_t>(c.sent + c.failures);
    cmd.timeouts = static_cast<std::int32_t>(c.timeouts);
    cmd.retries = static_cast<std::int32_t>(c.retries);
    cmd.failures = static_cast<std::int32_t>(c.failures);
  }
  impl_->lcm.publish(host::kChannelServoCmd, cmd);
}

void RobotTelemetry::imu(std::int64_t utime, const hal::Tilt& tilt) {
  imu_t m{};
  m.utime = utime;
  m.roll_rad = tilt.roll_rad;
  m.pitch_rad = tilt.pitch_rad;
  impl_->lcm.publish(host::kChannelImu, m);
}

std::uint64_t RobotTelemetry::published() const { return impl_->lcm.published(); }
std::uint64_t RobotTelemetry::errors() const { return impl_->lcm.errors(); }

#else  // a build without LCM: the same calls, nothing published

struct RobotTelemetry::Impl {};

bool RobotTelemetry::enabled() { return false; }

RobotTelemetry::RobotTelemetry(const std::string& url) {
  if (!url.empty()) {
    throw host::Error("--lcm-url: this stride-robot was built without LCM (STRIDE_WITH_LCM=OFF)");
  }
}

void RobotTelemetry::look(std::int64_t, std::int32_t, const marathon::MarathonLoop&,
                          const marathon::MarathonLoopConfig&, const decision::PerceptionWork&,
                          const marathon::LoopTick&) {}
void RobotTelemetry::servo(const ServoSample&, const hal::c3024::C3024Bus&) {}
void RobotTelemetry::imu(std::int64_t, const hal::Tilt&) {}
std::uint64_t RobotTelemetry::published() const { return 0; }
std::uint64_t RobotTelemetry::errors() const { return 0; }

#endif

RobotTelemetry::~RobotTelemetry() = default;

std::int64_t RobotTelemetry::now_utime() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace stride::robot
