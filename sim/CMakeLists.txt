# The simulator: the HIT-2 in ODE behind the core's HAL, and the stride-sim command.
add_executable(stride-sim main.cpp)
target_link_libraries(stride-sim PRIVATE stride_host stride_warnings)
