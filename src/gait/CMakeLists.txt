stride_add_core_part(gait SOURCES
  motion.cpp
  leg_kinematics.cpp
  footsteps.cpp
  zmp_preview.cpp
  walking_pattern.cpp
  support_polygon.cpp
  keyframe_player.cpp
  energy.cpp
  basic_motions.cpp
)
