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

/// Reads every event of `path`. Throws Error naming the file if it cannot be opened or is
/// not an LCM log (no event at all, or garbage before the first sync word).
std::vector<Event> read_log(const std::string& path);

/// A decoded message as columns: names and values (numbers; booleans as 0/1).
struct Row {
  std::vector<double> values;
};

/// Column names of the type carried on `channel` (docs/formats.md channels); empty if unknown.
std::vector<std::string> columns_for(const std::string& channel);

/// Decodes `event` of `channel` into values in columns_for() order; false if it does not decode.
bool decode_row(const std::string& channel, const Event& event, Row& row);

}  // namespace stride::log
