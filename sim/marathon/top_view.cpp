#include "marathon/top_view.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "stride/host/cli.h"

namespace stride::sim {
namespace {

// Ground metres -> image pixels (y up in the world is up in the picture).
struct Mapping {
  double x0 = 0.0, y1 = 0.0, scale = 1.0;
  cv::Point to_px(double x_m, double y_m) const {
    return {static_cast<int>(std::lround((x_m - x0) * scale)),
            static_cast<int>(std::lround((y1 - y_m) * scale))};
  }
};

Mapping fit(const Track& track, int size_px, cv::Size& canvas) {
  const auto b = track.bounds(0.7);
  const double w = b[2] - b[0], h = b[3] - b[1];
  Mapping m;
  m.scale = static_cast<double>(size_px) / std::max(w, h);
  m.x0 = b[0];
  m.y1 = b[3];
  canvas =
      cv::Size(static_cast<int>(std::ceil(w * m.scale)), static_cast<int>(std::ceil(h * m.scale)));
  return m;
}

cv::Scalar floor_bgr(const Track& track) {
  return cv::Scalar(track.floor_rgb()[2], track.floor_rgb()[1], track.floor_rgb()[0]);
}

void draw_track(const Track& track, const Mapping& m, cv::Mat& img) {
  const cv::Scalar line_bgr(track.line_rgb()[2], track.line_rgb()[1], track.line_rgb()[0]);
  const int width_px = std::max(1, static_cast<int>(std::lround(track.line_width_m() * m.scale)));
  const int corridor_px = std::max(1, static_cast<int>(std::lround(1.0 * m.scale)));
  std::vector<std::vector<cv::Point>> pieces;
  for (const Segment& seg : track.segments()) {
    std::vector<cv::Point> pts;
    const int n = std::max(2, static_cast<int>(seg.length_m / 0.02));
    for (int k = 0; k <= n; ++k) {
      const Pose2 p = track.pose_at(seg.s_start_m + seg.length_m * k / n);
      pts.push_back(m.to_px(p.x_m, p.y_m));
    }
    pieces.push_back(std::move(pts));
  }
  // The 0.50 m band either side (the rule) of every segment first, so no band paints over a
  // neighbour's line; then the line itself (dashed over gaps).
  for (const auto& pts : pieces) {
    cv::polylines(img, pts, false, cv::Scalar(225, 235, 225), corridor_px, cv::LINE_AA);
  }
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const Segment& seg = track.segments()[i];
    const std::vector<cv::Point>& pts = pieces[i];
    if (seg.painted()) {
      cv::polylines(img, pts, false, line_bgr, width_px, cv::LINE_AA);
    } else {
      for (std::size_t k = 0; k + 1 < pts.size(); k += 4) {
        cv::line(img, pts[k], pts[k + 1], cv::Scalar(150, 150, 150), 1, cv::LINE_AA);
      }
    }
  }
  for (const Marker& marker : track.markers()) {
    const cv::Point c = m.to_px(marker.pose.x_m, marker.pose.y_m);
    const int half = std::max(2, static_cast<int>(marker.size_m * m.scale / 2));
    cv::rectangle(img, c - cv::Point(half, half), c + cv::Point(half, half),
                  marker.dark_square ? cv::Scalar(20, 20, 20) : cv::Scalar(250, 250, 250),
                  cv::FILLED);
  }
  const Pose2& s = track.start();
  cv::circle(img, m.to_px(s.x_m, s.y_m), 6, cv::Scalar(0, 160, 0), 2, cv::LINE_AA);
}

const cv::Scalar kPathBgr(30, 30, 30);
const cv::Scalar kRightFootBgr(200, 120, 60);
const cv::Scalar kLeftFootBgr(60, 120, 200);
const cv::Scalar kWarningBgr(0, 200, 255);
const cv::Scalar kViolationBgr(0, 0, 230);
const cv::Scalar kStartBgr(0, 160, 0);
const cv::Scalar kTextBgr(0, 0, 0);

// The path's colour in lap `lap` of `laps`: one colour for a single lap, else hues around the
// wheel, so the laps of a long run stay apart.
cv::Scalar lap_bgr(int lap, int laps) {
  if (laps <= 1) return kPathBgr;
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(static_cast<double>(150 * lap / laps), 230, 170));
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
  return cv::Scalar(c[0], c[1], c[2]);
}

