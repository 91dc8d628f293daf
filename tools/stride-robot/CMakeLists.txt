# stride-robot: the on-robot marathon loop (docs/robot.md). Host tree: linked with stride_host
# (OpenCV reads PNG/JPEG frames) and tested against the emulator (tests/hal). Cross trees
# (cmake -DSTRIDE_BUILD_ROBOT=ON, make cross): the config loaders of tools/common are compiled in
# from source against the ARM sysroot of scripts/cross-sysroot.sh (no OpenCV there: PPM frames),
# with or without LCM (STRIDE_WITH_LCM).
set(robot_sources main.cpp robot_run.cpp image_sequence_camera.cpp robot_telemetry.cpp)
if(TARGET stride_host)
  add_executable(stride-robot ${robot_sources})
  target_link_libraries(stride-robot PRIVATE stride_c3024_host stride_hal_linux stride_host
                                             stride_warnings)
  target_compile_definitions(stride-robot PRIVATE STRIDE_ROBOT_WITH_LCM=1
                                                  STRIDE_ROBOT_WITH_OPENCV=1)
  return()
endif()

set(common ${PROJECT_SOURCE_DIR}/tools/common)
set(emu ${PROJECT_SOURCE_DIR}/tools/stride-servo-emu)
set(support_sources
  ${common}/cli.cpp ${common}/file_io.cpp ${common}/camera_config.cpp ${common}/color_config.cpp
  ${common}/motion_library.cpp ${common}/robot_model_urdf.cpp ${common}/marathon_setup.cpp
  ${emu}/c3024_config.cpp)
set(with_lcm 0)
if(STRIDE_WITH_LCM)
  list(APPEND support_sources ${common}/telemetry.cpp ${common}/marathon_telemetry.cpp)
  set(with_lcm 1)
endif()
add_executable(stride-robot ${robot_sources} ${support_sources})
target_include_directories(stride-robot PRIVATE ${common} ${emu})
target_link_libraries(stride-robot PRIVATE stride_core stride_hal_linux yaml-cpp
                                           nlohmann_json::nlohmann_json CLI11::CLI11
                                           PkgConfig::URDFDOM stride_warnings)
if(STRIDE_WITH_LCM)
  target_link_libraries(stride-robot PRIVATE stride_lcm_types)
endif()
# 64-bit file offsets (readdir on big file systems, long logs); the C++ runtime linked in, so
# the board needs only its C library (and liblcm1 + GLib, urdfdom's model parser with TinyXML and
# console_bridge: docs/robot.md).
target_compile_definitions(stride-robot PRIVATE STRIDE_ROBOT_WITH_LCM=${with_lcm}
                                                STRIDE_ROBOT_WITH_OPENCV=0 _FILE_OFFSET_BITS=64)
target_link_options(stride-robot PRIVATE -static-libstdc++ -static-libgcc)
# No build-tree RPATH into the sysroot: on the board the libraries are the system's.
set_target_properties(stride-robot PROPERTIES SKIP_BUILD_RPATH ON)
