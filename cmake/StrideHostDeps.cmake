# Host-only dependencies (tools, simulator, host tests). The core never sees these.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
find_program(LCM_GEN lcm-gen REQUIRED)

# OpenCV as a SYSTEM dependency, so its headers do not trip our warnings.
add_library(stride_opencv INTERFACE)
target_include_directories(stride_opencv SYSTEM INTERFACE
  "$<BUILD_INTERFACE:${OpenCV_INCLUDE_DIRS}>")
target_link_libraries(stride_opencv INTERFACE ${OpenCV_LIBS})
# Installed as stride::opencv: OpenCV's own imported targets carry its headers there.
set_target_properties(stride_opencv PROPERTIES EXPORT_NAME opencv)
install(TARGETS stride_opencv EXPORT strideHostTargets)
