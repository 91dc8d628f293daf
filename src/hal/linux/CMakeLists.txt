# stride_hal_linux: termios serial port, V4L2 camera, monotonic clock, IIO gyro. libc only, no
# heap, no exceptions (the core's flags and the same symbol gate, tests/hal), built in cross
# trees too.
add_library(stride_hal_linux STATIC
  termios_serial_port.cpp
  v4l2_camera.cpp
  monotonic_clock.cpp
  iio_gyro.cpp)
target_link_libraries(stride_hal_linux PUBLIC stride_core_interface PRIVATE stride_core_flags)
