// Linux back-end of hal::Camera: a V4L2 capture device (the robot's USB webcam) streaming YUYV
// through mmap'ed driver buffers. libc only, allocation-free: grab() copies the newest frame
// into the caller's buffer and hands the driver buffer straight back.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "stride/config.h"
#include "stride/hal/camera.h"

namespace stride::hal {

class V4l2Camera final : public Camera {
 public:
  /// Driver buffers requested for streaming.
  static constexpr std::size_t kBuffers = config::kV4l2Buffers;

  /// Never heap-allocated: a class-level delete keeps the deleting destructor off the heap.
  static void operator delete(void*, std::size_t) {}

  V4l2Camera() = default;
  ~V4l2Camera() override { close(); }
  V4l2Camera(const V4l2Camera&) = delete;
  V4l2Camera& operator=(const V4l2Camera&) = delete;

  /// Opens `device` (e.g. "/dev/video0"), asks for YUYV at width x height and starts mmap
  /// streaming. kIoError when the device is missing or fails (last_errno(), last_error()),
  /// kNotSupported when it is not a streaming capture device or will not deliver YUYV at that
  /// size. On failure nothing stays open.
  Status open(const char* device, std::uint16_t width, std::uint16_t height);

  /// Stops streaming, unmaps and closes (no-op when closed).
  void close();

  bool is_open() const { return fd_ >= 0; }

  /// Waits up to timeout_ms (default 1000) for a frame; kTimeout if none came.
  void set_timeout_ms(std::uint32_t timeout_ms) { timeout_ms_ = timeout_ms; }

  /// Grabs the next YUYV frame. kIoError if not open or the driver failed, kTimeout if no frame
  /// arrived in time, kCapacityExceeded if `frame.capacity_bytes` is too small.
  Status grab(FrameBuffer& frame) override;

  /// A static, human-readable reason for the last failure ("" if none).
  const char* last_error() const { return last_error_; }
  int last_errno() const { return last_errno_; }

  std::uint16_t width() const { return width_; }
  std::uint16_t height() const { return height_; }

 private:
  Status fail(Status status, const char* why, int error);

  int fd_ = -1;
  std::array<void*, kBuffers> maps_{};
  std::array<std::size_t, kBuffers> lengths_{};
  std::size_t mapped_ = 0;
  bool streaming_ = false;
  std::uint16_t width_ = 0;
  std::uint16_t height_ = 0;
  std::uint32_t bytes_per_line_ = 0;
  std::uint32_t timeout_ms_ = 1000;
  const char* last_error_ = "";
  int last_errno_ = 0;
};

}  // namespace stride::hal
