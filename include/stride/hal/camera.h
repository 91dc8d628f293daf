// HAL: the head camera (V4L2 webcam on the robot, the rendered view in the simulator).
#pragma once

#include <cstddef>
#include <cstdint>

#include "stride/status.h"

namespace stride::hal {

enum class PixelFormat : std::uint8_t { kRgb24, kBgr24, kYuyv };

/// Bytes per row of a packed frame of this format and width.
constexpr std::size_t row_bytes(PixelFormat format, std::size_t width) {
  return format == PixelFormat::kYuyv ? width * 2 : width * 3;
}

/// A frame in caller-owned memory.
struct FrameBuffer {
  std::uint8_t* data = nullptr;
  std::size_t capacity_bytes = 0;
  std::uint16_t width = 0;
  std::uint16_t height = 0;
  PixelFormat format = PixelFormat::kRgb24;
  std::uint64_t timestamp_us = 0;
};

class Camera {
 public:
  virtual ~Camera() = default;

  /// Grabs the next frame into `frame.data` (at most `frame.capacity_bytes`) and fills in its
  /// size, format and time. kCapacityExceeded when the buffer is too small; the frame is untouched.
  virtual Status grab(FrameBuffer& frame) = 0;
};

}  // namespace stride::hal
