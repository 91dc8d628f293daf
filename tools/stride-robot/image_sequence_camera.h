// A hal::Camera that plays recorded or rendered frames from files, in name order, one frame per
// grab: for bench-top runs of stride-robot without the webcam and for its tests. Binary PPM (P6)
// is read here, in every build (the ARM ones too); PNG and JPEG go through OpenCV where the build
// has it (the host build: STRIDE_ROBOT_WITH_OPENCV).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "stride/hal/camera.h"

namespace stride::robot {

/// One decoded frame: 8-bit RGB, row-major, no padding.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
};

/// Parses a binary PPM (P6, maxval 255, '#' comments allowed in the header). `where` names the
/// file in errors. Throws host::Error ("WHERE: not a binary PPM (...)").
RgbImage parse_ppm(const std::string& bytes, const std::string& where);

/// A frame as binary PPM (P6) bytes: RGB24 and BGR24 as they are, YUYV converted (the core's
/// vision::yuv_to_rgb), so a recorded run plays back through --images.
std::string encode_ppm(const hal::FrameBuffer& frame);

/// Loads one frame file: .ppm always; .png/.jpg/.jpeg when the build has OpenCV.
RgbImage load_frame(const std::string& path);

/// The frame files a source names: one file, a directory (its .ppm/.png/.jpg/.jpeg files,
/// sorted by name) or a glob pattern ("frames/*.ppm", sorted). Throws Error naming `flag` when
/// nothing matches.
std::vector<std::string> list_frames(const std::string& source, const std::string& flag);

class ImageSequenceCamera final : public hal::Camera {
 public:
  /// Largest number of frames loaded (each is held decoded in memory).
  static constexpr std::size_t kMaxFrames = 5000;

  /// Loads every frame of `source` up front, so a bad file is reported before the robot moves.
  /// All frames must have one size, at most config::kMaxImageWidth x kMaxImageHeight. `loop`:
  /// start again after the last frame. Throws Error naming `flag` or the file.
  ImageSequenceCamera(const std::string& source, bool loop, const std::string& flag);

  /// Copies the next frame (RGB24) into `frame`. kCapacityExceeded if it does not fit;
  /// kIoError once the sequence is over (without `loop`). The frame is untouched on failure.
  Status grab(hal::FrameBuffer& frame) override;

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t frame_count() const { return frames_.size(); }
  /// Frames handed out so far (counting repeats when looping).
  std::size_t grabbed() const { return grabbed_; }
  /// Every frame has been handed out and the sequence does not loop.
  bool exhausted() const { return !loop_ && next_ >= frames_.size(); }

 private:
  std::vector<RgbImage> frames_;
  bool loop_ = false;
  std::size_t next_ = 0;
  std::size_t grabbed_ = 0;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace stride::robot
