# Host command-line tools. Shared host code (CLI errors, JSON output, image and YAML I/O) lives
# in tools/common as stride_host; each tool is a folder of its own, found automatically.
add_library(stride_host STATIC common/cli.cpp)
target_include_directories(stride_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(stride_host PUBLIC stride_core stride_opencv yaml-cpp
                                         nlohmann_json::nlohmann_json CLI11::CLI11
                                  PRIVATE stride_warnings)

stride_add_subdirectories()
