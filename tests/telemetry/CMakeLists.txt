# LCM telemetry tests (memq:// and file:// only; ctest sets LCM_DEFAULT_URL=memq://).
stride_add_test(telemetry_test SOURCES telemetry_test.cpp LIBS stride_host HOST_ONLY TIMEOUT 60)
# stride-log, run as users run it, on a log with known rates written by lcm_eventlog.
stride_add_test(stride_log_test SOURCES stride_log_test.cpp
                LIBS stride_lcm_types stride_opencv nlohmann_json::nlohmann_json HOST_ONLY
                TIMEOUT 60)
if(TARGET stride_log_test)
  target_compile_definitions(stride_log_test PRIVATE STRIDE_LOG_BIN="$<TARGET_FILE:stride-log>")
  add_dependencies(stride_log_test stride-log)
endif()
