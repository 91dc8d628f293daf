stride_add_core_part(planner SOURCES
  local_planner.cpp
  exact_planner.cpp
  random_planner.cpp
)
