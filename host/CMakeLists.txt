# stride_host: the host library that wraps the core for the tools and the simulator: config
# loaders (colour, camera, C3024 link), motion-library I/O, robot-model reading, marathon setup,
# telemetry, and the tools' shared CLI and file helpers. Headers in include/stride/host/.
#
# The ARM cross trees build it too, for stride-robot (cmake/StrideRobotCross.cmake): there it
# has no OpenCV (frames are PPM) and LCM only with STRIDE_WITH_LCM.
set(host_sources
  cli.cpp data_dir.cpp file_io.cpp camera_config.cpp color_config.cpp c3024_config.cpp
  motion_library.cpp robot_model_urdf.cpp urdf_reader.cpp marathon_setup.cpp marathon_params.cpp
  servo_file.cpp joint_map.cpp robot_defaults.cpp marker_finder.cpp)
set(host_lcm_sources telemetry.cpp marathon_telemetry.cpp)
set(host_opencv_sources image_io.cpp auto_calibrate.cpp)

if(CMAKE_CROSSCOMPILING)
  set(host_with_lcm ${STRIDE_WITH_LCM})
  set(host_with_opencv OFF)
else()
  set(host_with_lcm ON)
  set(host_with_opencv ON)
endif()
if(host_with_lcm)
  list(APPEND host_sources ${host_lcm_sources})
endif()
if(host_with_opencv)
  list(APPEND host_sources ${host_opencv_sources})
endif()

add_library(stride_host STATIC ${host_sources})
target_include_directories(stride_host PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(stride_host PUBLIC stride_core yaml-cpp nlohmann_json::nlohmann_json
                                         CLI11::CLI11 PkgConfig::URDFDOM
                                  PRIVATE $<BUILD_INTERFACE:stride_warnings>)
if(host_with_lcm)
  target_link_libraries(stride_host PUBLIC stride_lcm_types)
endif()
if(host_with_opencv)
  target_link_libraries(stride_host PUBLIC stride_opencv)
endif()
# The tools' --version (cli.cpp).
target_compile_definitions(stride_host PRIVATE STRIDE_VERSION="${PROJECT_VERSION}")
# The data a build tree's tools default to (data_dir.cpp; an install finds its own).
target_compile_definitions(stride_host PRIVATE STRIDE_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# Installed as stride::host in host trees (cmake/StrideInstall.cmake exports it); the cross trees
# install the core only.
if(NOT STRIDE_CORE_ONLY)
  set_target_properties(stride_host PROPERTIES EXPORT_NAME host)
  install(TARGETS stride_host EXPORT strideHostTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/stride/host DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/stride)
endif()
