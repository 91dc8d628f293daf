# Mechanical proofs of the core's promises: no heap, no exceptions, no RTTI, standalone headers.

# The symbol gate on libstride_core.a (host or cross nm, as the toolchain found it).
add_test(NAME core_symbols_no_heap_no_exceptions
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-core-symbols.sh ${CMAKE_NM}
                 $<TARGET_FILE:stride_core>)
set_tests_properties(core_symbols_no_heap_no_exceptions PROPERTIES LABELS "core;gate")

# The gate must be able to fail: a canary archive that allocates and throws is refused.
add_library(stride_symbol_canary STATIC canary/allocates_and_throws.cpp)
add_test(NAME core_symbols_gate_rejects_canary
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-core-symbols.sh ${CMAKE_NM}
                 $<TARGET_FILE:stride_symbol_canary>)
set_tests_properties(core_symbols_gate_rejects_canary PROPERTIES WILL_FAIL TRUE LABELS "core;gate")

# Every public header compiles alone, with the core's flags and only include/ and Eigen on the
# include path: one generated translation unit per header (included twice, for its guard).
file(GLOB_RECURSE core_headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/include
     ${PROJECT_SOURCE_DIR}/include/stride/*.h)
set(header_units)
foreach(header IN LISTS core_headers)
  string(MAKE_C_IDENTIFIER ${header} unit)
  set(unit_file ${CMAKE_CURRENT_BINARY_DIR}/header_units/${unit}.cpp)
  file(CONFIGURE OUTPUT ${unit_file}
       CONTENT "#include \"${header}\"\n#include \"${header}\"\n")
  list(APPEND header_units ${unit_file})
endforeach()
add_library(stride_header_check OBJECT EXCLUDE_FROM_ALL ${header_units})
target_link_libraries(stride_header_check PRIVATE stride_core_interface stride_core_flags)
add_test(NAME core_headers_compile_standalone
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target stride_header_check)
add_test(NAME core_headers_no_host_dependencies
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-core-headers.sh ${PROJECT_SOURCE_DIR}/include)
set_tests_properties(core_headers_compile_standalone core_headers_no_host_dependencies
                     PROPERTIES LABELS "core;gate")

# The dependency graph (scripts/check-deps.py): no part includes a part it must not use ...
add_test(NAME dependency_graph
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check-deps.py ${PROJECT_SOURCE_DIR})
# ... and the gate can fail: a tree whose HAL includes the decision is refused, naming both.
add_test(NAME dependency_graph_rejects_canary
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check-deps.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/canary/deps)
set_tests_properties(dependency_graph_rejects_canary PROPERTIES
                     PASS_REGULAR_EXPRESSION "core part 'hal' includes 'stride/decision/")
set_tests_properties(dependency_graph dependency_graph_rejects_canary PROPERTIES
                     LABELS "core;gate")
