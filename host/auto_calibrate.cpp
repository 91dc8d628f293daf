#include "stride/host/auto_calibrate.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <sstream>
#include <tuple>
#include <vector>

#include "stride/config.h"
#include "stride/host/error.h"
#include "stride/vision/color_space.h"
#include "stride/vision/color_table.h"
#include "stride/vision/seed_fill.h"

namespace stride::host {

std::pair<int, int> histogram_range(const std::vector<double>& hist, double fraction) {
  double total = 0;
  for (double v : hist) total += v;
  const double cut = total * (1.0 - fraction) / 2.0;
  int lo = 0, hi = 255;
  double acc = 0;
  while (lo < 255 && acc + hist[static_cast<std::size_t>(lo)] <= cut)
    acc += hist[static_cast<std::size_t>(lo++)];
  acc = 0;
  while (hi > 0 && acc + hist[static_cast<std::size_t>(hi)] <= cut)
    acc += hist[static_cast<std::size_t>(hi--)];
  if (lo > hi) std::swap(lo, hi);
  return {lo, hi};
}

std::pair<int, int> hue_arc(const std::vector<double>& hist, double fraction) {
  double total = 0;
  for (double v : hist) total += v;
  const double need = fraction * total;
  int best_start = 0, best_len = 256;
  for (int s = 0; s < 256; ++s) {
    double acc = 0;
    for (int len = 1; len <= best_len && len <= 256; ++len) {
      acc += hist[static_cast<std::size_t>((s + len - 1) % 256)];
      if (acc >= need) {
        if (len < best_len) best_len = len, best_start = s;
        break;
      }
    }
  }
  return {best_start, (best_start + best_len - 1) % 256};
}

namespace {

using Samples = std::vector<vision::Hsi>;
using Histogram = std::vector<double>;

// How the line is found (fractions of the frame's width w and height h).
constexpr double kStartBand = 0.25;     // the line starts in the lowest quarter of the rows
constexpr double kCentreMargin = 0.2;   // ... with its centre inside the middle 60 % of the row
constexpr double kMinRows = 0.25;       // and runs up at least a quarter of the frame
constexpr double kMinElongation = 4.0;  // rows spanned per pixel of its median width
constexpr int kMissedRows = 4;          // rows without it the trace steps over
constexpr int kStartStepRows = 4;       // rows between the starts tried
constexpr int kTrimmedRows = 3;         // rows at each end of the trace not sampled (blurred)
// A pixel is unlike the floor when |p - b| / |b| exceeds the frame's threshold: at least this,
// or this many MADs above the median of the frame (the floor's own texture and noise).
constexpr double kMinContrast = 0.15;
constexpr double kContrastMads = 8.0;
// Shares of the other parts' pixels a colour's boxes may take in (the seed box, the grow box).
struct Budget {
  double seed, grow;
};
constexpr Budget kStrict{0.0005, 0.002};
// The marker's light part may take in the brightest floor, as the marker detector allows.
constexpr Budget kLightMarker{0.01, 0.03};
// Below this intensity a hue is noise: a chromatic colour's boxes stop there.
constexpr int kMinChromaticI = 24;

// A horizontal stretch of mask pixels in one row.
struct Span {
  int y = 0, x0 = 0, x1 = 0;
  int width() const { return x1 - x0 + 1; }
  int centre2() const { return x0 + x1; }  // twice the centre, in integers
};

// One frame's parts: the traced line, the floor, the marker's dark and light pixels.
struct FrameParts {
  std::string name;
  cv::Mat line_mask;   // CV_8U, 1 on the traced line
  cv::Mat floor_mask;  // CV_8U, 1 where the frame is surely floor
  std::vector<Span> line;
  int line_width_px = 0;  // median width of the traced line
  bool marker = false;
  cv::Rect marker_box;
  // The line's, the sure floor's and the marker's pixels, and the rest: everything but the line
  // and the marker (floor, cracks, stains), which their colours must keep out.
  Samples line_px, floor_px, dark_px, light_px, rest_px;
  double threshold = 0.0;
};

vision::Hsi hsi_at(const cv::Mat& rgb, int y, int x) {
  const std::uint8_t* p = rgb.ptr<std::uint8_t>(y) + 3 * x;
  return vision::rgb_to_hsi(p[0], p[1], p[2]);
}

// How unlike the floor around it each pixel is: |p - b| / |b| for its RGB p and the median b
// of a window a third of the frame wide (wider than the line and a marker), so that a gain of
// the light changes nothing.
cv::Mat contrast_image(const cv::Mat& rgb) {
  cv::Mat background;
  cv::medianBlur(rgb, background, std::max(31, rgb.cols / 3) | 1);
  cv::Mat contrast(rgb.rows, rgb.cols, CV_32F);
  for (int y = 0; y < rgb.rows; ++y) {
    const std::uint8_t* p = rgb.ptr<std::uint8_t>(y);
    const std::uint8_t* b = background.ptr<std::uint8_t>(y);
    float* c = contrast.ptr<float>(y);
    for (int x = 0; x < rgb.cols; ++x, p += 3, b += 3) {
      float d2 = 0.0f, b2 = 0.0f;
      for (int k = 0; k < 3; ++k) {
        const float d = static_cast<float>(p[k]) - static_cast<float>(b[k]);
        d2 += d * d;
        b2 += static_cast<float>(b[k]) * static_cast<float>(b[k]);
      }
      c[x] = std::sqrt(d2 / std::max(b2, 900.0f));
    }
  }
  return contrast;
}

// The frame's threshold: kContrastMads MADs above the median contrast, at least kMinContrast.
double contrast_threshold(const cv::Mat& contrast) {
  std::vector<float> v;
  v.reserve(contrast.total() / 4 + 1);
  for (int y = 0; y < contrast.rows; y += 2) {
    const float* c = contrast.ptr<float>(y);
    for (int x = 0; x < contrast.cols; x += 2) v.push_back(c[x]);
  }
  const auto median_of = [](std::vector<float>& a) {
    std::nth_element(a.begin(), a.begin() + static_cast<long>(a.size() / 2), a.end());
    return static_cast<double>(a[a.size() / 2]);
  };
  const double median = median_of(v);
  for (float& x : v) x = std::abs(x - static_cast<float>(median));
  const double mad = median_of(v);
  return std::max(kMinContrast, median + kContrastMads * mad);
}

std::vector<Span> spans_of_row(const cv::Mat& mask, int y) {
  std::vector<Span> spans;
  const std::uint8_t* m = mask.ptr<std::uint8_t>(y);
  for (int x = 0; x < mask.cols;) {
    if (m[x] == 0) {
      ++x;
      continue;
    }
    Span s{y, x, x};
    while (s.x1 + 1 < mask.cols && m[s.x1 + 1] != 0) ++s.x1;
    spans.push_back(s);
    x = s.x1 + 1;
  }
  return spans;
}

int median_width(const std::vector<Span>& spans, std::size_t last) {
  std::vector<int> w;
  for (std::size_t k = spans.size() > last ? spans.size() - last : 0; k < spans.size(); ++k) {
    w.push_back(spans[k].width());
  }
  std::nth_element(w.begin(), w.begin() + static_cast<long>(w.size() / 2), w.end());
  return w[w.size() / 2];
}

// The line traced from `start` row by row upward along the span overlapping the last one most,
// until it ends or widens into something else (then `stop_row` is that row, where a marker may
// lie). Empty when what it traced is no line: too short, too thin, not elongated or broken.
std::vector<Span> trace_from(const cv::Mat& unlike, const Span& start, int& stop_row) {
  const int w = unlike.cols, h = unlike.rows;
  const int min_width = std::max(3, w / 80);
  stop_row = -1;
  std::vector<Span> line{start};
  // Seen in perspective the line only narrows upward (and widens by its slant alone): a span
  // twice the narrowest width so far is something else the line runs into, a marker or a shadow.
  int narrowest = start.width();
  int missed = 0;
  for (int y = start.y - 1; y >= 0 && missed <= kMissedRows; --y) {
    const Span& last = line.back();
    const int slack = std::max(2, last.width() / 2);
    const Span* next = nullptr;
    int best_overlap = 0;
    const std::vector<Span> spans = spans_of_row(unlike, y);
    for (const Span& s : spans) {
      const int overlap = std::min(s.x1, last.x1 + slack) - std::max(s.x0, last.x0 - slack) + 1;
      if (overlap > best_overlap) best_overlap = overlap, next = &s;
    }
    if (next == nullptr) {
      ++missed;
      continue;
    }
    if (next->width() > 2 * narrowest + 4) {
      stop_row = y;
      break;
    }
    line.push_back(*next);
    narrowest = std::min(narrowest, median_width(line, 15));
    missed = 0;
  }
  const int rows = line.front().y - line.back().y + 1;
  const int width = median_width(line, line.size());
  if (rows < kMinRows * h || width < min_width || rows < kMinElongation * width ||
      static_cast<int>(line.size()) < rows * 7 / 10) {
    line.clear();
  }
  return line;
}

// The line: the longest trace from a span of the lowest quarter's rows (every few rows, the
// span nearest the bottom centre), so that a stub below the tape does not hide it.
std::vector<Span> trace_line(const cv::Mat& unlike, int& stop_row) {
  const int w = unlike.cols, h = unlike.rows;
  const int min_width = std::max(3, w / 80);
  std::vector<Span> line;
  stop_row = -1;
  for (int y = h - 1; y >= h - static_cast<int>(kStartBand * h); y -= kStartStepRows) {
    const Span* start = nullptr;
    const std::vector<Span> spans = spans_of_row(unlike, y);
    for (const Span& s : spans) {
      if (s.width() < min_width || s.width() > w / 4 || s.centre2() < 2 * kCentreMargin * w ||
          s.centre2() > 2 * (1.0 - kCentreMargin) * w) {
        continue;
      }
      if (start == nullptr || std::abs(s.centre2() - w) < std::abs(start->centre2() - w)) {
        start = &s;
      }
    }
    if (start == nullptr) continue;
    int stop = -1;
    std::vector<Span> traced = trace_from(unlike, *start, stop);
    if (traced.size() > line.size()) {
      line = std::move(traced);
      stop_row = stop;
    }
  }
  return line;
}

// The marker at the line's end: the region unlike the floor that the line widened into, square
// enough and large enough, with its holes (an arrow like the floor) filled; its pixels split by
// Otsu's threshold on intensity into the dark and the light part. False when there is none.
bool find_marker(const cv::Mat& rgb, cv::Mat unlike, int stop_row, FrameParts& parts) {
  for (const Span& s : parts.line) unlike.row(s.y).colRange(s.x0, s.x1 + 1).setTo(0);
  // Cracks and seams in the floor, thinner than the line, would join the marker to far parts.
  const int thin = std::max(3, parts.line_width_px / 3) | 1;
  cv::morphologyEx(unlike, unlike, cv::MORPH_OPEN,
                   cv::getStructuringElement(cv::MORPH_RECT, cv::Size(thin, thin)));
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(unlike, labels, stats, centroids, 8, CV_32S);
  std::vector<int> votes(static_cast<std::size_t>(count), 0);
  const Span& top = parts.line.back();
  for (int y = stop_row; y >= std::max(0, stop_row - 3); --y) {
    for (int x = top.x0; x <= top.x1; ++x) ++votes[static_cast<std::size_t>(labels.at<int>(y, x))];
  }
  votes[0] = 0;
  const int label = static_cast<int>(std::max_element(votes.begin(), votes.end()) - votes.begin());
  if (votes[static_cast<std::size_t>(label)] == 0) return false;
  const cv::Rect box(stats.at<int>(label, cv::CC_STAT_LEFT), stats.at<int>(label, cv::CC_STAT_TOP),
                     stats.at<int>(label, cv::CC_STAT_WIDTH),
                     stats.at<int>(label, cv::CC_STAT_HEIGHT));
  const double aspect = static_cast<double>(box.width) / box.height;
  if (box.width < 2 * parts.line_width_px || aspect < 1.0 / 3.0 || aspect > 3.0 ||
      box.area() < 0.002 * static_cast<double>(rgb.total())) {
    return false;
  }
  // The component in a padded box, its holes filled: what the flood from the border misses.
  cv::Mat region(box.height + 2, box.width + 2, CV_8U, cv::Scalar(0));
  cv::Mat inner = region(cv::Rect(1, 1, box.width, box.height));
  cv::compare(labels(box), label, inner, cv::CMP_EQ);
  cv::Mat outside = region.clone();
  cv::floodFill(outside, cv::Point(0, 0), cv::Scalar(128));
  cv::Mat filled = outside != 128;
  if (cv::countNonZero(region) < 0.4 * box.area()) return false;
  // Its edge pixels blend with the floor (and with each other in a blurred frame).
  cv::erode(filled, filled, cv::Mat(), cv::Point(-1, -1), std::max(1, parts.line_width_px / 6));
  std::vector<vision::Hsi> px;
  cv::Mat intensity(1, static_cast<int>(box.area()), CV_8U);
  for (int y = 0; y < box.height; ++y) {
    for (int x = 0; x < box.width; ++x) {
      if (filled.at<std::uint8_t>(y + 1, x + 1) == 0) continue;
      const vision::Hsi v = hsi_at(rgb, box.y + y, box.x + x);
      intensity.at<std::uint8_t>(0, static_cast<int>(px.size())) = v.i;
      px.push_back(v);
    }
  }
  if (px.size() < 50) return false;
  cv::Mat split;
  const double cut = cv::threshold(intensity.colRange(0, static_cast<int>(px.size())), split, 0,
                                   255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  Samples d, l;
  for (const vision::Hsi& v : px) (v.i <= cut ? d : l).push_back(v);
  const auto mean_i = [](const Samples& s) {
    double sum = 0;
    for (const auto& v : s) sum += v.i;
    return sum / static_cast<double>(std::max<std::size_t>(1, s.size()));
  };
  if (d.size() < px.size() / 20 || l.size() < px.size() / 20 || mean_i(l) - mean_i(d) < 40.0) {
    return false;
  }
  parts.dark_px = std::move(d);
  parts.light_px = std::move(l);
  parts.marker_box = box;
  return true;
}

FrameParts find_parts(const CalibrationFrame& frame) {
  FrameParts parts;
  parts.name = frame.name;
  const cv::Mat& rgb = frame.rgb;
  const cv::Mat contrast = contrast_image(rgb);
  parts.threshold = contrast_threshold(contrast);
  cv::Mat unlike = contrast > parts.threshold;
  unlike /= 255;
  cv::morphologyEx(
      unlike, unlike, cv::MORPH_CLOSE,
      cv::getStructuringElement(cv::MORPH_RECT, rgb.cols >= 480 ? cv::Size(5, 5) : cv::Size(3, 3)));
  int stop_row = -1;
  parts.line = trace_line(unlike, stop_row);
  parts.line_mask = cv::Mat::zeros(rgb.size(), CV_8U);
  if (!parts.line.empty()) {
    parts.line_width_px = median_width(parts.line, parts.line.size());
    for (std::size_t k = 0; k < parts.line.size(); ++k) {
      const Span& s = parts.line[k];
      parts.line_mask.row(s.y).colRange(s.x0, s.x1 + 1).setTo(1);
      if (k < static_cast<std::size_t>(kTrimmedRows) ||
          k + static_cast<std::size_t>(kTrimmedRows) >= parts.line.size()) {
        continue;
      }
      const int trim = std::max(1, s.width() / 5);
      for (int x = s.x0 + trim; x <= s.x1 - trim; ++x) parts.line_px.push_back(hsi_at(rgb, s.y, x));
    }
    if (stop_row >= 0) {
      parts.marker = find_marker(rgb, unlike.clone(), stop_row, parts);
    }
  }
  // Surely floor: well under the threshold and away from anything unlike it.
  cv::Mat near_unlike;
  cv::dilate(unlike, near_unlike, cv::Mat(), cv::Point(-1, -1), 3);
  parts.floor_mask = (contrast < parts.threshold / 2) & (near_unlike == 0);
  parts.floor_mask /= 255;
  // The rest keeps out all that is unlike the floor and joins the traced line: the line goes on
  // where the trace stops (a bend out through a side, a shadow's edge) and is no other colour.
  cv::Mat labels;
  const int label_count = cv::connectedComponents(unlike, labels, 8, CV_32S);
  std::vector<std::uint8_t> joins_line(static_cast<std::size_t>(label_count), 0);
  for (const Span& s : parts.line) {
    const int* row = labels.ptr<int>(s.y);
    for (int x = s.x0; x <= s.x1; ++x) joins_line[static_cast<std::size_t>(row[x])] = 1;
  }
  joins_line[0] = 0;  // the floor's label
  cv::Mat line_region = parts.line_mask.clone();
  for (int y = 0; y < rgb.rows; ++y) {
    const int* row = labels.ptr<int>(y);
    std::uint8_t* out = line_region.ptr<std::uint8_t>(y);
    for (int x = 0; x < rgb.cols; ++x) out[x] |= joins_line[static_cast<std::size_t>(row[x])];
  }
  cv::Mat apart;
  cv::dilate(line_region, apart, cv::Mat(), cv::Point(-1, -1), 2);
  if (parts.marker) apart(parts.marker_box) = 1;
  for (int y = 0; y < rgb.rows; y += 2) {
    const std::uint8_t* m = parts.floor_mask.ptr<std::uint8_t>(y);
    const std::uint8_t* a = apart.ptr<std::uint8_t>(y);
    for (int x = 0; x < rgb.cols; x += 2) {
      if (m[x] != 0) parts.floor_px.push_back(hsi_at(rgb, y, x));
      if (a[x] == 0) parts.rest_px.push_back(hsi_at(rgb, y, x));
    }
  }
  return parts;
}

struct Histograms {
  Histogram h = Histogram(256, 0.0), s = Histogram(256, 0.0), i = Histogram(256, 0.0);
};

Histograms histograms(const Samples& px) {
  Histograms out;
  for (const vision::Hsi& v : px) ++out.h[v.h], ++out.s[v.s], ++out.i[v.i];
  return out;
}

int median_of(const Histogram& hist) { return histogram_range(hist, 0.0).first; }

int arc_length(int lo, int hi) { return (hi - lo + 256) % 256 + 1; }

// The arc `arc` widened, a bin at a time on the side holding more, until it holds `fraction`.
std::pair<int, int> widen_arc(const Histogram& hist, std::pair<int, int> arc, double fraction) {
  double total = 0, held = 0;
  for (int k = 0; k < 256; ++k) {
    total += hist[static_cast<std::size_t>(k)];
    if (vision::hue_in(vision::HsiBox{static_cast<std::uint8_t>(arc.first),
                                      static_cast<std::uint8_t>(arc.second)},
                       static_cast<std::uint8_t>(k))) {
      held += hist[static_cast<std::size_t>(k)];
    }
  }
  while (held < fraction * total && arc_length(arc.first, arc.second) < 256) {
    const int below = (arc.first + 255) % 256, above = (arc.second + 1) % 256;
    if (hist[static_cast<std::size_t>(below)] > hist[static_cast<std::size_t>(above)]) {
      arc.first = below;
      held += hist[static_cast<std::size_t>(below)];
    } else {
      arc.second = above;
      held += hist[static_cast<std::size_t>(above)];
    }
  }
  return arc;
}

// The box holding `fraction` of the histograms' pixels on each axis (hue only when `hue`), its
// hue arc widened from `inner`'s when given, so that the two nest.
vision::HsiBox fraction_box(const Histograms& hist, double fraction, bool hue,
                            const vision::HsiBox* inner) {
  vision::HsiBox box;
  const auto s = histogram_range(hist.s, fraction), i = histogram_range(hist.i, fraction);
  box.s_min = static_cast<std::uint8_t>(s.first);
  box.s_max = static_cast<std::uint8_t>(s.second);
  box.i_min = static_cast<std::uint8_t>(i.first);
  box.i_max = static_cast<std::uint8_t>(i.second);
  if (hue) {
    const auto h = inner != nullptr ? widen_arc(hist.h, {inner->h_min, inner->h_max}, fraction)
                                    : hue_arc(hist.h, fraction);
    if (arc_length(h.first, h.second) < 256) {
      box.h_min = static_cast<std::uint8_t>(h.first);
      box.h_max = static_cast<std::uint8_t>(h.second);
    }
  }
  return box;
}

bool inside(const vision::HsiBox& b, const vision::Hsi& v) {
  return vision::hue_in(b, v.h) && v.s >= b.s_min && v.s <= b.s_max && v.i >= b.i_min &&
         v.i <= b.i_max;
}

std::size_t count_inside(const vision::HsiBox& box, const Samples& px) {
  std::size_t n = 0;
  for (const vision::Hsi& v : px) n += inside(box, v) ? 1u : 0u;
  return n;
}

// How far each bound of a box may move outward: h_min, h_max, s_min, s_max, i_min, i_max.
using Reach = std::array<int, 6>;

// Widens each bound of `box` by up to its reach while the `others` it takes in stay within
// `budget` of them (a sixth per bound): the histogram, on the bound's axis, of the others inside
// the box on the two other axes says what each step takes in.
void widen(vision::HsiBox& box, const Samples& others, const Reach& reach, double budget) {
  const double allowed = budget * static_cast<double>(others.size()) / 6.0;
  const bool hue = arc_length(box.h_min, box.h_max) < 256;
  for (int bound = hue ? 0 : 2; bound < 6; ++bound) {
    const int axis = bound / 2;
    const bool upward = bound % 2 == 1;
    Histogram hist(256, 0.0);
    for (const vision::Hsi& v : others) {
      const bool h_ok = axis == 0 || vision::hue_in(box, v.h);
      const bool s_ok = axis == 1 || (v.s >= box.s_min && v.s <= box.s_max);
      const bool i_ok = axis == 2 || (v.i >= box.i_min && v.i <= box.i_max);
      if (h_ok && s_ok && i_ok) ++hist[axis == 0 ? v.h : axis == 1 ? v.s : v.i];
    }
    std::uint8_t* lo = axis == 0 ? &box.h_min : axis == 1 ? &box.s_min : &box.i_min;
    std::uint8_t* hi = axis == 0 ? &box.h_max : axis == 1 ? &box.s_max : &box.i_max;
    double taken = 0.0;
    for (int step = 0; step < reach[static_cast<std::size_t>(bound)]; ++step) {
      int next = upward ? *hi + 1 : *lo - 1;
      if (axis == 0) {
        next = (next + 256) % 256;
        if (arc_length(box.h_min, box.h_max) >= 255) break;
      } else if (next < 0 || next > 255) {
        break;
      }
      taken += hist[static_cast<std::size_t>(next)];
      if (taken > allowed) break;
      *(upward ? hi : lo) = static_cast<std::uint8_t>(next);
    }
  }
}

// Narrows `box` toward `core` until it holds at most `budget` of `others`, a bound at a time:
// each round the bound whose narrowing gets there losing the fewest of its own pixels `px`.
void narrow(vision::HsiBox& box, const vision::HsiBox& core, const Samples& px,
            const Samples& others, double budget) {
  const double allowed = budget * static_cast<double>(others.size());
  for (int round = 0; round < 3 && static_cast<double>(count_inside(box, others)) > allowed;
       ++round) {
    vision::HsiBox best = core;
    std::size_t best_kept = 0;
    for (int bound = 2; bound < 6; ++bound) {  // S and I: hue arcs of other colours lie apart
      vision::HsiBox b = box;
      std::uint8_t* lo = bound / 2 == 1 ? &b.s_min : &b.i_min;
      std::uint8_t* hi = bound / 2 == 1 ? &b.s_max : &b.i_max;
      const std::uint8_t lo_core = bound / 2 == 1 ? core.s_min : core.i_min;
      const std::uint8_t hi_core = bound / 2 == 1 ? core.s_max : core.i_max;
      while (static_cast<double>(count_inside(b, others)) > allowed) {
        if (bound % 2 == 0 && *lo < lo_core) {
          ++*lo;
        } else if (bound % 2 == 1 && *hi > hi_core) {
          --*hi;
        } else {
          break;
        }
      }
      const std::size_t kept = count_inside(b, px);
      if (static_cast<double>(count_inside(b, others)) <= allowed && kept > best_kept) {
        best = b;
        best_kept = kept;
      }
    }
    box = best_kept > 0 ? best : core;
  }
}

// A colour from its pixels, kept apart from `others`: the seed box holds 90 % of the pixels
// (less when that takes in the others), widened by up to `seed_reach`; the grow box 98 %,
// widened by up to `reach`.
vision::ColorSpec make_color(const Samples& px, const Samples& others, bool achromatic,
                             const Reach& reach, const Reach& seed_reach, const Budget& budget) {
  const Histograms hist = histograms(px);
  vision::ColorSpec spec;
  spec.kind = !achromatic && median_of(hist.s) >= kChromaticMedianS
                  ? vision::ColorKind::kChromatic
                  : vision::ColorKind::kAchromatic;
  const bool hue = spec.kind == vision::ColorKind::kChromatic;
  for (const double fraction : {0.9, 0.8, 0.6, 0.4}) {
    spec.seed = fraction_box(hist, fraction, hue, nullptr);
    if (hue) spec.seed.i_min = std::max<std::uint8_t>(spec.seed.i_min, kMinChromaticI);
    if (static_cast<double>(count_inside(spec.seed, others)) <=
        budget.seed * static_cast<double>(others.size())) {
      break;
    }
  }
  Reach seed_r = seed_reach;
  if (hue) seed_r[4] = std::max(0, std::min(seed_r[4], spec.seed.i_min - kMinChromaticI));
  widen(spec.seed, others, seed_r, budget.seed);
  spec.grow = fraction_box(hist, 0.98, hue, &spec.seed);
  spec.grow.s_min = std::min(spec.grow.s_min, spec.seed.s_min);
  spec.grow.s_max = std::max(spec.grow.s_max, spec.seed.s_max);
  spec.grow.i_min = std::min(spec.grow.i_min, spec.seed.i_min);
  spec.grow.i_max = std::max(spec.grow.i_max, spec.seed.i_max);
  narrow(spec.grow, spec.seed, px, others, budget.grow);
  Reach r = reach;
  if (hue) r[4] = std::max(0, std::min(r[4], spec.grow.i_min - kMinChromaticI));
  widen(spec.grow, others, r, budget.grow);
  return spec;
}

// How far a colour's light may differ from its frames': shares of its intensity down and up.
struct LightSpan {
  double down, up;
};
// A colour seen only where the frames see it: some 40 % darker (a shadow), 30 % brighter.
constexpr LightSpan kFramesLight{0.4, 0.3};
// The line and the floor, seen all along the course: its shadows (down to 0.55 of the light)
// and gradients reach further than the start's frames show.
constexpr LightSpan kCourseLight{0.55, 0.5};

// Reaches of a colour's grow box beyond its frames' pixels: the hue by `hue_units`, the
// saturation by noise, the intensity by the shares of `light`.
Reach reach_for(const Samples& px, int hue_units, const LightSpan& light) {
  const Histograms hist = histograms(px);
  const auto i = histogram_range(hist.i, 0.98);
  return {hue_units,
          hue_units,
          30,
          30,
          std::max(20, static_cast<int>(light.down * i.first)),
          std::max(20, static_cast<int>(light.up * i.second))};
}

// The seed box's reach: the grow box's in intensity, half of it in saturation, none in hue. A
// blob starts only from a seed and needs a share of them (the lambda table), so a seed box that
// holds only the start's light loses the line in every shadow and under another colour cast.
Reach seed_reach(const Reach& reach) {
  return {0, 0, reach[2] / 2, reach[3] / 2, reach[4], reach[5]};
}

// The floor stops above the seeds of the marker's dark part where their saturations meet: the
// seed fill gives each pixel to one blob, and a floor blob grown over the square's seeds takes
// the square in. (Above its seeds, not its whole grow box: a dark floor, green carpet, lies
// within the dark part's grow box.)
void keep_floor_above(vision::ColorSpec& floor, const vision::HsiBox& dark) {
  if (floor.grow.s_min > dark.s_max || floor.grow.i_min > dark.i_max || dark.i_max == 255) return;
  const auto above = static_cast<std::uint8_t>(dark.i_max + 1);
  floor.grow.i_min = above;
  floor.seed.i_min = std::max(floor.seed.i_min, above);
  floor.seed.i_max = std::max(floor.seed.i_max, floor.seed.i_min);
  floor.grow.i_max = std::max(floor.grow.i_max, floor.seed.i_max);
}

// The colour's boxes end at intensity `ceiling`, the seed box inside the grow box.
void cap_intensity(vision::ColorSpec& spec, int ceiling) {
  spec.grow.i_max = static_cast<std::uint8_t>(std::clamp(ceiling, 0, int{spec.grow.i_max}));
  spec.grow.i_min = std::min(spec.grow.i_min, spec.grow.i_max);
  spec.seed.i_max = std::min(spec.seed.i_max, spec.grow.i_max);
  spec.seed.i_min = std::min(spec.seed.i_min, spec.seed.i_max);
}

Samples joined(std::initializer_list<const Samples*> parts) {
  Samples out;
  for (const Samples* p : parts) out.insert(out.end(), p->begin(), p->end());
  return out;
}

// At most `most` samples, evenly spaced: each frame's floor weighs alike, whatever its size.
Samples thinned(const Samples& px, std::size_t most) {
  if (px.size() <= most) return px;
  Samples out;
  const double step = static_cast<double>(px.size()) / static_cast<double>(most);
  for (std::size_t k = 0; k < most; ++k) {
    out.push_back(px[static_cast<std::size_t>(static_cast<double>(k) * step)]);
  }
  return out;
}

nlohmann::ordered_json box_json(const vision::HsiBox& b) {
  return {{"h", {b.h_min, b.h_max}}, {"s", {b.s_min, b.s_max}}, {"i", {b.i_min, b.i_max}}};
}

nlohmann::ordered_json color_json(const vision::ColorSpec& c, const std::string& source,
                                  std::size_t pixels) {
  nlohmann::ordered_json j;
  j["source"] = source;
  j["pixels"] = pixels;
  j["kind"] = c.kind == vision::ColorKind::kChromatic ? "chromatic" : "achromatic";
  j["seed"] = box_json(c.seed);
  j["grow"] = box_json(c.grow);
  return j;
}

double round3(double v) { return std::round(v * 1000.0) / 1000.0; }

// The configuration on one frame through the core: the line class against the traced line,
// the floor class on the sure floor, and the seed fill's line blob (its pixels in
// `line_blob_px`, 0: none).
nlohmann::ordered_json check_frame(const FrameParts& parts, const cv::Mat& rgb,
                                   const ColorConfigFile& colors, const vision::ColorTable& table,
                                   std::uint32_t& line_blob_px) {
  line_blob_px = 0;
  const vision::ImageView view{rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step[0]),
                               vision::PixelFormat::kRgb24};
  std::vector<std::uint32_t> masks(static_cast<std::size_t>(rgb.cols));
  long line_and = 0, line_or = 0, floor_px = 0, floor_hit = 0;
  for (int y = 0; y < rgb.rows; ++y) {
    vision::classify_row(table, view, y, masks.data());
    const std::uint8_t* traced = parts.line_mask.ptr<std::uint8_t>(y);
    const std::uint8_t* floor = parts.floor_mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < rgb.cols; ++x) {
      const bool is_line = (masks[static_cast<std::size_t>(x)] & vision::grow_bit(0)) != 0;
      line_and += is_line && traced[x] != 0 ? 1 : 0;
      line_or += is_line || traced[x] != 0 ? 1 : 0;
      floor_px += floor[x] != 0 ? 1 : 0;
      floor_hit += floor[x] != 0 && (masks[static_cast<std::size_t>(x)] & vision::grow_bit(1)) != 0;
    }
  }
  nlohmann::ordered_json j;
  j["image"] = parts.name;
  j["line"] = !parts.line.empty();
  if (!parts.line.empty()) {
    j["line_rows"] = {parts.line.back().y, parts.line.front().y};
    j["line_width_px"] = parts.line_width_px;
    j["line_iou"] =
        round3(line_or > 0 ? static_cast<double>(line_and) / static_cast<double>(line_or) : 0.0);
  }
  j["marker"] = parts.marker;
  j["floor_share"] =
      round3(floor_px > 0 ? static_cast<double>(floor_hit) / static_cast<double>(floor_px) : 0.0);
  j["contrast_threshold"] = round3(parts.threshold);
  auto work = std::make_unique<vision::SeedFillWork>();
  auto blobs = std::make_unique<vision::BlobList>();
  const Status status = vision::seed_fill(table, colors.config, view, *work, *blobs);
  if (!ok(status)) {
    j["seed_fill"] = status == Status::kCapacityExceeded ? "capacity_exceeded" : "rejected";
    return j;
  }
  const vision::Blob* best = nullptr;
  for (std::size_t k = 0; k < blobs->count; ++k) {
    const vision::Blob& b = blobs->blobs[k];
    if (b.color == 0 && b.accepted && (best == nullptr || b.n_high > best->n_high)) best = &b;
  }
  j["seed_fill"] = "ok";
  line_blob_px = best != nullptr ? best->n_high : 0;
  j["line_blob_px"] = line_blob_px;
  return j;
}

}  // namespace

