# stride-robot (skeleton): the on-robot loop over the C3024 and V4L2 back-ends, host build.
# The cross build (make cross) carries only the core and stride_hal_linux today (STRIDE_CORE_ONLY):
# the tool needs yaml-cpp, LCM, CLI11 for ARM, which the cross trees do not have yet.
add_executable(stride-robot main.cpp)
target_link_libraries(stride-robot PRIVATE stride_c3024_host stride_hal_linux stride_host
                                           stride_warnings)
