# HAL tests. Core ones (codec, links over a fake port) also run on armel under qemu; the ones
# using a pty, the emulator or V4L2 are host-only.
stride_add_test(crc16_test SOURCES crc16_test.cpp LIBS stride_hal)
stride_add_test(frame_test SOURCES frame_test.cpp LIBS stride_hal)
stride_add_test(messages_test SOURCES messages_test.cpp LIBS stride_hal)
stride_add_test(streaming_link_test SOURCES streaming_link_test.cpp LIBS stride_hal)
stride_add_test(motion_code_link_test SOURCES motion_code_link_test.cpp LIBS stride_hal)
stride_add_test(gyro_test SOURCES gyro_test.cpp LIBS stride_hal)

# stride_hal_linux keeps the core's promises too: the same symbol gate on its archive.
add_test(NAME hal_linux_symbols_no_heap_no_exceptions
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-core-symbols.sh ${CMAKE_NM}
                 $<TARGET_FILE:stride_hal_linux>)
set_tests_properties(hal_linux_symbols_no_heap_no_exceptions PROPERTIES LABELS "core;gate")
stride_add_test(v4l2_camera_test SOURCES v4l2_camera_test.cpp LIBS stride_hal_linux)
stride_add_test(termios_serial_port_test SOURCES termios_serial_port_test.cpp
                LIBS stride_hal_linux)
stride_add_test(iio_gyro_test SOURCES iio_gyro_test.cpp LIBS stride_hal_linux)
# The termios back-end and the C3024 links against the emulator on a real pty (host only).
stride_add_test(c3024_pty_test SOURCES c3024_pty_test.cpp
                LIBS stride_hal_linux stride_c3024_emulator stride_host HOST_ONLY TIMEOUT 60)
stride_add_test(c3024_config_test SOURCES c3024_config_test.cpp LIBS stride_host HOST_ONLY)
# stride-robot run as a child process against the in-process emulator, on rendered frames.
stride_add_test(stride_robot_test SOURCES stride_robot_test.cpp
                LIBS stride_c3024_emulator stride_host stride_lcm_types nlohmann_json::nlohmann_json
                HOST_ONLY TIMEOUT 90)
if(TARGET stride_robot_test)
  target_compile_definitions(stride_robot_test PRIVATE
                             STRIDE_ROBOT_BIN="$<TARGET_FILE:stride-robot>")
  add_dependencies(stride_robot_test stride-robot)
endif()
# stride-robot's image-sequence camera (its source compiled in; PNG through OpenCV).
stride_add_test(image_sequence_camera_test
                SOURCES image_sequence_camera_test.cpp
                        ${PROJECT_SOURCE_DIR}/tools/stride-robot/image_sequence_camera.cpp
                LIBS stride_host HOST_ONLY)
if(TARGET image_sequence_camera_test)
  target_include_directories(image_sequence_camera_test PRIVATE
                             ${PROJECT_SOURCE_DIR}/tools/stride-robot)
  target_compile_definitions(image_sequence_camera_test PRIVATE STRIDE_ROBOT_WITH_OPENCV=1)
endif()
# Cross trees with stride-robot (make cross): the ARM binary under qemu-arm with the sysroot's
# libraries, a pty standing in for the board: it loads every config and gives its one-line errors.
if(CMAKE_CROSSCOMPILING AND TARGET stride-robot)
  add_test(NAME stride_robot_cross_smoke
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/stride_robot_cross_smoke.py
                   /usr/bin/qemu-arm
                   ${STRIDE_CROSS_TRIPLE} ${STRIDE_SYSROOT} $<TARGET_FILE:stride-robot>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(stride_robot_cross_smoke PROPERTIES LABELS "robot" TIMEOUT 120)
endif()
