# Fuzzing the C3024 frame decoder and the host loaders. tests/fuzz/run_fuzzers.sh builds the fuzz
# preset's targets and runs each for a while (make fuzz: minutes; make test: seconds, where clang
# is installed).
#
# The C3024 frame decoder:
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

# The host loaders (loader_fuzz.h): colour, camera, C3024 config, motion library, marathon
# parameters, track, URDF (urdfdom and the simulator's loader, one ODE step), LCM log, images
# (OpenCV and stride-robot's PPM reader).
# - Normal suite: loader_fuzz_test replays each harness on its seed corpus (tests/data/fuzz/NAME,
#   README.md there) and deterministic mutations of it.
# - fuzz preset: NAME_fuzz, a libFuzzer binary with ASan+UBSan per loader; the preset builds every
#   library with -fsanitize=fuzzer-no-link,address,undefined, so the loaders are instrumented.
#     build/fuzz/tests/track_fuzz -max_total_time=60 build/fuzz/corpus/track tests/data/fuzz/track
set(stride_loader_fuzz_targets color_config camera_config c3024_config motion_library
                               marathon_params track urdf lcm_log image)
if(NOT STRIDE_CORE_ONLY)
  set(loader_fuzz_sources loader_fuzz.cpp
                          ${PROJECT_SOURCE_DIR}/tools/stride-robot/image_sequence_camera.cpp)
  set(loader_fuzz_libs stride_host stride_track stride_simulation stride_log_reader)
  stride_add_test(loader_fuzz_test SOURCES loader_fuzz_test.cpp ${loader_fuzz_sources}
                  LIBS ${loader_fuzz_libs} HOST_ONLY TIMEOUT 300)
  target_include_directories(loader_fuzz_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/stride-robot)
  target_compile_definitions(loader_fuzz_test PRIVATE STRIDE_ROBOT_WITH_OPENCV=0
                                                      STRIDE_ROBOT_WITH_LCM=0)
  if(STRIDE_FUZZ)
    foreach(target ${stride_loader_fuzz_targets})
      add_executable(${target}_fuzz ${loader_fuzz_sources})
      target_compile_definitions(${target}_fuzz PRIVATE STRIDE_FUZZ_TARGET=${target}
                                 STRIDE_ROBOT_WITH_OPENCV=0 STRIDE_ROBOT_WITH_LCM=0)
      target_include_directories(${target}_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/tools/stride-robot)
      target_link_libraries(${target}_fuzz PRIVATE ${loader_fuzz_libs})
      target_compile_options(${target}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -g)
      target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
      set_target_properties(${target}_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                      ${PROJECT_BINARY_DIR}/tests)
    endforeach()
  endif()
endif()
