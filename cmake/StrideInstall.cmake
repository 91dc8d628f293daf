# What `cmake --install build --prefix P` puts under P (docs/install.md), beside the per-directory
# rules (src/: stride_core and include/stride; host/: stride_host and its headers; lcm/: the
# generated types and the .lcm files):
#   lib/cmake/stride/   strideConfig.cmake: find_package(stride) gives stride::core, stride::host
#   lib/pkgconfig/      stride.pc (the core), stride-host.pc (the host library)
#   bin/, share/stride/data/  the tools and the data they read (host trees)
# The cross trees install the core alone.
include(CMakePackageConfigHelpers)
set(STRIDE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/stride)

# stride_collect_tools(<var> <dir>): the stride-* executables defined in <dir> and below.
function(stride_collect_tools var dir)
  set(tools)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "EXECUTABLE" AND target MATCHES "^stride-")
      list(APPEND tools ${target})
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(subdir IN LISTS subdirs)
    stride_collect_tools(sub_tools ${subdir})
    list(APPEND tools ${sub_tools})
  endforeach()
  set(${var} ${tools} PARENT_SCOPE)
endfunction()

install(EXPORT strideCoreTargets NAMESPACE stride:: DESTINATION ${STRIDE_INSTALL_CMAKEDIR})
set(stride_pc_files stride)
if(NOT STRIDE_CORE_ONLY)
  install(EXPORT strideHostTargets NAMESPACE stride:: DESTINATION ${STRIDE_INSTALL_CMAKEDIR})
  list(APPEND stride_pc_files stride-host)
  # Every tool, for tests/install too (their --version).
  stride_collect_tools(STRIDE_TOOLS ${PROJECT_SOURCE_DIR})
  install(TARGETS ${STRIDE_TOOLS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/data DESTINATION ${CMAKE_INSTALL_DATADIR}/stride)
endif()

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/strideConfig.cmake.in
  ${PROJECT_BINARY_DIR}/strideConfig.cmake INSTALL_DESTINATION ${STRIDE_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/strideConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/strideConfig.cmake
              ${PROJECT_BINARY_DIR}/strideConfigVersion.cmake
        DESTINATION ${STRIDE_INSTALL_CMAKEDIR})

# The .pc files name their prefix relative to their own directory, so any --prefix works.
file(RELATIVE_PATH STRIDE_PC_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
string(REGEX REPLACE "/$" "" STRIDE_PC_PREFIX ${STRIDE_PC_PREFIX})
foreach(pc IN LISTS stride_pc_files)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/${pc}.pc.in ${PROJECT_BINARY_DIR}/${pc}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/${pc}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endforeach()
