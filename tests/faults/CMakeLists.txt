# Fault injection of stride-sim marathon --faults (sim/faults): the injector's units, and a
# bounded closed-loop run with faults.
stride_add_test(fault_injection_test SOURCES fault_injection_test.cpp LIBS stride_faults HOST_ONLY
                TIMEOUT 120)
stride_add_test(marathon_faults_test SOURCES marathon_faults_test.cpp LIBS stride_sim_marathon
                HOST_ONLY TIMEOUT 300)
