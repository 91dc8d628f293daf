# The marathon's control loop over the HAL's devices: it composes the decision, the gait's
# keyframe player and the HAL, and is the one loop the robot and the simulator both run.
stride_add_core_part(marathon
  DEPENDS decision gait hal
  SOURCES
    marathon_loop.cpp
    marathon_params.cpp)
