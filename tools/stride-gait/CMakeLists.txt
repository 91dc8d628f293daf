add_executable(stride-gait main.cpp multibody.cpp)
target_link_libraries(stride-gait PRIVATE stride_host stride_warnings)
