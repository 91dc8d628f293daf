# stride-robot: the on-robot marathon loop (docs/robot.md). Host tree: tested against the C3024
# emulator (tests/hal), frames read through OpenCV. Cross trees (cmake -DSTRIDE_BUILD_ROBOT=ON,
# make cross): stride_host is built against the ARM sysroot of scripts/cross-sysroot.sh (no
# OpenCV there: PPM frames), with or without LCM (STRIDE_WITH_LCM).
add_executable(stride-robot main.cpp robot_run.cpp image_sequence_camera.cpp robot_telemetry.cpp)
target_link_libraries(stride-robot PRIVATE stride_host stride_hal_linux stride_warnings)
if(NOT CMAKE_CROSSCOMPILING)
  target_compile_definitions(stride-robot PRIVATE STRIDE_ROBOT_WITH_LCM=1
                                                  STRIDE_ROBOT_WITH_OPENCV=1)
  return()
endif()

set(with_lcm 0)
if(STRIDE_WITH_LCM)
  set(with_lcm 1)
endif()
# 64-bit file offsets (readdir on big file systems, long logs); the C++ runtime linked in, so
# the board needs only its C library (and liblcm1 + GLib, urdfdom's model parser with TinyXML and
# console_bridge: docs/robot.md).
target_compile_definitions(stride-robot PRIVATE STRIDE_ROBOT_WITH_LCM=${with_lcm}
                                                STRIDE_ROBOT_WITH_OPENCV=0 _FILE_OFFSET_BITS=64)
target_link_options(stride-robot PRIVATE -static-libstdc++ -static-libgcc)
# No build-tree RPATH into the sysroot: on the board the libraries are the system's.
set_target_properties(stride-robot PROPERTIES SKIP_BUILD_RPATH ON)
