stride_add_core_part(planner SOURCES
  local_planner.cpp
)
