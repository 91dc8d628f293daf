include(StrideTesting)

# Shared test support: the error-hook fixture and the paths of the test data.
add_library(stride_test_support STATIC support/core_errors.cpp support/allocation_guard.cpp
                                       support/tool_run.cpp support/test_files.cpp)
target_include_directories(stride_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(stride_test_support PUBLIC stride_core_interface GTest::gtest)
# The run-time heap gate (support/allocation_guard.h) sees malloc calls of linked-in code.
target_link_options(stride_test_support INTERFACE
  -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc)
target_compile_definitions(stride_test_support PUBLIC
  STRIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  STRIDE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

stride_add_subdirectories()
