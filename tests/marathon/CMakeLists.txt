# The core's marathon loop over fake devices (also on armel under qemu).
stride_add_test(marathon_loop_test SOURCES marathon_loop_test.cpp LIBS stride_marathon)
stride_add_test(marathon_params_test SOURCES marathon_params_test.cpp LIBS stride_marathon)
