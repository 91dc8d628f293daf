# stride-servo-emu and stride_c3024_host: the C3024 YAML loader and the board emulator (a pty
# with 24 simulated servos), shared by the tool, stride-robot and the HAL's host tests.
find_package(Threads REQUIRED)
add_library(stride_c3024_host STATIC c3024_config.cpp emulator.cpp)
# Only cli.h's header-only UsageError is used here, so the library does not need stride_host.
target_include_directories(stride_c3024_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                    ${PROJECT_SOURCE_DIR}/tools/common)
target_link_libraries(stride_c3024_host PUBLIC stride_hal yaml-cpp CLI11::CLI11
                                               nlohmann_json::nlohmann_json Threads::Threads util
                                        PRIVATE stride_warnings)

add_executable(stride-servo-emu main.cpp)
target_link_libraries(stride-servo-emu PRIVATE stride_c3024_host stride_host stride_warnings)
