# Fuzzing the C3024 frame decoder.
# - Normal suite: c3024_frame_fuzz_test replays the harness on deterministic random and mutated
#   inputs and on the seed corpus (tests/data/hal/c3024_frame_corpus), on host and armel.
# - fuzz preset (clang, STRIDE_FUZZ=ON): c3024_frame_fuzz, a libFuzzer binary with ASan+UBSan,
#   the HAL sources compiled into it with coverage. Run:
#     cmake --preset fuzz && cmake --build --preset fuzz --target c3024_frame_fuzz
#     build/fuzz/tests/c3024_frame_fuzz -max_total_time=60 -max_len=512 \
#       tests/data/hal/c3024_frame_corpus
option(STRIDE_FUZZ "Build libFuzzer targets (needs clang)" OFF)

stride_add_test(c3024_frame_fuzz_test SOURCES c3024_frame_fuzz_test.cpp c3024_frame_fuzz.cpp
                LIBS stride_hal)

if(STRIDE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "STRIDE_FUZZ=ON needs clang (use the fuzz preset)")
  endif()
  file(GLOB hal_sources ${PROJECT_SOURCE_DIR}/src/hal/c3024/*.cpp)
  add_executable(c3024_frame_fuzz c3024_frame_fuzz.cpp ${hal_sources})
  target_compile_definitions(c3024_frame_fuzz PRIVATE STRIDE_LIBFUZZER)
  target_link_libraries(c3024_frame_fuzz PRIVATE stride_core_interface stride_warnings)
  target_compile_options(c3024_frame_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -g)
  target_link_options(c3024_frame_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(c3024_frame_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                    ${PROJECT_BINARY_DIR}/tests)
endif()
