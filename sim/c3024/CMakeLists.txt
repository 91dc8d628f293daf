# stride_c3024_emulator: a simulated C3024 board with 24 servos on a pseudo-terminal, speaking
# both link protocols with fault injection; used by stride-servo-emu and the HAL's host tests.
find_package(Threads REQUIRED)
add_library(stride_c3024_emulator STATIC emulator.cpp)
target_include_directories(stride_c3024_emulator PUBLIC ${PROJECT_SOURCE_DIR}/sim)
target_link_libraries(stride_c3024_emulator PUBLIC stride_hal Threads::Threads util
                                            PRIVATE stride_warnings)
