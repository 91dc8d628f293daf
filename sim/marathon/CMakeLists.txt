# `stride-sim marathon`: the core's marathon loop on the simulated robot (camera -> vision ->
# decision -> planner -> gait -> HAL -> ODE), with the referee and the outputs.
add_library(stride_sim_marathon STATIC marathon.cpp top_view.cpp auto_colors.cpp)
target_include_directories(stride_sim_marathon PUBLIC ${PROJECT_SOURCE_DIR}/sim)
target_link_libraries(stride_sim_marathon PUBLIC stride_simulation stride_render stride_host stride_hal_linux
                                      PRIVATE stride_warnings)
target_link_libraries(stride_sim_marathon PUBLIC stride_randomize)
target_link_libraries(stride_sim_marathon PUBLIC stride_faults)
