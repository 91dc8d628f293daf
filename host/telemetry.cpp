#include "stride/host/telemetry.h"

#include <chrono>

#include "stride/host/error.h"

namespace stride::host {

Telemetry::Telemetry(const std::string& url) : lcm_(url) {
  quiet_.restore();
  if (!lcm_.good()) {
    throw Error("telemetry: LCM cannot start with URL '" +
                (url.empty() ? std::string("(LCM_DEFAULT_URL or default)") : url) + "'");
  }
}

bool Telemetry::publish_raw(const char* channel, const void* data, std::size_t size) {
  if (lcm_.publish(channel, data, static_cast<unsigned int>(size)) != 0) {
    ++errors_;
    return false;
  }
  ++published_;
  return true;
}

std::int64_t Telemetry::now_utime() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

void fill_link_counters(const hal::c3024::LinkCounters& counters, servo_cmd_t& message) {
  message.requests = static_cast<std::int32_t>(counters.requests);
  message.timeouts = static_cast<std::int32_t>(counters.timeouts);
  message.retries = static_cast<std::int32_t>(counters.retries);
  message.failures = static_cast<std::int32_t>(counters.failures);
  message.crc_errors = static_cast<std::int32_t>(counters.crc_errors);
  message.resyncs = static_cast<std::int32_t>(counters.resyncs);
}

}  // namespace stride::host
