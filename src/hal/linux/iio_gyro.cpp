#include "stride/hal/linux/iio_gyro.h"

#include <errno.h>
#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace stride::hal {
namespace {

// Longest device directory plus attribute name (sysfs paths are far shorter).
constexpr std::size_t kPathBytes = 256;
// Longest attribute text read: a number and its newline.
constexpr std::size_t kValueBytes = 32;

// DEVICE/NAME into `path`; false when it does not fit.
bool attribute_path(const char* device_dir, const char* name, char (&path)[kPathBytes]) {
  const int n = std::snprintf(path, kPathBytes, "%s/%s", device_dir, name);
  return n > 0 && static_cast<std::size_t>(n) < kPathBytes;
}

// The text of an open attribute from its start, NUL-terminated; -1 on a failed read.
ssize_t read_text(int fd, char (&text)[kValueBytes]) {
  const ssize_t n = ::pread(fd, text, kValueBytes - 1, 0);
  if (n >= 0) text[n] = '\0';
  return n;
}

// The whole text is one number and an optional newline.
bool parse_float(const char* text, float& value) {
  char* end = nullptr;
  const float v = std::strtof(text, &end);
  if (end == text || (*end != '\0' && !(*end == '\n' && end[1] == '\0')) || !std::isfinite(v)) {
    return false;
  }
  value = v;
  return true;
}

bool parse_integer(const char* text, long& value) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text, &end, 10);
  if (end == text || errno != 0 || (*end != '\0' && !(*end == '\n' && end[1] == '\0'))) {
    return false;
  }
  value = v;
  return true;
}

enum class Attribute { kRead, kAbsent, kFailed };

// Reads DEVICE/NAME as a number into `value`.
Attribute read_attribute(const char* device_dir, const char* name, float& value, int& error) {
  char path[kPathBytes];
  if (!attribute_path(device_dir, name, path)) return Attribute::kFailed;
  const int fd = ::open(path, O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    error = errno;
    return Attribute::kAbsent;
  }
  char text[kValueBytes];
  const ssize_t n = read_text(fd, text);
  if (n < 0) error = errno;
  ::close(fd);
  return n >= 0 && parse_float(text, value) ? Attribute::kRead : Attribute::kFailed;
}

}  // namespace

Status IioGyro::open(const char* device_dir) {
  close();
  last_errno_ = 0;
  char path[kPathBytes];
  if (device_dir == nullptr || !attribute_path(device_dir, "in_anglvel_z_raw", path)) {
    return report_error(Status::kInvalidArgument, "IioGyro::open: device path");
  }
  const int fd = ::open(path, O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    last_errno_ = errno;
    return report_error(Status::kNotSupported, "IioGyro::open: no in_anglvel_z_raw");
  }
  // The scale is shared by the axes or given per axis, depending on the driver.
  float scale = 0.0f;
  Attribute got = read_attribute(device_dir, "in_anglvel_scale", scale, last_errno_);
  if (got == Attribute::kAbsent) {
    got = read_attribute(device_dir, "in_anglvel_z_scale", scale, last_errno_);
  }
  float offset = 0.0f;
  const Attribute got_offset =
      read_attribute(device_dir, "in_anglvel_z_offset", offset, last_errno_);
  if (got != Attribute::kRead || !(scale > 0.0f) || got_offset == Attribute::kFailed) {
    ::close(fd);
    return report_error(got == Attribute::kAbsent ? Status::kNotSupported : Status::kCorrupt,
                        "IioGyro::open: in_anglvel_scale or in_anglvel_z_offset");
  }
  last_errno_ = 0;
  raw_fd_ = fd;
  scale_rad_s_ = scale;
  offset_counts_ = got_offset == Attribute::kRead ? offset : 0.0f;
  return Status::kOk;
}

void IioGyro::close() {
  if (raw_fd_ >= 0) ::close(raw_fd_);
  raw_fd_ = -1;
}

Status IioGyro::read(YawRate& rate) {
  if (raw_fd_ < 0) return report_error(Status::kIoError, "IioGyro::read: not open");
  char text[kValueBytes];
  if (read_text(raw_fd_, text) < 0) {
    last_errno_ = errno;
    return report_error(Status::kIoError, "IioGyro::read: in_anglvel_z_raw");
  }
  long counts = 0;
  if (!parse_integer(text, counts)) {
    return report_error(Status::kCorrupt, "IioGyro::read: in_anglvel_z_raw not an integer");
  }
  rate.rate_rad_s = (static_cast<float>(counts) + offset_counts_) * scale_rad_s_;
  return Status::kOk;
}

}  // namespace stride::hal
