// LCM telemetry for the robot binary and the simulator (docs/telemetry.md): the channels of
// docs/formats.md, and a publisher that encodes each message into one fixed buffer and publishes
// the raw bytes (LCM::publish<T> allocates a buffer per call; this does not).
#pragma once

#include <lcm/lcm-cpp.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "stride/hal/c3024/streaming_link.h"
#include "stride/host/file_io.h"
#include "stride/servo_cmd_t.hpp"

namespace stride::host {

/// Channels (docs/formats.md, LCM channels). STRIDE_TRUTH is published by the simulator only.
inline constexpr const char* kChannelVision = "STRIDE_VISION";       // stride::vision_t
inline constexpr const char* kChannelDecision = "STRIDE_DECISION";   // stride::decision_t
inline constexpr const char* kChannelPlan = "STRIDE_PLAN";           // stride::plan_t
inline constexpr const char* kChannelServoCmd = "STRIDE_SERVO_CMD";  // stride::servo_cmd_t
inline constexpr const char* kChannelImu = "STRIDE_IMU";             // stride::imu_t
inline constexpr const char* kChannelTruth = "STRIDE_TRUTH";         // stride::truth_t
inline constexpr const char* kChannelHeading = "STRIDE_HEADING";     // stride::heading_t
inline constexpr const char* kChannelFaults = "STRIDE_FAULTS";       // stride::fault_t

/// Who stamps a log's events: LCM with the wall clock when it writes them (the robot), or the
/// caller through set_event_utime() (the simulator, so that a log replays in simulated time).
enum class EventStamp { kWallClock, kCaller };

class Telemetry {
 public:
  /// Largest encoded message (vision_t, the biggest type, needs well under 1 KiB).
  static constexpr std::size_t kBufferBytes = 4096;

  /// Opens LCM at `url` ("" = $LCM_DEFAULT_URL, else LCM's multicast default), e.g. "memq://",
  /// "file:///tmp/run.lcm?mode=w", "udpm://239.255.76.67:7667?ttl=1". With EventStamp::kCaller
  /// a "file://PATH?mode=w" URL is written as an LCM log directly, each event stamped with the
  /// caller's time; other URLs reach live subscribers, which stamp on receipt. Throws Error
  /// naming the URL when LCM or the log cannot start.
  explicit Telemetry(const std::string& url = "", EventStamp stamp = EventStamp::kWallClock);
  ~Telemetry();

  /// The time that stamps the log's next events (EventStamp::kCaller), in microseconds.
  void set_event_utime(std::int64_t utime) { event_utime_ = utime; }

  /// Encodes `message` into the fixed buffer and publishes the bytes on `channel`. Returns false
  /// (and counts an error) if it does not fit or LCM refuses; telemetry never stops the robot.
  template <typename Message>
  bool publish(const char* channel, const Message& message) {
    const int size = message.getEncodedSize();
    if (size <= 0 || static_cast<std::size_t>(size) > buffer_.size() ||
        message.encode(buffer_.data(), 0, size) != size) {
      ++errors_;
      return false;
    }
    return publish_raw(channel, buffer_.data(), static_cast<std::size_t>(size));
  }

  /// Publishes already-encoded bytes.
  bool publish_raw(const char* channel, const void* data, std::size_t size);

  /// The LCM instance (to subscribe, or handleTimeout in tests); none when writing a log.
  lcm::LCM* lcm() { return lcm_ ? &*lcm_ : nullptr; }

  std::uint64_t published() const { return published_; }
  std::uint64_t errors() const { return errors_; }

  /// Microseconds since the Unix epoch (LCM's utime convention on the robot).
  static std::int64_t now_utime();

 private:
  std::optional<lcm::LCM> lcm_;
  std::unique_ptr<lcm::LogFile> log_;
  std::int64_t event_utime_ = 0;
  alignas(8) std::array<std::uint8_t, kBufferBytes> buffer_{};
  std::uint64_t published_ = 0;
  std::uint64_t errors_ = 0;
};

/// Copies a C3024 streaming link's counters into a servo command message.
void fill_link_counters(const hal::c3024::LinkCounters& counters, servo_cmd_t& message);

}  // namespace stride::host
