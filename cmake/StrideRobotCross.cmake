# stride-robot in a cross tree (make cross; docs/robot.md). Off by default: the ARM trees then
# carry the core and stride_hal_linux only. With STRIDE_BUILD_ROBOT=ON the tree also builds
# stride-robot against an ARM sysroot unpacked by scripts/cross-sysroot.sh (Debian 12's own
# armhf/armel .debs: yaml-cpp, LCM + GLib, urdfdom's model parser, nlohmann-json, CLI11).
#
#   STRIDE_SYSROOT   the unpacked sysroot for this tree's architecture (DIR/armhf or DIR/armel)
#   STRIDE_WITH_LCM  ON (default): LCM telemetry, linked against the sysroot's liblcm.so.1 (the
#                    board then needs liblcm1 and GLib); OFF: stride-robot without telemetry,
#                    needing only libc on the board (libstdc++ and yaml-cpp are linked in).
option(STRIDE_BUILD_ROBOT "Cross trees: build stride-robot too (needs STRIDE_SYSROOT)" OFF)
option(STRIDE_WITH_LCM "stride-robot publishes LCM telemetry (cross trees; host: always)" ON)
set(STRIDE_SYSROOT "" CACHE PATH "ARM sysroot of scripts/cross-sysroot.sh (cross stride-robot)")
if(NOT STRIDE_BUILD_ROBOT)
  return()
endif()
if(NOT CMAKE_CROSSCOMPILING OR NOT STRIDE_CROSS_TRIPLE)
  message(FATAL_ERROR "STRIDE_BUILD_ROBOT is for the cross trees (cmake/toolchains/*.cmake)")
endif()
if(NOT EXISTS "${STRIDE_SYSROOT}/.stride-sysroot")
  message(FATAL_ERROR "STRIDE_SYSROOT='${STRIDE_SYSROOT}' is not a sysroot of "
                      "scripts/cross-sysroot.sh (run: bash scripts/cross-sysroot.sh DIR)")
endif()

set(stride_sysroot_include ${STRIDE_SYSROOT}/usr/include)
# Debian 12 ships some libraries in /lib/TRIPLE and others in /usr/lib/TRIPLE.
set(stride_sysroot_libdirs ${STRIDE_SYSROOT}/usr/lib/${STRIDE_CROSS_TRIPLE}
                           ${STRIDE_SYSROOT}/lib/${STRIDE_CROSS_TRIPLE})

# stride_sysroot_library(<target> <file> [<more link items>...]): an imported library from the
# sysroot's lib dirs, headers from its usr/include (as SYSTEM).
function(stride_sysroot_library target file)
  string(MAKE_C_IDENTIFIER "STRIDE_SYSROOT_${file}" var)
  find_file(${var} ${file} PATHS ${stride_sysroot_libdirs} NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH)
  if(NOT ${var})
    message(FATAL_ERROR "${file} not found in ${STRIDE_SYSROOT} (re-run scripts/cross-sysroot.sh)")
  endif()
  add_library(${target} UNKNOWN IMPORTED GLOBAL)
  set_target_properties(${target} PROPERTIES
    IMPORTED_LOCATION ${${var}}
    INTERFACE_INCLUDE_DIRECTORIES ${stride_sysroot_include}
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES ${stride_sysroot_include})
  if(ARGN)
    set_target_properties(${target} PROPERTIES INTERFACE_LINK_LIBRARIES "${ARGN}")
  endif()
endfunction()

# stride_sysroot_headers(<target>): header-only, from the sysroot's usr/include.
function(stride_sysroot_headers target)
  add_library(${target} INTERFACE IMPORTED GLOBAL)
  set_target_properties(${target} PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES ${stride_sysroot_include}
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES ${stride_sysroot_include})
endfunction()

# The same target names as the host's packages (cmake/StrideHostDeps.cmake), so the tool's and
# lcm/'s CMakeLists are the same in every tree. yaml-cpp is linked statically (its .a).
stride_sysroot_library(yaml-cpp libyaml-cpp.a)
stride_sysroot_headers(nlohmann_json::nlohmann_json)
stride_sysroot_headers(CLI11::CLI11)
# urdfdom's model parser only (parseURDF), and console_bridge (robot_model_urdf.cpp silences its
# logging); TinyXML is found through -rpath-link at link time, on the board's library path at
# run time.
stride_sysroot_library(stride_console_bridge libconsole_bridge.so)
stride_sysroot_library(PkgConfig::URDFDOM liburdfdom_model.so stride_console_bridge)
string(REPLACE ";" ":" stride_rpath_link "${stride_sysroot_libdirs}")
add_link_options(-Wl,-rpath-link,${stride_rpath_link})

if(STRIDE_WITH_LCM)
  stride_sysroot_library(PkgConfig::LCM liblcm.so)
  # lcm-gen runs on the build machine (the host's liblcm-bin).
  find_program(LCM_GEN lcm-gen REQUIRED NO_CMAKE_FIND_ROOT_PATH)
  add_subdirectory(${PROJECT_SOURCE_DIR}/lcm ${PROJECT_BINARY_DIR}/lcm)
endif()
add_subdirectory(${PROJECT_SOURCE_DIR}/host ${PROJECT_BINARY_DIR}/host)
add_subdirectory(${PROJECT_SOURCE_DIR}/tools/stride-robot ${PROJECT_BINARY_DIR}/tools/stride-robot)
