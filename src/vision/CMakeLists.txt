stride_add_core_part(vision SOURCES
  color_space.cpp
)
