stride_add_core_part(decision SOURCES
  marathon_decision.cpp
  marathon_controller.cpp
  line_perception.cpp
  DEPENDS planner vision
)
