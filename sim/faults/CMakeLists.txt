# stride_faults: seeded fault injection into the simulated marathon loop (stride-sim marathon
# --faults): camera frames, the servo link through the C3024 framing, the tilt sensor, pushes.
add_library(stride_faults STATIC fault_spec.cpp servo_line.cpp fault_injector.cpp)
target_include_directories(stride_faults PUBLIC ${PROJECT_SOURCE_DIR}/sim)
target_link_libraries(stride_faults PUBLIC stride_simulation stride_host stride_hal stride_lcm_types
                                    PRIVATE stride_warnings)
