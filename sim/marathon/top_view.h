// What a marathon run shows a person: the top view (track, path of the centre of gravity,
// footprints, warning and violation points, time stamps) and, with --video, a side-by-side top
// view and camera view over time.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <memory>
#include <string>

#include "stride/host/cli.h"

#include "marathon/marathon.h"
#include "stride/vision/camera_model.h"
#include "track/track.h"

namespace stride::sim {

/// Draws the top view of `result` on `track` (BGR, about `size_px` on its longer side).
cv::Mat draw_top_view(const Track& track, const MarathonResult& result, int size_px = 900);

/// Draws `track` alone (stride-sim track --picture): the scene, its name, length and law check.
cv::Mat draw_track_view(const Track& track, int size_px = 900);

/// Writes `image` as PNG to `path` atomically. Throws Error naming the path.
void write_png(const std::string& path, const cv::Mat& image);

/// The instant a video frame shows.
struct VideoInstant {
  double t_s = 0.0;          // since the start
  double along_m = 0.0;      // the referee's progress
  double deviation_m = 0.0;  // from the line, now
};

/// An MJPEG AVI (OpenCV's own MJPEG encoder, 10 frames per simulated second) of the run: left
/// the top view so far with this instant's time, distance and deviation, right the camera's
/// latest frame (`first_view` until the first look). Disabled (and free) when `path` is empty.
/// Written to a temporary beside `path` and renamed over it by finish(), so a run that fails
/// (even on a later input, such as a bad --lcm-url) leaves an earlier video as it was.
class VideoRecorder {
 public:
  VideoRecorder(const std::string& path, const Track& track, const vision::CameraIntrinsics& camera,
                const cv::Mat& first_view);
  bool enabled() const { return !path_.empty(); }
  /// Adds a frame when `now` reaches the next tenth of a second (RGB camera frame; empty: the
  /// last one again).
  void add(const VideoInstant& now, const MarathonResult& so_far, const cv::Mat& camera_rgb);
  /// Closes the video and puts it at its path. Throws Error naming the path on failure.
  void finish();

 private:
  std::string path_;
  const Track* track_;
  std::unique_ptr<host::PendingFile> file_;
  cv::VideoWriter writer_;
  cv::Size half_;
  cv::Mat last_view_;
  double next_frame_s_ = 0.0;
};

}  // namespace stride::sim
