# Compiler flags shared by every Stride target, and the stricter ones the core promises.

set(STRIDE_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
                    -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual)
if(STRIDE_WERROR)
  list(APPEND STRIDE_WARNINGS -Werror)
endif()

# Warnings for everything we write (tools, sim, tests); third-party headers come in as SYSTEM.
add_library(stride_warnings INTERFACE)
target_compile_options(stride_warnings INTERFACE ${STRIDE_WARNINGS})

# The core's promises, compiled in: no exceptions, no RTTI, no guarded statics, float-only maths.
add_library(stride_core_flags INTERFACE)
target_compile_options(stride_core_flags INTERFACE
  ${STRIDE_WARNINGS} -Wdouble-promotion
  -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-asynchronous-unwind-tables)
target_compile_definitions(stride_core_flags INTERFACE EIGEN_NO_MALLOC EIGEN_NO_IO)

# Eigen is header-only and architecture-independent, so cross builds take the host's copy.
find_path(STRIDE_EIGEN_INCLUDE_DIR Eigen/Core
  PATHS /usr/include/eigen3 NO_CMAKE_FIND_ROOT_PATH REQUIRED)
add_library(stride_eigen INTERFACE)
target_include_directories(stride_eigen SYSTEM INTERFACE
  $<BUILD_INTERFACE:${STRIDE_EIGEN_INCLUDE_DIR}>)
# Installed as stride::eigen; strideConfig.cmake finds the headers on the consumer's machine.
set_target_properties(stride_eigen PROPERTIES EXPORT_NAME eigen)
install(TARGETS stride_eigen EXPORT strideCoreTargets)
