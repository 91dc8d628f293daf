#include "log_reader.h"

#include <cstdio>
#include <functional>
#include <map>

#include "stride/decision_t.hpp"
#include "stride/host/error.h"
#include "stride/host/file_io.h"
#include "stride/host/telemetry.h"
#include "stride/imu_t.hpp"
#include "stride/plan_t.hpp"
#include "stride/servo_cmd_t.hpp"
#include "stride/truth_t.hpp"
#include "stride/vision_t.hpp"

namespace stride::log {
namespace {

using Columns = std::vector<std::string>;

Columns indexed(const std::string& base, int count) {
  Columns names;
  for (int n = 0; n < count; ++n) names.push_back(base + "_" + std::to_string(n));
  return names;
}

Columns operator+(Columns a, const Columns& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

template <typename T>
bool decode(const Event& event, T& message) {
  const int size = static_cast<int>(event.data.size());
  return message.decode(event.data.data(), 0, size) == size;
}

struct TypeColumns {
  Columns names;
  std::function<bool(const Event&, Row&)> fill;
};

// STRIDE_VISION's columns, in its message's field order.
TypeColumns vision_columns() {
  return {
      {"utime", "frame_number", "process_time_ms", "line_found", "line_offset_m", "line_angle_rad",
       "curve_angle_rad", "finish_seen", "line_curvature_per_m", "line_runs_out_of_view",
       "line_end_m", "marker_direction", "marker_distance_m", "blob_count", "blob_used"},
      [](const Event& e, Row& r) {
        vision_t m{};
        if (!decode(e, m)) return false;
        r.values = {double(m.utime),        double(m.frame_number),
                    m.process_time_ms,      double(m.line_found),
                    m.line_offset_m,        m.line_angle_rad,
                    m.curve_angle_rad,      double(m.finish_seen),
                    m.line_curvature_per_m, double(m.line_runs_out_of_view),
                    m.line_end_m,           double(m.marker_direction),
                    m.marker_distance_m,    double(m.blob_count),
                    double(m.blob_used)};
        return true;
      }};
}

// STRIDE_DECISION's columns, in its message's field order.
TypeColumns decision_columns() {
  return {{"utime", "cycle", "action", "mode", "line_offset_m", "curve_angle_rad",
           "correction_threshold_m", "warning", "off_track", "finished", "line_lost"},
          [](const Event& e, Row& r) {
            decision_t m{};
            if (!decode(e, m)) return false;
            r.values = {double(m.utime),          double(m.cycle),    double(m.action),
                        double(m.mode),           m.line_offset_m,    m.curve_angle_rad,
                        m.correction_threshold_m, double(m.warning),  double(m.off_track),
                        double(m.finished),       double(m.line_lost)};
            return true;
          }};
}

// STRIDE_PLAN's columns, in its message's field order.
TypeColumns plan_columns() {
  return {Columns{"utime", "cycle", "planner", "goal_x_m", "goal_y_m", "goal_theta_rad", "length"} +
              indexed("motion_id", 8) + indexed("motion_energy", 8) +
              Columns{"total_energy", "reaches_goal", "end_x_m", "end_y_m", "end_theta_rad",
                      "plan_time_ms"},
          [](const Event& e, Row& r) {
            plan_t m{};
            if (!decode(e, m)) return false;
            r.values = {double(m.utime), double(m.cycle),  double(m.planner), m.goal_x_m,
                        m.goal_y_m,      m.goal_theta_rad, double(m.length)};
            for (int n = 0; n < 8; ++n) r.values.push_back(m.motion_id[n]);
            for (int n = 0; n < 8; ++n) r.values.push_back(m.motion_energy[n]);
            r.values.insert(r.values.end(), {m.total_energy, double(m.reaches_goal), m.end_x_m,
                                             m.end_y_m, m.end_theta_rad, m.plan_time_ms});
            return true;
          }};
}

// STRIDE_SERVO_CMD's columns, in its message's field order.
TypeColumns servo_cmd_columns() {
  return {Columns{"utime", "move_time_ms", "motion_code", "link", "status", "requests", "timeouts",
                  "retries", "failures", "crc_errors", "resyncs"} +
              indexed("target_rad", 24) + indexed("measured_rad", 24) + indexed("responding", 24),
          [](const Event& e, Row& r) {
            servo_cmd_t m{};
            if (!decode(e, m)) return false;
            r.values = {double(m.utime),      double(m.move_time_ms), double(m.motion_code),
                        double(m.link),       double(m.status),       double(m.requests),
                        double(m.timeouts),   double(m.retries),      double(m.failures),
                        double(m.crc_errors), double(m.resyncs)};
            for (float v : m.target_rad) r.values.push_back(v);
            for (float v : m.measured_rad) r.values.push_back(v);
            for (bool v : m.responding) r.values.push_back(v ? 1 : 0);
            return true;
          }};
}

// STRIDE_IMU's columns, in its message's field order.
TypeColumns imu_columns() {
  return {{"utime", "roll_rad", "pitch_rad"}, [](const Event& e, Row& r) {
            imu_t m{};
            if (!decode(e, m)) return false;
            r.values = {double(m.utime), m.roll_rad, m.pitch_rad};
            return true;
          }};
}

// STRIDE_TRUTH's columns, in its message's field order.
TypeColumns truth_columns() {
  return {{"utime", "x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad", "line_distance_m",
           "distance_along_m", "off_track", "fallen"},
          [](const Event& e, Row& r) {
            truth_t m{};
            if (!decode(e, m)) return false;
            r.values = {double(m.utime),
                        m.x_m,
                        m.y_m,
                        m.z_m,
                        m.roll_rad,
                        m.pitch_rad,
                        m.yaw_rad,
                        m.line_distance_m,
                        m.distance_along_m,
                        double(m.off_track),
                        double(m.fallen)};
            return true;
          }};
}

const std::map<std::string, TypeColumns>& table() {
  static const std::map<std::string, TypeColumns> kTable = {
      {host::kChannelVision, vision_columns()}, {host::kChannelDecision, decision_columns()},
      {host::kChannelPlan, plan_columns()},     {host::kChannelServoCmd, servo_cmd_columns()},
      {host::kChannelImu, imu_columns()},       {host::kChannelTruth, truth_columns()},
  };
  return kTable;
}

}  // namespace

namespace {

constexpr std::uint32_t kSyncWord = 0xEDA1DA01;
constexpr std::size_t kHeaderBytes = 4 + 8 + 8 + 4 + 4;  // sync, number, time, lengths
// LCM's own reader refuses channel names this long (lcm/eventlog.c).
constexpr std::uint32_t kMaxChannelBytes = 1000;

std::uint64_t big_endian(const std::string& data, std::size_t at, std::size_t bytes) {
  std::uint64_t value = 0;
  for (std::size_t k = 0; k < bytes; ++k) {
    value = (value << 8) | static_cast<unsigned char>(data[at + k]);
  }
  return value;
}

// Reads the event at `at` into `event` and the offset after it into `next`; false, with `why`,
// when the bytes there are no whole event.
bool read_event(const std::string& data, std::size_t at, Event& event, std::size_t& next,
                std::string& why) {
  const std::size_t left = data.size() - at;
  if (left < kHeaderBytes) {
    why = "truncated event header (" + std::to_string(left) + " of " +
          std::to_string(kHeaderBytes) + " bytes)";
    return false;
  }
  if (big_endian(data, at, 4) != kSyncWord) {
    why = "no 0xEDA1DA01 sync word";
    return false;
  }
  event.event_number = static_cast<std::int64_t>(big_endian(data, at + 4, 8));
  event.timestamp_us = static_cast<std::int64_t>(big_endian(data, at + 12, 8));
  const std::uint64_t channel_bytes = big_endian(data, at + 20, 4);
  const std::uint64_t data_bytes = big_endian(data, at + 24, 4);
  if (channel_bytes == 0 || channel_bytes > kMaxChannelBytes) {
    why = "channel name of " + std::to_string(channel_bytes) + " bytes";
    return false;
  }
  if (channel_bytes + data_bytes > left - kHeaderBytes) {
    why = "truncated event (" + std::to_string(channel_bytes + data_bytes) +
          " bytes of channel and data announced, " + std::to_string(left - kHeaderBytes) + " left)";
    return false;
  }
  const std::size_t body = at + kHeaderBytes;
  event.channel = data.substr(body, channel_bytes);
  event.data.assign(data.begin() + static_cast<std::ptrdiff_t>(body + channel_bytes),
                    data.begin() + static_cast<std::ptrdiff_t>(body + channel_bytes + data_bytes));
  next = body + channel_bytes + data_bytes;
  return true;
}

}  // namespace

Log parse_log(const std::string& data, const std::string& where) {
  if (data.size() < 4 || big_endian(data, 0, 4) != kSyncWord) {
    throw host::Error(where + ": not an LCM event log (no 0xEDA1DA01 sync word at the start)");
  }
  Log log;
  log.bytes = data.size();
  std::size_t at = 0;
  while (at < data.size()) {
    Event event;
    std::size_t next = at;
    if (!read_event(data, at, event, next, log.broken)) break;
    if (!log.events.empty() && event.timestamp_us < log.events.back().timestamp_us) {
      if (log.backwards == 0) log.first_backwards_event = event.event_number;
      ++log.backwards;
    }
    log.events.push_back(std::move(event));
    at = next;
  }
  log.valid_bytes = at;
  if (log.events.empty()) {
    throw host::Error(where + ": not a valid LCM event log: no valid event (broken at byte 0: " +
                      log.broken + ")");
  }
  return log;
}

Log read_log(const std::string& path) { return parse_log(host::read_file(path), path); }

std::vector<std::string> log_warnings(const Log& log, const std::string& where) {
  std::vector<std::string> lines;
  if (!log.broken.empty()) {
    lines.push_back(where + ": corrupt or truncated after " + std::to_string(log.events.size()) +
                    " events, at byte " + std::to_string(log.valid_bytes) + " of " +
                    std::to_string(log.bytes) + ": " + log.broken);
  }
  if (log.backwards > 0) {
    lines.push_back(where + ": timestamps go backwards " + std::to_string(log.backwards) +
                    (log.backwards == 1 ? " time" : " times") + " (first at event " + std::to_string(log.first_backwards_event) + ")");
  }
  return lines;
}

std::vector<std::string> columns_for(const std::string& channel) {
  const auto it = table().find(channel);
  return it == table().end() ? std::vector<std::string>{} : it->second.names;
}

bool decode_row(const std::string& channel, const Event& event, Row& row) {
  const auto it = table().find(channel);
  return it != table().end() && it->second.fill(event, row);
}

}  // namespace stride::log