int lap_of(const Track& track, const PathSample& p) {
  const int lap = static_cast<int>(p.s_m / track.lap_length_m());
  return std::clamp(lap, 0, track.laps() - 1);
}

void draw_run(const Track& track, const MarathonResult& r, const Mapping& m, cv::Mat& img) {
  for (const Footprint& f : r.footprints) {
    const cv::Point c = m.to_px(f.x_m, f.y_m);
    const cv::Size2f size(static_cast<float>(0.10 * m.scale), static_cast<float>(0.064 * m.scale));
    const cv::RotatedRect foot(c, size, static_cast<float>(-f.yaw_rad * 180.0 / M_PI));
    cv::Point2f corners[4];
    foot.points(corners);
    for (int k = 0; k < 4; ++k) {
      cv::line(img, corners[k], corners[(k + 1) % 4], f.right ? kRightFootBgr : kLeftFootBgr, 1,
               cv::LINE_AA);
    }
  }
  std::vector<cv::Scalar> lap_colours;  // once per picture: the path has up to 10 samples a second
  for (int lap = 0; lap < track.laps(); ++lap) lap_colours.push_back(lap_bgr(lap, track.laps()));
  for (std::size_t k = 1; k < r.path.size(); ++k) {
    const PathSample& a = r.path[k - 1];
    const PathSample& b = r.path[k];
    cv::line(img, m.to_px(a.x_m, a.y_m), m.to_px(b.x_m, b.y_m),
             lap_colours[static_cast<std::size_t>(lap_of(track, b))], 2, cv::LINE_AA);
  }
  for (const PathSample& p : r.warning_points) {
    cv::circle(img, m.to_px(p.x_m, p.y_m), 4, kWarningBgr, cv::FILLED);
  }
  for (const PathSample& p : r.violation_points) {
    cv::circle(img, m.to_px(p.x_m, p.y_m), 4, kViolationBgr, cv::FILLED);
  }
  // Time stamps: every 10 s on one lap; on a longer run one per lap's worth of 10 s stamps,
  // so a 15-lap hour carries as many labels as a single lap.
  const double every_s = 10.0 * track.laps();
  double next = every_s;
  for (const PathSample& p : r.path) {
    if (p.t_s + 1e-9 < next) continue;
    const cv::Point c = m.to_px(p.x_m, p.y_m);
    cv::circle(img, c, 3, kTextBgr, cv::FILLED);
    cv::putText(img, std::to_string(static_cast<int>(next)) + " s", c + cv::Point(5, -5),
                cv::FONT_HERSHEY_SIMPLEX, 0.4, kTextBgr, 1, cv::LINE_AA);
    next += every_s;
  }
}

// A bar of a round length up to a quarter of the picture's width, bottom left.
void draw_scale_bar(const Mapping& m, cv::Mat& img) {
  const double target_m = img.cols / 4.0 / m.scale;
  const double decade_m = std::pow(10.0, std::floor(std::log10(target_m)));
  double bar_m = decade_m;  // the largest 1, 2 or 5 x 10^k within the target
  for (const double step : {2.0, 5.0}) {
    if (decade_m * step <= target_m) bar_m = decade_m * step;
  }
  const int length_px = static_cast<int>(std::lround(bar_m * m.scale));
  const cv::Point left(12, img.rows - 14);
  const cv::Point right = left + cv::Point(length_px, 0);
  cv::line(img, left, right, kTextBgr, 2);
  cv::line(img, left - cv::Point(0, 5), left + cv::Point(0, 5), kTextBgr, 2);
  cv::line(img, right - cv::Point(0, 5), right + cv::Point(0, 5), kTextBgr, 2);
  char text[32];
  std::snprintf(text, sizeof text, bar_m >= 1.0 ? "%.0f m" : "%.1f m", bar_m);
  cv::putText(img, text, left + cv::Point(0, -8), cv::FONT_HERSHEY_SIMPLEX, 0.45, kTextBgr, 1,
              cv::LINE_AA);
}

