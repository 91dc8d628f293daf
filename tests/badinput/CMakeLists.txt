# The bad-input conformance table (cases.tsv, run_cases.py): every tool on bad input gives its
# documented exit code and one error line, never a signal, a hang or a destroyed file
# (docs/tools.md "Exit status and errors"). Host trees only: the cross trees build no tools.
if(STRIDE_CORE_ONLY)
  return()
endif()
add_test(NAME bad_input
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_cases.py --bin ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(bad_input PROPERTIES LABELS "host" TIMEOUT 900)
