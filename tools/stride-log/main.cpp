// stride-log: summarise an LCM log (channels, counts, rates, gaps), export a channel to CSV,
// plot line offsets and plan energies to PNG. Reads logs of stride-robot, stride-sim or
// lcm-logger alike.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "log_reader.h"
#include "stride/host/cli.h"

namespace {

using stride::host::Error;
using stride::log::Event;

// What the log's reading could not take in, said once on stderr.
const std::vector<Event>& checked(const stride::log::Log& log, const std::string& path) {
  for (const std::string& line : stride::log::log_warnings(log, path)) {
    std::cerr << "stride-log: warning: " << line << "\n";
  }
  return log.events;
}

nlohmann::json summarise(const std::string& path, const stride::log::Log& log, double gap_factor) {
  const std::vector<Event>& events = checked(log, path);
  struct Channel {
    std::vector<std::int64_t> times_us;
    std::size_t bytes = 0;
  };
  std::map<std::string, Channel> channels;
  for (const Event& e : events) {
    channels[e.channel].times_us.push_back(e.timestamp_us);
    channels[e.channel].bytes += e.data.size();
  }
  // From the earliest to the latest stamp: with stamps out of order the first and last events
  // need not be those.
  std::int64_t start = events.front().timestamp_us, end = start;
  for (const Event& e : events) {
    start = std::min(start, e.timestamp_us);
    end = std::max(end, e.timestamp_us);
  }
  nlohmann::json list = nlohmann::json::array();
  for (auto& [name, c] : channels) {
    std::vector<double> intervals_ms;
    for (std::size_t n = 1; n < c.times_us.size(); ++n) {
      intervals_ms.push_back(static_cast<double>(c.times_us[n] - c.times_us[n - 1]) / 1000.0);
    }
    double median_ms = 0.0;
    double max_gap_ms = 0.0;
    int gaps = 0;
    if (!intervals_ms.empty()) {
      std::vector<double> sorted = intervals_ms;
      std::nth_element(sorted.begin(),
                       sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2),
                       sorted.end());
      median_ms = sorted[sorted.size() / 2];
      max_gap_ms = *std::max_element(intervals_ms.begin(), intervals_ms.end());
      for (double i : intervals_ms) gaps += i > gap_factor * median_ms && i > 0.0 ? 1 : 0;
    }
    const auto [first, last] = std::minmax_element(c.times_us.begin(), c.times_us.end());
    const double span_s = static_cast<double>(*last - *first) / 1e6;
    list.push_back(
        {{"channel", name},
         {"count", c.times_us.size()},
         {"bytes", c.bytes},
         {"first_s", static_cast<double>(*first - start) / 1e6},
         {"last_s", static_cast<double>(*last - start) / 1e6},
         {"rate_hz",  // to 0.01 Hz; the times are whole microseconds
          stride::host::round_to(
              span_s > 0.0 ? static_cast<double>(c.times_us.size() - 1) / span_s : 0.0, 2)},
         {"median_interval_ms", median_ms},
         {"max_gap_ms", max_gap_ms},
         {"gaps", gaps}});
  }
  return {{"log", path},
          {"events", events.size()},
          {"duration_s", static_cast<double>(end - start) / 1e6},
          {"gap_factor", gap_factor},
          {"bytes", log.bytes},
          {"valid_bytes", log.valid_bytes},
          {"corrupt", log.broken.empty() ? nlohmann::json() : nlohmann::json(log.broken)},
          {"backwards_timestamps", log.backwards},
          {"channels", list}};
}

// One CSV value: a whole number (a time in microseconds, a count) as an integer, since nine
// significant digits would round a utime past 1000 s; any other value to nine digits, which
// give a float back exactly.
void write_value(std::ostream& out, double value) {
  constexpr double kExactIntegers = 9007199254740992.0;  // 2^53
  if (std::trunc(value) == value && std::fabs(value) < kExactIntegers) {
    out << static_cast<long long>(value);
  } else {
    out << value;
  }
}

