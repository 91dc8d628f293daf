# What every tool shares (docs/tools.md): exit codes, one JSON object with sorted keys and
# rounded numbers, --help with defaults; and the tool fixes that came with them (the marathon's
# steps and motions, the segment overlay's blend, a robot's own library and gait defaults).
if(TARGET stride-sim AND TARGET stride-vision AND NOT STRIDE_CORE_ONLY)
  stride_add_test(tool_conventions_test SOURCES tool_conventions_test.cpp LIBS stride_host
                  HOST_ONLY TIMEOUT 900)
  add_dependencies(tool_conventions_test stride-sim stride-vision stride-gait stride-plan
                   stride-log stride-servo-emu)
  target_compile_definitions(tool_conventions_test PRIVATE
    STRIDE_BIN_DIR="$<TARGET_FILE_DIR:stride-sim>")
endif()
