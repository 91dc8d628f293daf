# The Python tools (stride-sweep, stride-tune) under pytest, with Debian's python3 and its
# packages (scripts/deps.sh). Most tests stand a fake stride-sim and stride-gait in for the real
# ones, so they test the orchestration fast; one runs the real stride-sim.
if(STRIDE_CORE_ONLY)
  return()
endif()
find_program(STRIDE_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT STRIDE_DEBIAN_PYTHON3)
  set(STRIDE_DEBIAN_PYTHON3 python3)
endif()
add_test(NAME python_tools
         COMMAND ${STRIDE_DEBIAN_PYTHON3} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_tools PROPERTIES LABELS "host;python" TIMEOUT 900
                     ENVIRONMENT "STRIDE_BIN=${CMAKE_BINARY_DIR}/bin;STRIDE_VERSION=${PROJECT_VERSION};PYTHONDONTWRITEBYTECODE=1")
