# stride-log: LCM log summary, CSV export, PNG plots.
add_library(stride_log_reader STATIC log_reader.cpp)
target_include_directories(stride_log_reader PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stride_log_reader PUBLIC stride_host stride_lcm_types PRIVATE stride_warnings)
add_executable(stride-log main.cpp)
target_link_libraries(stride-log PRIVATE stride_log_reader stride_host stride_warnings)
