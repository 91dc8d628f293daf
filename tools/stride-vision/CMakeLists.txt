add_executable(stride-vision main.cpp)
target_link_libraries(stride-vision PRIVATE stride_host stride_warnings)
