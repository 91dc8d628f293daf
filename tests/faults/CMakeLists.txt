# Fault injection of stride-sim marathon --faults (sim/faults): the injector's units, and a
# bounded closed-loop run with faults through stride-sim.
stride_add_test(fault_injection_test SOURCES fault_injection_test.cpp LIBS stride_faults HOST_ONLY
                TIMEOUT 120)
if(TARGET stride-sim AND NOT STRIDE_CORE_ONLY)
  stride_add_test(marathon_faults_test SOURCES marathon_faults_test.cpp HOST_ONLY TIMEOUT 300)
  add_dependencies(marathon_faults_test stride-sim)
  target_compile_definitions(marathon_faults_test PRIVATE STRIDE_SIM_BIN="$<TARGET_FILE:stride-sim>")
endif()
