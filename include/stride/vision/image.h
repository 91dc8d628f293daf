// A read-only view of a camera frame in one of the packed formats the vision reads directly.
#pragma once

#include <cstdint>

#include "stride/status.h"

namespace stride::vision {

/// Packed pixel layouts. YUYV is 4:2:2 (Y0 U Y1 V per two pixels), what UVC webcams deliver.
enum class PixelFormat : std::uint8_t { kRgb24, kBgr24, kYuyv };

/// Bytes per pixel on average: 3 for RGB24/BGR24, 2 for YUYV.
constexpr int bytes_per_pixel(PixelFormat format) { return format == PixelFormat::kYuyv ? 2 : 3; }

/// A frame owned by the caller: `height_px` rows of `stride_bytes` each.
struct ImageView {
  const std::uint8_t* data = nullptr;
  int width_px = 0;
  int height_px = 0;
  int stride_bytes = 0;
  PixelFormat format = PixelFormat::kRgb24;
};

/// A one-byte-per-pixel membership image (non-zero = inside), e.g. one colour's grow mask.
struct MaskView {
  const std::uint8_t* data = nullptr;
  int width_px = 0;
  int height_px = 0;
  int stride_bytes = 0;
  /// True when (x, y) lies inside the image and its byte is non-zero.
  bool at(int x, int y) const {
    return x >= 0 && y >= 0 && x < width_px && y < height_px &&
           data[static_cast<long>(y) * stride_bytes + x] != 0;
  }
};

/// kOk when `image` is usable by the vision: data set, size within the core's capacities
/// (config::kMaxImageWidth x kMaxImageHeight), even width for YUYV, stride large enough.
Status validate(const ImageView& image);

}  // namespace stride::vision