std::string to_csv(const std::string& channel, const std::vector<Event>& events) {
  const auto columns = stride::log::columns_for(channel);
  if (columns.empty()) {
    throw Error("--channel: '" + channel +
                "' is not a stride channel (STRIDE_VISION, STRIDE_DECISION, STRIDE_PLAN, "
                "STRIDE_SERVO_CMD, STRIDE_IMU, STRIDE_TRUTH)");
  }
  std::ostringstream out;
  out.precision(9);
  out << "log_time_us";
  for (const auto& c : columns) out << ',' << c;
  out << '\n';
  std::size_t rows = 0;
  for (const Event& e : events) {
    if (e.channel != channel) continue;
    stride::log::Row row;
    if (!stride::log::decode_row(channel, e, row)) {
      throw Error("event " + std::to_string(e.event_number) + " on " + channel +
                  " does not decode as its stride type");
    }
    out << e.timestamp_us;
    for (double v : row.values) {
      out << ',';
      write_value(out, v);
    }
    out << '\n';
    ++rows;
  }
  if (rows == 0) throw Error("--channel: no events on " + channel + " in this log");
  return out.str();
}

struct Series {
  std::string label;
  cv::Scalar color;
  std::vector<cv::Point2d> points;  // (time s, value)
};

void draw_panel(cv::Mat& image, cv::Rect area, const std::string& title,
                const std::vector<Series>& series, double t_max) {
  cv::rectangle(image, area, cv::Scalar(0, 0, 0), 1);
  cv::putText(image, title, {area.x + 5, area.y - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1,
              cv::LINE_AA);
  double lo = 1e300;
  double hi = -1e300;
  for (const Series& s : series) {
    for (const auto& p : s.points) {
      if (std::isfinite(p.y)) lo = std::min(lo, p.y), hi = std::max(hi, p.y);
    }
  }
  if (lo > hi) {
    cv::putText(image, "no data", {area.x + area.width / 2 - 30, area.y + area.height / 2},
                cv::FONT_HERSHEY_SIMPLEX, 0.5, {120, 120, 120}, 1, cv::LINE_AA);
    return;
  }
  if (hi - lo < 1e-9) lo -= 0.5, hi += 0.5;
  const double t_span = t_max > 0.0 ? t_max : 1.0;
  auto to_pixel = [&](cv::Point2d p) {
    return cv::Point(area.x + static_cast<int>(p.x / t_span * area.width),
                     area.y + area.height - static_cast<int>((p.y - lo) / (hi - lo) * area.height));
  };
  if (lo < 0.0 && hi > 0.0) {
    cv::line(image, to_pixel({0.0, 0.0}), to_pixel({t_span, 0.0}), {200, 200, 200}, 1);
  }
  char label[64];
  std::snprintf(label, sizeof label, "%.3g", hi);
  cv::putText(image, label, {area.x - 55, area.y + 10}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0});
  std::snprintf(label, sizeof label, "%.3g", lo);
  cv::putText(image, label, {area.x - 55, area.y + area.height}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
              {0, 0, 0});
  std::snprintf(label, sizeof label, "%.1f s", t_span);
  cv::putText(image, label, {area.x + area.width - 40, area.y + area.height + 15},
              cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0});
  int legend_y = area.y + 15;
  for (const Series& s : series) {
    std::vector<cv::Point> pixels;
    for (const auto& p : s.points) {
      if (std::isfinite(p.y)) pixels.push_back(to_pixel(p));
    }
    if (pixels.size() == 1) cv::circle(image, pixels[0], 2, s.color, -1);
    if (pixels.size() > 1) cv::polylines(image, pixels, false, s.color, 1, cv::LINE_AA);
    cv::putText(image, s.label + " (" + std::to_string(s.points.size()) + ")",
                {area.x + area.width - 260, legend_y}, cv::FONT_HERSHEY_SIMPLEX, 0.45, s.color, 1,
                cv::LINE_AA);
    legend_y += 16;
  }
}

