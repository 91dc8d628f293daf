# The HAL's allocation-free core part, a leaf on math: the device interfaces, the C3024 frame
# codec, CRC-16, both link protocols and the C3024 ServoBus, written against hal::SerialPort
# and hal::Clock (no OS calls).
stride_add_core_part(hal
  SOURCES
    c3024/crc16.cpp
    c3024/frame.cpp
    c3024/messages.cpp
    c3024/link_config.cpp
    c3024/streaming_link.cpp
    c3024/motion_code_link.cpp
    c3024/c3024_bus.cpp
    gyro.cpp)

# The Linux back-ends (termios, V4L2, CLOCK_MONOTONIC) are a sibling library, not part of
# stride_core: the core stays free of OS calls, and these need libc only, so they build with the
# core's flags in every tree, the ARM cross trees included.
add_subdirectory(linux)
