stride_add_test(referee_test SOURCES referee_test.cpp LIBS stride_track HOST_ONLY)
stride_add_test(marathon_test SOURCES marathon_test.cpp LIBS stride_marathon HOST_ONLY TIMEOUT 600)
