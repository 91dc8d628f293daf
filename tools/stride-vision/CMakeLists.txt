add_executable(stride-vision main.cpp)
target_link_libraries(stride-vision PRIVATE stride_host stride_warnings)
# calibrate --auto's default base configuration.
target_compile_definitions(stride-vision PRIVATE STRIDE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
