stride_add_test(motion_test SOURCES motion_test.cpp LIBS stride_gait)
stride_add_test(motion_library_test SOURCES motion_library_test.cpp LIBS stride_host HOST_ONLY)