// What each mark means, bottom left above the scale bar.
void draw_legend(const Track& track, cv::Mat& img) {
  struct Entry {
    const char* text;
    cv::Scalar bgr;
    bool dot;
  };
  const Entry entries[] = {{track.laps() > 1 ? "path (hue: lap)" : "path", kPathBgr, false},
                           {"right foot", kRightFootBgr, false},
                           {"left foot", kLeftFootBgr, false},
                           {"over 0.30 m", kWarningBgr, true},
                           {"over 0.50 m (off)", kViolationBgr, true},
                           {"start", kStartBgr, true}};
  const int width_px = 150, row_px = 16;
  const cv::Point origin(14, img.rows - 44 - row_px * static_cast<int>(std::size(entries)));
  cv::rectangle(img, origin - cv::Point(6, 12),
                origin + cv::Point(width_px, row_px * static_cast<int>(std::size(entries)) - 4),
                cv::Scalar(255, 255, 255), cv::FILLED);
  for (std::size_t k = 0; k < std::size(entries); ++k) {
    const cv::Point at = origin + cv::Point(0, static_cast<int>(k) * row_px);
    if (entries[k].dot) {
      cv::circle(img, at + cv::Point(8, -4), 4, entries[k].bgr, cv::FILLED);
    } else {
      cv::line(img, at + cv::Point(0, -4), at + cv::Point(16, -4), entries[k].bgr, 2);
    }
    cv::putText(img, entries[k].text, at + cv::Point(24, 0), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                kTextBgr, 1, cv::LINE_AA);
  }
}

void draw_caption(const Track& track, const char* state, double t_s, double along_m,
                  double deviation_m, int falls, cv::Mat& img) {
  char text[200];
  std::snprintf(text, sizeof text, "%s  %s  t %.1f s  along %.2f m  %s %.2f m  falls %d",
                track.name().c_str(), state, t_s, along_m,
                std::strcmp(state, "walking") == 0 ? "dev" : "max dev", deviation_m, falls);
  cv::putText(img, text, cv::Point(8, 18), cv::FONT_HERSHEY_SIMPLEX, 0.5, kTextBgr, 1, cv::LINE_AA);
}

// The track, the run and the legend, about `size_px` on the longer side.
cv::Mat draw_scene(const Track& track, const MarathonResult& result, int size_px) {
  cv::Size canvas;
  const Mapping m = fit(track, size_px, canvas);
  cv::Mat img(canvas, CV_8UC3, floor_bgr(track));
  draw_track(track, m, img);
  draw_run(track, result, m, img);
  draw_scale_bar(m, img);
  draw_legend(track, img);
  return img;
}

