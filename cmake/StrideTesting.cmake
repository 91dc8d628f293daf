# Test helpers. One test executable per source file, named after it, mirroring src/.

# GoogleTest: the host's packaged build, or (cross builds) the packaged sources built with the
# cross compiler, so the same tests run under qemu-arm.
if(CMAKE_CROSSCOMPILING)
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
  add_subdirectory(/usr/src/googletest ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL SYSTEM)
else()
  find_package(GTest REQUIRED)
endif()

# stride_add_test(<name> SOURCES <files...> [LIBS <targets...>] [HOST_ONLY] [LABELS <l...>]
#                 [TIMEOUT <s>])
# HOST_ONLY tests (those using OpenCV, ODE, LCM, the tools) are skipped in cross builds.
function(stride_add_test name)
  cmake_parse_arguments(ARG "HOST_ONLY" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(ARG_HOST_ONLY AND STRIDE_CORE_ONLY)
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} stride_test_support GTest::gtest_main
                                        stride_warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  add_test(NAME ${name} COMMAND ${name} --gtest_brief=1)
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set(labels ${ARG_LABELS})
  if(ARG_HOST_ONLY)
    list(APPEND labels host)
  else()
    list(APPEND labels core)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${labels}"
                       ENVIRONMENT "LCM_DEFAULT_URL=memq://")
endfunction()

# stride_add_bench(<name> SOURCES <files...> [LIBS <targets...>])
# A Google Benchmark binary in build/bench/ (run in full by `make bench`), and a ctest smoke
# run of it in `make test`, so a broken benchmark is caught by the suite.
function(stride_add_bench name)
  if(STRIDE_CORE_ONLY OR NOT STRIDE_BUILD_BENCH)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  find_package(benchmark REQUIRED)
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} stride_test_support benchmark::benchmark
                                        stride_warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
  add_test(NAME ${name}_smoke COMMAND ${name} --benchmark_min_time=0.001)
  set_tests_properties(${name}_smoke PROPERTIES LABELS "bench" TIMEOUT 300)
endfunction()
