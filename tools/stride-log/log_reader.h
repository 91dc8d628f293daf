// Reading an LCM event log for stride-log: every event in memory, and the decoders of the
// stride types as named columns (CSV export and plots share them).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace stride::log {

struct Event {
  std::int64_t event_number = 0;
  std::int64_t timestamp_us = 0;  // when the logger (or file:// publisher) wrote it
  std::string channel;
  std::vector<std::uint8_t> data;
};

/// An LCM event log as read: its whole events from the start, and what stopped the reading
/// before the file's end (corrupt or truncated data; a logger killed mid-write leaves a partial
/// last event).
struct Log {
  std::vector<Event> events;
  std::size_t bytes = 0;        // the file's size
  std::size_t valid_bytes = 0;  // bytes of the whole events read
  std::string broken;           // why reading stopped at valid_bytes; empty at the file's end
  std::size_t backwards = 0;    // events stamped before the event ahead of them
  std::int64_t first_backwards_event = -1;
};

/// Reads the events of the log text `data` (`where` names it in errors). Throws Error when it
/// is not an LCM log (no sync word at the start) or holds no valid event; reads no further than
/// the first corrupt or truncated event.
Log parse_log(const std::string& data, const std::string& where);

/// parse_log() of the file at `path` (a regular file: a FIFO or device is refused).
Log read_log(const std::string& path);

/// One line per problem of a log that was still read: "WHERE: corrupt or truncated after N
/// events, at byte B of S: why", "WHERE: timestamps go backwards N times (first at event K)".
std::vector<std::string> log_warnings(const Log& log, const std::string& where);

/// A decoded message as columns: names and values (numbers; booleans as 0/1).
struct Row {
  std::vector<double> values;
};

/// Column names of the type carried on `channel` (docs/formats.md channels); empty if unknown.
std::vector<std::string> columns_for(const std::string& channel);

/// Decodes `event` of `channel` into values in columns_for() order; false if it does not decode.
bool decode_row(const std::string& channel, const Event& event, Row& row);

}  // namespace stride::log
