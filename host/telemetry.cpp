#include "stride/host/telemetry.h"

#include <chrono>
#include <optional>

#include "stride/host/error.h"

namespace stride::host {

namespace {

// The log file a "file://PATH?mode=w" URL writes (other URLs, other modes: none).
std::optional<std::string> log_to_write(const std::string& url) {
  const std::string scheme = "file://";
  if (url.compare(0, scheme.size(), scheme) != 0) return std::nullopt;
  const std::size_t query = url.find('?');
  const std::string path = url.substr(scheme.size(), query - scheme.size());
  if (path.empty() || query == std::string::npos) return std::nullopt;
  const std::string options = "&" + url.substr(query + 1) + "&";
  if (options.find("&mode=w&") == std::string::npos) return std::nullopt;
  return path;
}

}  // namespace

Telemetry::Telemetry(const std::string& url, EventStamp stamp) {
  const std::optional<std::string> log_path =
      stamp == EventStamp::kCaller ? log_to_write(url) : std::nullopt;
  if (log_path) {
    log_ = std::make_unique<lcm::LogFile>(*log_path, "w");
    if (!log_->good()) throw Error("telemetry: cannot write the log '" + *log_path + "'");
    return;
  }
  StderrSilenced quiet;  // while LCM starts: its complaint about a bad URL is ours to say
  lcm_.emplace(url);
  quiet.restore();
  if (!lcm_->good()) {
    throw Error("telemetry: LCM cannot start with URL '" +
                (url.empty() ? std::string("(LCM_DEFAULT_URL or default)") : url) + "'");
  }
}

Telemetry::~Telemetry() = default;

bool Telemetry::publish_raw(const char* channel, const void* data, std::size_t size) {
  int refused = 0;
  if (log_) {
    lcm::LogEvent event;
    event.eventnum = static_cast<std::int64_t>(published_);  // every event so far is logged
    event.timestamp = event_utime_;
    event.channel = channel;
    event.datalen = static_cast<std::int32_t>(size);
    event.data = const_cast<void*>(data);  // LogFile::writeEvent only reads it
    refused = log_->writeEvent(&event);
  } else {
    refused = lcm_->publish(channel, data, static_cast<unsigned int>(size));
  }
  if (refused != 0) {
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
