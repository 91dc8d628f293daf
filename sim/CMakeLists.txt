# The simulator: tracks, the head-camera renderer, the HIT-2 in ODE behind the core's HAL, and
# the stride-sim command.

# Track model (docs/formats.md track YAML, docs/method.md §11 law checks, geometry queries).
add_library(stride_track STATIC track/track.cpp track/track_report.cpp)
target_include_directories(stride_track PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stride_track PUBLIC stride_host yaml-cpp PRIVATE stride_warnings)

# Floor renderer of the head camera (used by the simulator and by the vision tests).
add_library(stride_render STATIC render/render.cpp)
target_include_directories(stride_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stride_render PUBLIC stride_track stride_core_interface stride_opencv
                                    PRIVATE stride_warnings)

# URDF loader and the ODE world with its servos and sensors.
add_library(stride_simulation STATIC robot/urdf_loader.cpp world/simulation.cpp world/sim_hal.cpp
                                     world/servo.cpp world/world.cpp world/gyro_model.cpp)
target_include_directories(stride_simulation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stride_simulation PUBLIC stride_host stride_render PkgConfig::ODE
                                        PRIVATE stride_warnings)

# Randomised worlds: the seeded draw of world K and its application to a model and world.
add_library(stride_randomize STATIC world/randomize.cpp)
target_link_libraries(stride_randomize PUBLIC stride_simulation PRIVATE stride_warnings)

# The same world in MuJoCo (stride-sim stand|motion --engine mujoco, stride-sim compare).
add_subdirectory(mujoco)

add_executable(stride-sim main.cpp)
target_link_libraries(stride-sim PRIVATE stride_simulation stride_mujoco stride_render stride_host
                                         stride_sim_marathon stride_warnings)

# The simulated marathon (sim/marathon) and the C3024 board emulator (sim/c3024).
add_subdirectory(marathon)
add_subdirectory(c3024)
# Fault injection into the simulated marathon loop (stride-sim marathon --faults).
add_subdirectory(faults)
