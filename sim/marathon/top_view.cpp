#include "marathon/top_view.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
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

void draw_run(const MarathonResult& r, const Mapping& m, cv::Mat& img) {
  for (const Footprint& f : r.footprints) {
    const cv::Point c = m.to_px(f.x_m, f.y_m);
    const cv::Size2f size(static_cast<float>(0.10 * m.scale), static_cast<float>(0.064 * m.scale));
    const cv::RotatedRect foot(c, size, static_cast<float>(-f.yaw_rad * 180.0 / M_PI));
    cv::Point2f corners[4];
    foot.points(corners);
    for (int k = 0; k < 4; ++k) {
      cv::line(img, corners[k], corners[(k + 1) % 4],
               f.right ? cv::Scalar(200, 120, 60) : cv::Scalar(60, 120, 200), 1, cv::LINE_AA);
    }
  }
  std::vector<cv::Point> path;
  for (const PathSample& p : r.path) path.push_back(m.to_px(p.x_m, p.y_m));
  if (path.size() > 1) cv::polylines(img, path, false, cv::Scalar(30, 30, 30), 2, cv::LINE_AA);
  for (const PathSample& p : r.warning_points) {
    cv::circle(img, m.to_px(p.x_m, p.y_m), 4, cv::Scalar(0, 200, 255), cv::FILLED);
  }
  for (const PathSample& p : r.violation_points) {
    cv::circle(img, m.to_px(p.x_m, p.y_m), 4, cv::Scalar(0, 0, 230), cv::FILLED);
  }
  // Time stamps every 10 s along the path.
  double next = 10.0;
  for (const PathSample& p : r.path) {
    if (p.t_s + 1e-9 < next) continue;
    const cv::Point c = m.to_px(p.x_m, p.y_m);
    cv::circle(img, c, 3, cv::Scalar(0, 0, 0), cv::FILLED);
    cv::putText(img, std::to_string(static_cast<int>(next)) + " s", c + cv::Point(5, -5),
                cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    next += 10.0;
  }
}

void draw_caption(const Track& track, const MarathonResult& r, cv::Mat& img) {
  char text[200];
  std::snprintf(text, sizeof text, "%s  %s  t %.1f s  along %.2f m  max dev %.2f m  falls %d",
                track.name().c_str(), r.finished ? "finished" : "not finished", r.time_s,
                r.distance_m, r.max_deviation_m, r.falls);
  cv::putText(img, text, cv::Point(8, 18), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
}

}  // namespace

cv::Mat draw_top_view(const Track& track, const MarathonResult& result, int size_px) {
  cv::Size canvas;
  const Mapping m = fit(track, size_px, canvas);
  cv::Mat img(canvas, CV_8UC3,
              cv::Scalar(track.floor_rgb()[2], track.floor_rgb()[1], track.floor_rgb()[0]));
  draw_track(track, m, img);
  draw_run(result, m, img);
  draw_caption(track, result, img);
  return img;
}

void write_png(const std::string& path, const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".png", image, bytes)) throw host::Error(path + ": PNG encoding failed");
  host::write_file_atomically(path, std::string(bytes.begin(), bytes.end()));
}

VideoRecorder::VideoRecorder(const std::string& path, const Track& track,
                             const vision::CameraIntrinsics& camera)
    : path_(path), track_(&track), half_(camera.width_px * 2, camera.height_px * 2) {
  if (path_.empty()) return;
  writer_.open(path_, cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0,
               cv::Size(half_.width * 2, half_.height));
  if (!writer_.isOpened()) throw host::Error(path_ + ": cannot open for video writing");
}

void VideoRecorder::add(double t_s, const MarathonResult& so_far, const cv::Mat& camera_rgb) {
  if (!enabled() || t_s < next_frame_s_) return;
  next_frame_s_ += 0.1;
  cv::Mat top = draw_top_view(*track_, so_far, std::max(half_.width, half_.height));
  cv::Mat frame(half_.height, half_.width * 2, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::resize(top, top, half_);
  top.copyTo(frame(cv::Rect(0, 0, half_.width, half_.height)));
  if (!camera_rgb.empty()) {
    cv::Mat bgr;
    cv::cvtColor(camera_rgb, bgr, cv::COLOR_RGB2BGR);
    cv::resize(bgr, bgr, half_, 0, 0, cv::INTER_NEAREST);
    bgr.copyTo(frame(cv::Rect(half_.width, 0, half_.width, half_.height)));
  }
  writer_.write(frame);
}

}  // namespace stride::sim
