stride_add_core_part(vision SOURCES
  camera_model.cpp
  color_space.cpp
  color_table.cpp
  seed_fill.cpp
  goal_finder.cpp
  line_extractor.cpp
  marker_detector.cpp
)
