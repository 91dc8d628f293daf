# The robot's world in MuJoCo (Debian's libmujoco-dev; its CMake package needs libqhull-dev).
find_package(mujoco REQUIRED)
add_library(stride_mujoco STATIC mujoco_world.cpp)
target_include_directories(stride_mujoco PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(stride_mujoco PUBLIC stride_simulation PRIVATE mujoco::mujoco stride_warnings)
