# stride_host: code every host tool and the simulator share (CLI errors and JSON output, config
# and file I/O). Each source file here is one module with its header beside it.
file(GLOB host_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(stride_host STATIC ${host_sources})
target_include_directories(stride_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stride_host PUBLIC stride_core stride_opencv yaml-cpp
                                         nlohmann_json::nlohmann_json CLI11::CLI11
                                         PkgConfig::URDFDOM
                                  PRIVATE stride_warnings)
# telemetry.cpp encodes the LCM types generated in lcm/.
target_link_libraries(stride_host PUBLIC stride_lcm_types)
