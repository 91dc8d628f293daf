// Linux back-end of hal::Gyro: the z channel of an IIO gyro (the MPU-6050's inv_mpu6050 driver,
// and any other that offers in_anglvel_*), read from sysfs:
//   DEVICE/in_anglvel_z_raw     the latest sample, integer counts
//   DEVICE/in_anglvel_scale     rad/s per count (or in_anglvel_z_scale)
//   DEVICE/in_anglvel_z_offset  counts added before scaling (optional; 0 when absent)
// with DEVICE a directory such as /sys/bus/iio/devices/iio:device0. The chip's z axis points up
// the trunk. libc only, allocation-free.
#pragma once

#include <cstddef>

#include "stride/hal/gyro.h"

namespace stride::hal {

class IioGyro final : public Gyro {
 public:
  /// Never heap-allocated: a class-level delete keeps the deleting destructor off the heap.
  static void operator delete(void*, std::size_t) {}

  IioGyro() = default;
  ~IioGyro() override { close(); }
  IioGyro(const IioGyro&) = delete;
  IioGyro& operator=(const IioGyro&) = delete;

  /// Opens the device directory `device_dir` and reads its scale (and offset). kNotSupported
  /// when the directory has no in_anglvel_z_raw (no such device, or not a gyro: see
  /// last_errno()), kCorrupt for a scale or offset that is not a finite number,
  /// kInvalidArgument for a path too long. A device already open is closed first.
  Status open(const char* device_dir);

  /// Closes the device (no-op when closed).
  void close();

  bool is_open() const { return raw_fd_ >= 0; }
  /// rad/s per count, as the device's scale file says.
  float scale_rad_s() const { return scale_rad_s_; }
  /// errno of the last failed system call (0 if none).
  int last_errno() const { return last_errno_; }

  /// Reads in_anglvel_z_raw now: kIoError when closed or the read fails, kCorrupt when it is
  /// not an integer.
  Status read(YawRate& rate) override;

 private:
  int raw_fd_ = -1;
  float scale_rad_s_ = 0.0f;
  float offset_counts_ = 0.0f;
  int last_errno_ = 0;
};

}  // namespace stride::hal
