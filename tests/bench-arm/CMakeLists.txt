# The ARM cost benchmark (docs/bench-arm.md): the probe, cross-built against libstride_core.a,
# run under qemu-arm with the project's instruction-counting TCG plugin. Cross trees only: the
# counts are of ARM code. `make bench-arm` runs every call; the suite runs a short smoke of it.
# The armel tree only: its ARMv5TE soft-float code is the board's.
if(NOT CMAKE_CROSSCOMPILING OR NOT CMAKE_SYSTEM_PROCESSOR STREQUAL "armv5te")
  return()
endif()

find_program(STRIDE_PYTHON3 python3 REQUIRED)
# The plugin is a shared object of the host, loaded by qemu-arm: built by the host's compiler.
find_program(STRIDE_HOST_CC NAMES cc gcc clang REQUIRED)
list(GET CMAKE_CROSSCOMPILING_EMULATOR 0 stride_qemu)

set(here ${CMAKE_CURRENT_SOURCE_DIR})
set(gen ${CMAKE_CURRENT_BINARY_DIR})
set(plugin ${gen}/libstride_insn_count.so)
add_custom_command(OUTPUT ${plugin}
  COMMAND ${STRIDE_HOST_CC} -O2 -std=c11 -Wall -Wextra -Werror -shared -fPIC -fvisibility=hidden
          -o ${plugin} ${here}/insn_count_plugin.c
  DEPENDS ${here}/insn_count_plugin.c
  COMMENT "Building the qemu instruction-count plugin (host cc)")
add_custom_target(stride_insn_count_plugin ALL DEPENDS ${plugin})

# The probe's inputs: the frames as raw RGB/YUYV, the colours, camera and motion library as C++.
set(frames ${gen}/frames)
set(frame_files)
foreach(image IN ITEMS 0 560 740 900)
  foreach(size IN ITEMS 640x480 320x240)
    foreach(format IN ITEMS rgb yuyv)
      list(APPEND frame_files ${frames}/image${image}_${size}.${format})
    endforeach()
  endforeach()
endforeach()
add_custom_command(OUTPUT ${gen}/bench_inputs.h ${frame_files}
  COMMAND ${STRIDE_PYTHON3} ${here}/gen_inputs.py --source ${PROJECT_SOURCE_DIR}
          --header ${gen}/bench_inputs.h --frames ${frames}
  DEPENDS ${here}/gen_inputs.py
          ${PROJECT_SOURCE_DIR}/tests/data/images/fira-marathon_image0.png
          ${PROJECT_SOURCE_DIR}/tests/data/images/fira-marathon_image560.png
          ${PROJECT_SOURCE_DIR}/tests/data/images/fira-marathon_image740.png
          ${PROJECT_SOURCE_DIR}/tests/data/images/fira-marathon_image900.png
          ${PROJECT_SOURCE_DIR}/data/colors/marathon.yaml
          ${PROJECT_SOURCE_DIR}/data/cameras/pro5000.yaml
          ${PROJECT_SOURCE_DIR}/data/motions/hit2_standing.yaml
  COMMENT "Making the ARM cost probe's inputs")

# Static, so no lazy binding of a shared library's symbols lands inside a counted region.
add_executable(stride-arm-probe probe.cpp ${gen}/bench_inputs.h ${frame_files})
target_include_directories(stride-arm-probe PRIVATE ${gen})
target_link_libraries(stride-arm-probe PRIVATE stride_core stride_warnings)
target_link_options(stride-arm-probe PRIVATE -static)
set_target_properties(stride-arm-probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_dependencies(stride-arm-probe stride_insn_count_plugin)

set(STRIDE_BENCH_ARM_ARGS --qemu ${stride_qemu} --plugin ${plugin}
    --probe $<TARGET_FILE:stride-arm-probe> --frames ${frames} --budgets ${here}/budgets.json)
# make bench-arm: every call, the table, the JSON, the budgets.
add_custom_target(bench-arm
  COMMAND nice -n 10 ${STRIDE_PYTHON3} ${here}/run.py ${STRIDE_BENCH_ARM_ARGS}
          --json ${PROJECT_BINARY_DIR}/bench-arm.json
  DEPENDS stride-arm-probe stride_insn_count_plugin
  USES_TERMINAL VERBATIM)
# The smoke run: the counter's check and a few calls against their budgets.
add_test(NAME bench_arm_smoke
  COMMAND ${STRIDE_PYTHON3} ${here}/run.py ${STRIDE_BENCH_ARM_ARGS}
          seed_fill/320x240_yuyv/image560 perceive_line_markers/320x240_yuyv/image560
          keyframe_player_tick plan_exact/h3/0.75,0.2,0.5)
set_tests_properties(bench_arm_smoke PROPERTIES LABELS "core;bench" TIMEOUT 300)
