# stride-servo-emu: the C3024 board emulator (sim/c3024) on a pseudo-terminal.
add_executable(stride-servo-emu main.cpp)
target_link_libraries(stride-servo-emu PRIVATE stride_c3024_emulator stride_host stride_warnings)
