stride_add_test(local_planner_test SOURCES local_planner_test.cpp LIBS stride_planner)
stride_add_test(se2_test SOURCES se2_test.cpp LIBS stride_core_interface)
stride_add_test(pcg32_test SOURCES pcg32_test.cpp LIBS stride_core_interface)

# The host tool, run as a user runs it (host only: it needs yaml-cpp and the tools tree).
if(TARGET stride-plan)
  stride_add_test(stride_plan_tool_test SOURCES stride_plan_tool_test.cpp
                  LIBS stride_planner nlohmann_json::nlohmann_json HOST_ONLY)
  add_dependencies(stride_plan_tool_test stride-plan)
  target_compile_definitions(stride_plan_tool_test PRIVATE
                             STRIDE_PLAN_EXE="$<TARGET_FILE:stride-plan>")
endif()
