#include "stride/hal/linux/v4l2_camera.h"

#include <errno.h>
#include <fcntl.h>
#include <linux/videodev2.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstring>

namespace stride::hal {
namespace {

int xioctl(int fd, unsigned long request, void* arg) {
  int result = 0;
  do {
    result = ::ioctl(fd, request, arg);
  } while (result < 0 && errno == EINTR);
  return result;
}

}  // namespace

Status V4l2Camera::fail(Status status, const char* why, int error) {
  last_error_ = why;
  last_errno_ = error;
  close();
  return report_error(status, why);
}

Status V4l2Camera::open(const char* device, std::uint16_t width, std::uint16_t height) {
  close();
  last_error_ = "";
  last_errno_ = 0;
  const int fd = ::open(device, O_RDWR | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return fail(Status::kIoError, "V4l2Camera::open: cannot open device", errno);
  fd_ = fd;

  v4l2_capability caps{};
  if (xioctl(fd_, VIDIOC_QUERYCAP, &caps) < 0) {
    return fail(Status::kNotSupported, "V4l2Camera::open: not a V4L2 device", errno);
  }
  const std::uint32_t device_caps =
      (caps.capabilities & V4L2_CAP_DEVICE_CAPS) != 0 ? caps.device_caps : caps.capabilities;
  if ((device_caps & V4L2_CAP_VIDEO_CAPTURE) == 0) {
    return fail(Status::kNotSupported, "V4l2Camera::open: not a capture device", 0);
  }
  if ((device_caps & V4L2_CAP_STREAMING) == 0) {
    return fail(Status::kNotSupported, "V4l2Camera::open: no streaming I/O", 0);
  }

  v4l2_format format{};
  format.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  format.fmt.pix.width = width;
  format.fmt.pix.height = height;
  format.fmt.pix.pixelformat = V4L2_PIX_FMT_YUYV;
  format.fmt.pix.field = V4L2_FIELD_NONE;
  if (xioctl(fd_, VIDIOC_S_FMT, &format) < 0) {
    return fail(Status::kNotSupported, "V4l2Camera::open: VIDIOC_S_FMT refused", errno);
  }
  // Drivers adjust what they cannot do instead of failing: check what we got.
  if (format.fmt.pix.pixelformat != V4L2_PIX_FMT_YUYV) {
    return fail(Status::kNotSupported, "V4l2Camera::open: device does not deliver YUYV", 0);
  }
  if (format.fmt.pix.width != width || format.fmt.pix.height != height) {
    return fail(Status::kNotSupported, "V4l2Camera::open: device does not offer that size", 0);
  }
  bytes_per_line_ = format.fmt.pix.bytesperline != 0 ? format.fmt.pix.bytesperline
                                                     : static_cast<std::uint32_t>(width) * 2u;

  v4l2_requestbuffers request{};
  request.count = kBuffers;
  request.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  request.memory = V4L2_MEMORY_MMAP;
  if (xioctl(fd_, VIDIOC_REQBUFS, &request) < 0 || request.count < 2) {
    return fail(Status::kNotSupported, "V4l2Camera::open: mmap buffers refused", errno);
  }
  const std::size_t count = request.count < kBuffers ? request.count : kBuffers;
  for (std::size_t n = 0; n < count; ++n) {
    v4l2_buffer buffer{};
    buffer.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    buffer.memory = V4L2_MEMORY_MMAP;
    buffer.index = static_cast<std::uint32_t>(n);
    if (xioctl(fd_, VIDIOC_QUERYBUF, &buffer) < 0) {
      return fail(Status::kIoError, "V4l2Camera::open: VIDIOC_QUERYBUF", errno);
    }
    void* map = ::mmap(nullptr, buffer.length, PROT_READ | PROT_WRITE, MAP_SHARED, fd_,
                       static_cast<off_t>(buffer.m.offset));
    if (map == MAP_FAILED) return fail(Status::kIoError, "V4l2Camera::open: mmap", errno);
    maps_[n] = map;
    lengths_[n] = buffer.length;
    mapped_ = n + 1;
    if (xioctl(fd_, VIDIOC_QBUF, &buffer) < 0) {
      return fail(Status::kIoError, "V4l2Camera::open: VIDIOC_QBUF", errno);
    }
  }
  int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  if (xioctl(fd_, VIDIOC_STREAMON, &type) < 0) {
    return fail(Status::kIoError, "V4l2Camera::open: VIDIOC_STREAMON", errno);
  }
  streaming_ = true;
  width_ = width;
  height_ = height;
  return Status::kOk;
}

void V4l2Camera::close() {
  if (fd_ >= 0 && streaming_) {
    int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    xioctl(fd_, VIDIOC_STREAMOFF, &type);
  }
  streaming_ = false;
  for (std::size_t n = 0; n < mapped_; ++n) ::munmap(maps_[n], lengths_[n]);
  mapped_ = 0;
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

Status V4l2Camera::grab(FrameBuffer& frame) {
  if (fd_ < 0 || !streaming_) {
    last_error_ = "V4l2Camera::grab: camera not open";
    return report_error(Status::kIoError, last_error_);
  }
  const std::size_t row = row_bytes(PixelFormat::kYuyv, width_);
  const std::size_t needed = row * height_;
  if (frame.data == nullptr || frame.capacity_bytes < needed) {
    return report_error(Status::kCapacityExceeded, "V4l2Camera::grab: buffer too small");
  }
  pollfd pfd{fd_, POLLIN, 0};
  const int ready = ::poll(&pfd, 1, static_cast<int>(timeout_ms_));
  if (ready == 0) return report_error(Status::kTimeout, "V4l2Camera::grab: no frame in time");
  if (ready < 0) {
    last_errno_ = errno;
    return report_error(Status::kIoError, "V4l2Camera::grab: poll");
  }
  v4l2_buffer buffer{};
  buffer.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  buffer.memory = V4L2_MEMORY_MMAP;
  if (xioctl(fd_, VIDIOC_DQBUF, &buffer) < 0) {
    last_errno_ = errno;
    return report_error(Status::kIoError, "V4l2Camera::grab: VIDIOC_DQBUF");
  }
  Status status = Status::kOk;
  if (buffer.index >= mapped_ || buffer.bytesused < bytes_per_line_ * (height_ - 1u) + row) {
    status = report_error(Status::kCorrupt, "V4l2Camera::grab: short frame");
  } else {
    const auto* source = static_cast<const std::uint8_t*>(maps_[buffer.index]);
    for (std::size_t y = 0; y < height_; ++y) {
      std::memcpy(frame.data + y * row, source + y * bytes_per_line_, row);
    }
    frame.width = width_;
    frame.height = height_;
    frame.format = PixelFormat::kYuyv;
    frame.timestamp_us = static_cast<std::uint64_t>(buffer.timestamp.tv_sec) * 1000000u +
                         static_cast<std::uint64_t>(buffer.timestamp.tv_usec);
  }
  if (xioctl(fd_, VIDIOC_QBUF, &buffer) < 0 && status == Status::kOk) {
    last_errno_ = errno;
    status = report_error(Status::kIoError, "V4l2Camera::grab: VIDIOC_QBUF");
  }
  return status;
}

}  // namespace stride::hal
