add_executable(stride-plan stride_plan.cpp)
target_link_libraries(stride-plan PRIVATE stride_host stride_warnings)