// A run that did not finish: a magnified view of where it ended (lost, fallen, stopped or out
// of time), bottom right, so the spot stays readable on a long course.
void draw_inset(const Track& track, const MarathonResult& result, cv::Mat& img) {
  if (result.finished || result.path.empty()) return;
  constexpr double kSideM = 2.4;
  const int side_px = std::min(img.cols, img.rows) * 2 / 5;
  if (side_px < 60) return;
  const PathSample& last = result.path.back();
  Mapping m;
  m.scale = side_px / kSideM;
  m.x0 = last.x_m - kSideM / 2.0;
  m.y1 = last.y_m + kSideM / 2.0;
  cv::Mat inset(side_px, side_px, CV_8UC3, floor_bgr(track));
  draw_track(track, m, inset);
  draw_run(track, result, m, inset);
  cv::drawMarker(inset, m.to_px(last.x_m, last.y_m), kViolationBgr, cv::MARKER_CROSS, 18, 2);
  draw_scale_bar(m, inset);
  const std::string label = result.falls > 0 ? "fell here" : "end: " + result.end_mode;
  cv::putText(inset, label, cv::Point(6, 16), cv::FONT_HERSHEY_SIMPLEX, 0.4, kTextBgr, 1,
              cv::LINE_AA);
  cv::rectangle(inset, cv::Rect(0, 0, side_px, side_px), kTextBgr, 2);
  inset.copyTo(img(cv::Rect(img.cols - side_px - 8, img.rows - side_px - 8, side_px, side_px)));
}

}  // namespace

cv::Mat draw_top_view(const Track& track, const MarathonResult& result, int size_px) {
  cv::Mat img = draw_scene(track, result, size_px);
  draw_caption(track, result.finished ? "finished" : "not finished", result.time_s,
               result.distance_m, result.max_deviation_m, result.falls, img);
  draw_inset(track, result, img);
  return img;
}

cv::Mat draw_track_view(const Track& track, int size_px) {
  cv::Mat img = draw_scene(track, MarathonResult{}, size_px);
  char text[200];
  std::snprintf(text, sizeof text, "%s  %.2f m  %zu markers  laws %s", track.name().c_str(),
                track.length_m(), track.markers().size(),
                track.check_laws().ok() ? "ok" : "breached");
  cv::putText(img, text, cv::Point(8, 18), cv::FONT_HERSHEY_SIMPLEX, 0.5, kTextBgr, 1, cv::LINE_AA);
  return img;
}

void write_png(const std::string& path, const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".png", image, bytes)) throw host::Error(path + ": PNG encoding failed");
  host::write_file_atomically(path, std::string(bytes.begin(), bytes.end()));
}

VideoRecorder::VideoRecorder(const std::string& path, const Track& track,
                             const vision::CameraIntrinsics& camera, const cv::Mat& first_view)
    : path_(path),
      track_(&track),
      half_(camera.width_px * 2, camera.height_px * 2),
      last_view_(first_view) {
  if (path_.empty()) return;
  if (last_view_.empty()) throw host::Error(path_ + ": the video needs a first camera view");
  file_ = std::make_unique<host::PendingFile>(path_);
  (void)file_->close();  // the writer opens the temporary by name
  writer_.open(file_->temporary_path(), cv::CAP_OPENCV_MJPEG,
               cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0,
               cv::Size(half_.width * 2, half_.height));
  if (!writer_.isOpened()) throw host::Error(path_ + ": cannot open for video writing");
}

void VideoRecorder::add(const VideoInstant& now, const MarathonResult& so_far,
                        const cv::Mat& camera_rgb) {
  if (!enabled() || now.t_s < next_frame_s_) return;
  next_frame_s_ += 0.1;
  if (!camera_rgb.empty()) last_view_ = camera_rgb;
  cv::Mat top = draw_scene(*track_, so_far, std::max(half_.width, half_.height));
  draw_caption(*track_, "walking", now.t_s, now.along_m, now.deviation_m, so_far.falls, top);
  cv::Mat frame(half_.height, half_.width * 2, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::resize(top, top, half_);
  top.copyTo(frame(cv::Rect(0, 0, half_.width, half_.height)));
  cv::Mat bgr;
  cv::cvtColor(last_view_, bgr, cv::COLOR_RGB2BGR);
  cv::resize(bgr, bgr, half_, 0, 0, cv::INTER_NEAREST);
  bgr.copyTo(frame(cv::Rect(half_.width, 0, half_.width, half_.height)));
  writer_.write(frame);
}

void VideoRecorder::finish() {
  if (!enabled()) return;
  writer_.release();
  file_->commit();
}

}  // namespace stride::sim
