// What a marathon run shows a person: the top view (track, path of the centre of gravity,
// footprints, warning and violation points, time stamps) and, with --video, a side-by-side top
// view and camera view over time.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <string>

#include "marathon/marathon.h"
#include "stride/vision/camera_model.h"
#include "track/track.h"

namespace stride::sim {

/// Draws the top view of `result` on `track` (BGR, about `size_px` on its longer side).
cv::Mat draw_top_view(const Track& track, const MarathonResult& result, int size_px = 900);

/// Writes `image` as PNG to `path` atomically. Throws Error naming the path.
void write_png(const std::string& path, const cv::Mat& image);

/// An MJPEG AVI of the run: left the top view so far, right the last camera frame; 10 frames
/// per simulated second. Disabled (and free) when `path` is empty.
class VideoRecorder {
 public:
  VideoRecorder(const std::string& path, const Track& track,
                const vision::CameraIntrinsics& camera);
  bool enabled() const { return !path_.empty(); }
  /// Adds frames up to simulated time `t_s` (RGB camera frame; may be empty).
  void add(double t_s, const MarathonResult& so_far, const cv::Mat& camera_rgb);

 private:
  std::string path_;
  const Track* track_;
  cv::VideoWriter writer_;
  cv::Size half_;
  double next_frame_s_ = 0.0;
};

}  // namespace stride::sim
