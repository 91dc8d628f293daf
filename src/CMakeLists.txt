# stride_core: the allocation-free, exception-free core, one static archive.
# Each part (vision, gait, planner, hal, decision, marathon) is an OBJECT library of its own, so its tests
# link only what they need; libstride_core.a is the union of all parts' objects.

# Headers and flags every core part compiles with.
add_library(stride_core_interface INTERFACE)
target_include_directories(stride_core_interface INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(stride_core_interface INTERFACE stride_eigen)
target_compile_features(stride_core_interface INTERFACE cxx_std_17)

# stride_add_core_part(<part> SOURCES <files...> [DEPENDS <other parts...>])
# Defines target stride_<part>. Consumers of a part (its tests) link stride_<part> and, since
# object files do not travel transitively, the parts it DEPENDS on are linked in for them.
function(stride_add_core_part part)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(stride_${part}_objects OBJECT ${ARG_SOURCES})
  target_link_libraries(stride_${part}_objects PUBLIC stride_core_interface
                                               PRIVATE stride_core_flags)
  foreach(dep IN LISTS ARG_DEPENDS)
    target_link_libraries(stride_${part}_objects PUBLIC stride_${dep}_objects)
  endforeach()
  add_library(stride_${part} STATIC $<TARGET_OBJECTS:stride_${part}_objects>)
  target_link_libraries(stride_${part} PUBLIC stride_core_interface)
  foreach(dep IN LISTS ARG_DEPENDS)
    target_link_libraries(stride_${part} PUBLIC stride_${dep})
  endforeach()
  set_property(GLOBAL APPEND PROPERTY STRIDE_CORE_PARTS ${part})
endfunction()

# The parts in dependency order: vision, gait, planner and hal are leaves (on math, header-only);
# decision uses vision and planner; marathon composes decision, gait and hal.
foreach(part IN ITEMS vision gait planner hal decision marathon)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

get_property(parts GLOBAL PROPERTY STRIDE_CORE_PARTS)
set(core_objects)
foreach(part IN LISTS parts)
  list(APPEND core_objects $<TARGET_OBJECTS:stride_${part}_objects>)
endforeach()
add_library(stride_core STATIC ${core_objects})
target_link_libraries(stride_core PUBLIC stride_core_interface)
set_target_properties(stride_core PROPERTIES LINKER_LANGUAGE CXX)

# Installed as stride::core (cmake/StrideInstall.cmake exports it): the archive and the headers.
set_target_properties(stride_core PROPERTIES EXPORT_NAME core)
set_target_properties(stride_core_interface PROPERTIES EXPORT_NAME core_interface)
install(TARGETS stride_core stride_core_interface EXPORT strideCoreTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/stride DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
