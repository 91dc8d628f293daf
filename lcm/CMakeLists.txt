# LCM message types (package stride), generated at build time into the build tree:
#   stride_lcm_types  INTERFACE target: the lcm-gen -x headers (header-only C++) and liblcm
#   stride_lcm_jar    optional (not built by default): build/lcm/stride_lcm_types.jar for lcm-spy,
#                     made with lcm-gen -j + javac + jar when a JDK is found
file(GLOB stride_lcm_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
list(SORT stride_lcm_files)
set(stride_lcm_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(stride_lcm_headers)
foreach(lcm_file IN LISTS stride_lcm_files)
  get_filename_component(type_name ${lcm_file} NAME_WE)
  list(APPEND stride_lcm_headers ${stride_lcm_gen_dir}/stride/${type_name}.hpp)
endforeach()
add_custom_command(
  OUTPUT ${stride_lcm_headers}
  COMMAND ${LCM_GEN} -x --cpp-std c++11 --cpp-hpath ${stride_lcm_gen_dir} ${stride_lcm_files}
  DEPENDS ${stride_lcm_files}
  COMMENT "lcm-gen -x: stride LCM types"
  VERBATIM)
add_custom_target(stride_lcm_gen DEPENDS ${stride_lcm_headers})

add_library(stride_lcm_types INTERFACE)
target_include_directories(stride_lcm_types SYSTEM INTERFACE
  $<BUILD_INTERFACE:${stride_lcm_gen_dir}>)
# Installed, beside the other headers (an imported target's headers count as SYSTEM anyway).
target_include_directories(stride_lcm_types INTERFACE
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(stride_lcm_types INTERFACE PkgConfig::LCM)
# LCM 1.3.1's lcm_coretypes.h decodes float/double arrays through an int32_t*/int64_t* cast: at
# -O2 GCC 12's strict aliasing makes every decoded float 0 (checked: plan_t.total_energy = 12.5
# decodes as 0 with -O2, right with -O0 or -fno-strict-aliasing). Everything that includes the
# generated types compiles without strict aliasing.
target_compile_options(stride_lcm_types INTERFACE -fno-strict-aliasing)
add_dependencies(stride_lcm_types stride_lcm_gen)

# Host trees install the generated headers (as stride/<type>.hpp, where lcm-gen puts them, for
# stride::host) and the definitions (share/stride/lcm, for lcm-gen in other languages).
if(NOT STRIDE_CORE_ONLY)
  set_target_properties(stride_lcm_types PROPERTIES EXPORT_NAME lcm_types)
  install(TARGETS stride_lcm_types EXPORT strideHostTargets)
  install(FILES ${stride_lcm_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/stride)
  install(FILES ${stride_lcm_files} DESTINATION ${CMAKE_INSTALL_DATADIR}/stride/lcm)
endif()

find_program(STRIDE_JAVAC javac)
find_program(STRIDE_JAR jar)
if(STRIDE_JAVAC AND STRIDE_JAR AND EXISTS /usr/share/java/lcm.jar)
  set(java_dir ${CMAKE_CURRENT_BINARY_DIR}/java)
  set(stride_lcm_jar ${CMAKE_CURRENT_BINARY_DIR}/stride_lcm_types.jar)
  set(java_sources)
  foreach(lcm_file IN LISTS stride_lcm_files)
    get_filename_component(type_name ${lcm_file} NAME_WE)
    list(APPEND java_sources ${java_dir}/src/stride/${type_name}.java)
  endforeach()
  add_custom_command(
    OUTPUT ${stride_lcm_jar}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${java_dir}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${java_dir}/src ${java_dir}/classes
    COMMAND ${LCM_GEN} -j --jpath ${java_dir}/src ${stride_lcm_files}
    COMMAND ${STRIDE_JAVAC} -nowarn -cp /usr/share/java/lcm.jar -d ${java_dir}/classes
            ${java_sources}
    COMMAND ${STRIDE_JAR} cf ${stride_lcm_jar} -C ${java_dir}/classes .
    DEPENDS ${stride_lcm_files}
    COMMENT "lcm-gen -j + javac: stride_lcm_types.jar for lcm-spy"
    VERBATIM)
  add_custom_target(stride_lcm_jar DEPENDS ${stride_lcm_jar})
endif()