void plot(const std::vector<Event>& events, const std::string& out_path) {
  const std::int64_t start = events.empty() ? 0 : events.front().timestamp_us;
  const double t_max =
      events.empty() ? 0.0 : static_cast<double>(events.back().timestamp_us - start) / 1e6;
  Series vision{"vision line_offset_m", {200, 80, 0}, {}};
  Series decision{"decision line_offset_m", {0, 140, 0}, {}};
  Series truth{"truth line_distance_m", {0, 0, 200}, {}};
  Series energy{"plan total_energy", {160, 0, 160}, {}};
  auto column = [](const std::string& channel, const std::string& name) {
    const auto c = stride::log::columns_for(channel);
    return static_cast<std::size_t>(std::find(c.begin(), c.end(), name) - c.begin());
  };
  const std::pair<Series*, std::pair<const char*, const char*>> sources[] = {
      {&vision, {"STRIDE_VISION", "line_offset_m"}},
      {&decision, {"STRIDE_DECISION", "line_offset_m"}},
      {&truth, {"STRIDE_TRUTH", "line_distance_m"}},
      {&energy, {"STRIDE_PLAN", "total_energy"}}};
  for (const Event& e : events) {
    for (const auto& [series, source] : sources) {
      if (e.channel != source.first) continue;
      stride::log::Row row;
      if (!stride::log::decode_row(e.channel, e, row)) continue;
      series->points.push_back({static_cast<double>(e.timestamp_us - start) / 1e6,
                                row.values[column(source.first, source.second)]});
    }
  }
  if (vision.points.empty() && decision.points.empty() && truth.points.empty() &&
      energy.points.empty()) {
    throw Error("no STRIDE_VISION, STRIDE_DECISION, STRIDE_TRUTH or STRIDE_PLAN events to plot");
  }
  cv::Mat image(620, 1000, CV_8UC3, cv::Scalar(255, 255, 255));
  draw_panel(image, {70, 30, 900, 250}, "line offset (m) vs log time", {vision, decision, truth},
             t_max);
  draw_panel(image, {70, 330, 900, 250}, "plan energy E (docs/method.md 7) vs log time", {energy},
             t_max);
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", image, png)) throw Error(out_path + ": PNG encoding failed");
  stride::host::write_file_atomically(out_path, std::string(png.begin(), png.end()));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Summarise, export and plot Stride LCM logs", "stride-log"};
  app.require_subcommand(1);
  std::string log_path;
  double gap_factor = 3.0;
  auto* summary = app.add_subcommand("summary", "channels, counts, rates and gaps (JSON)");
  summary->add_option("log", log_path, "LCM event log")->required();
  summary
      ->add_option("--gap-factor", gap_factor,
                   "an interval longer than this many median intervals is a gap")
      ->check(stride::host::FiniteRange(1.0, 1000.0));
  summary->callback([&] {
    stride::host::print_json(summarise(log_path, stride::log::read_log(log_path), gap_factor));
  });

  std::string channel;
  std::string out_path;
  auto* csv = app.add_subcommand("csv", "export one channel's messages to CSV");
  csv->add_option("log", log_path, "LCM event log")->required();
  csv->add_option("--channel", channel, "e.g. STRIDE_SERVO_CMD")->required();
  csv->add_option("--out", out_path, "CSV file to write")->required();
  csv->callback([&] {
    const stride::log::Log log = stride::log::read_log(log_path);
    const std::string text = to_csv(channel, checked(log, log_path));
    stride::host::write_file_atomically(out_path, text);
    stride::host::print_json({{"log", log_path},
                              {"channel", channel},
                              {"out", out_path},
                              {"rows", std::count(text.begin(), text.end(), '\n') - 1}});
  });

  auto* png = app.add_subcommand("plot", "plot line offsets and plan energies to PNG");
  png->add_option("log", log_path, "LCM event log")->required();
  png->add_option("--out", out_path, "PNG file to write")->required();
  png->callback([&] {
    plot(checked(stride::log::read_log(log_path), log_path), out_path);
    stride::host::print_json({{"log", log_path}, {"out", out_path}});
  });
  return stride::host::run_tool(app, argc, argv);
}
