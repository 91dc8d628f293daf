# LCM telemetry tests (memq:// and file:// only; ctest sets LCM_DEFAULT_URL=memq://).
stride_add_test(telemetry_test SOURCES telemetry_test.cpp LIBS stride_host HOST_ONLY TIMEOUT 60)