AutoCalibration auto_calibrate(const std::vector<CalibrationFrame>& frames,
                               const ColorConfigFile& base) {
  if (frames.empty()) throw Error("--image: no frames to calibrate from");
  std::vector<FrameParts> parts;
  Samples line, floor, dark, light, rest;
  std::string names;
  for (const CalibrationFrame& f : frames) {
    if (f.rgb.type() != CV_8UC3 || f.rgb.empty()) throw Error(f.name + ": not an 8-bit RGB image");
    if (static_cast<std::size_t>(f.rgb.cols) > config::kMaxImageWidth ||
        static_cast<std::size_t>(f.rgb.rows) > config::kMaxImageHeight) {
      throw Error(f.name + ": " + std::to_string(f.rgb.cols) + "x" + std::to_string(f.rgb.rows) +
                  " is larger than the vision's " + std::to_string(config::kMaxImageWidth) + "x" +
                  std::to_string(config::kMaxImageHeight));
    }
    parts.push_back(find_parts(f));
    const FrameParts& p = parts.back();
    line.insert(line.end(), p.line_px.begin(), p.line_px.end());
    const Samples floor_part = thinned(p.floor_px, 40000), rest_part = thinned(p.rest_px, 40000);
    floor.insert(floor.end(), floor_part.begin(), floor_part.end());
    rest.insert(rest.end(), rest_part.begin(), rest_part.end());
    dark.insert(dark.end(), p.dark_px.begin(), p.dark_px.end());
    light.insert(light.end(), p.light_px.begin(), p.light_px.end());
    names += (names.empty() ? "" : ", ") + f.name;
  }
  if (line.empty()) {
    throw Error(names + ": no line runs up from the bottom centre of " +
                (frames.size() == 1 ? "the frame" : "any frame"));
  }
  AutoCalibration out;
  ColorConfigFile& c = out.colors;
  c.config = base.config;
  c.config.color_count = 0;
  c.names.clear();
  nlohmann::ordered_json colors_report;
  const auto add = [&](const std::string& name, const vision::ColorSpec& spec,
                       const std::string& source, std::size_t pixels) {
    c.config.colors[c.config.color_count++] = spec;
    c.names.push_back(name);
    colors_report[name] = color_json(spec, source, pixels);
  };
  // Each colour keeps out the rest of the frames; the line and the marker may share colours
  // (white tape, a white arrow), the marker's two parts may not.
  const Reach line_reach = reach_for(line, 10, kCourseLight);
  const Reach floor_reach = reach_for(floor, 10, kCourseLight);
  add("line", make_color(line, rest, false, line_reach, seed_reach(line_reach), kStrict), "frames",
      line.size());
  add("floor", make_color(floor, line, false, floor_reach, seed_reach(floor_reach), kStrict),
      "frames", floor.size());
  const bool marker = !dark.empty();
  const int floor_darkest = histogram_range(histograms(floor).i, 0.98).first;
  for (const auto& [name, px, other] :
       {std::tuple<std::string, const Samples*, const Samples*>{"marker_dark", &dark, &light},
        std::tuple<std::string, const Samples*, const Samples*>{"marker_light", &light, &dark}}) {
    const bool is_dark = name == "marker_dark";
    if (marker) {
      Reach reach = reach_for(*px, 0, kFramesLight);
      (is_dark ? reach[4] : reach[5]) = 255;  // black and white reach the ends of the scale
      vision::ColorSpec spec = make_color(*px, joined({&rest, other}), true, reach, Reach{},
                                          is_dark ? kStrict : kLightMarker);
      // Its intensity stops midway to the floor's darkest: cracks and seams lie in between,
      // too few to count but enough to join the square to far parts of the floor.
      if (is_dark) cap_intensity(spec, (median_of(histograms(*px).i) + floor_darkest) / 2);
      add(name, spec, "frames", px->size());
    } else if (std::find(base.names.begin(), base.names.end(), name) != base.names.end()) {
      vision::ColorSpec spec = base.config.colors[base.index_of(name, "--colors")];
      // Unseen, the dark part stops below the floor's darkest in a shadow: a dim venue's dark
      // carpet lies inside the base's dark boxes, and a square grown into the floor is no marker.
      // The light part reaches this light's cast and shadows as far as the rest allows.
      if (is_dark) {
        cap_intensity(spec, static_cast<int>((1.0 - kFramesLight.down) * floor_darkest));
      } else {
        const Reach reach{0, 0, 0, 30, static_cast<int>(kFramesLight.down * spec.grow.i_min), 0};
        widen(spec.grow, rest, reach, kLightMarker.grow);
        widen(spec.seed, rest, seed_reach(reach), kLightMarker.seed);
        spec.seed.s_max = std::min(spec.seed.s_max, spec.grow.s_max);
        spec.seed.i_min = std::max(spec.seed.i_min, spec.grow.i_min);
      }
      add(name, spec, "base", 0);
    }
  }
  const auto at = [&c](const char* name) {
    return static_cast<std::size_t>(std::find(c.names.begin(), c.names.end(), name) -
                                    c.names.begin());
  };
  if (at("marker_dark") < c.names.size()) {
    vision::ColorSpec& floor_spec = c.config.colors[at("floor")];
    keep_floor_above(floor_spec, c.config.colors[at("marker_dark")].seed);
    colors_report["floor"]["seed"] = box_json(floor_spec.seed);
    colors_report["floor"]["grow"] = box_json(floor_spec.grow);
  }
  if (!ok(vision::validate(c.config))) throw Error(names + ": calibrated colours are inconsistent");
  vision::ColorTable table;
  if (!ok(vision::build_color_table(c.config, table))) {
    throw Error(names + ": calibrated colours rejected by the core");
  }
  nlohmann::ordered_json frames_report = nlohmann::ordered_json::array();
  bool line_blob = false;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    std::uint32_t line_blob_px = 0;
    frames_report.push_back(check_frame(parts[k], frames[k].rgb, c, table, line_blob_px));
    line_blob = line_blob || line_blob_px > 0;
  }
  // Colours the core's own seed fill cannot find the line with would walk the course blind.
  if (!line_blob) {
    throw Error(names + ": the calibrated line gives the seed fill no line blob in " +
                (frames.size() == 1 ? "the frame" : "any frame"));
  }
  out.report["frames"] = frames_report;
  out.report["colors"] = colors_report;
  return out;
}

std::string color_config_yaml(const ColorConfigFile& colors, const std::string& comment) {
  std::ostringstream o;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) o << "# " << line << "\n";
  const vision::ColorConfig& c = colors.config;
  o << "connectivity: " << (c.connectivity == vision::Connectivity::kFour ? 4 : 8) << "\n";
  o << "min_blob: " << c.min_blob << "\n";
  o << "lambda_table: [";
  for (std::size_t r = 0; r < c.lambda_rows; ++r) {
    o << (r > 0 ? ", " : "") << "[" << c.lambda_table[r].n_high << ", "
      << c.lambda_table[r].least_lambda << "]";
  }
  o << "]\ncolors:\n";
  for (std::size_t j = 0; j < c.color_count; ++j)
    o << color_entry_yaml(colors.names[j], c.colors[j]);
  return o.str();
}

}  // namespace stride::host
