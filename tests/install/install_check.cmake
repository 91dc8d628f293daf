# cmake -P install_check.cmake: installs a built Stride tree into a temporary prefix and uses it
# from outside, as a team would (tests/install/CMakeLists.txt passes the variables):
#   BUILD_DIR, SOURCE_DIR   the Stride build and source trees
#   WORK_DIR                scratch directory (emptied first): WORK_DIR/prefix is the install
#   GENERATOR, CXX          the generator and C++ compiler of the build tree
#   CORE_ONLY               the tree holds the core alone (STRIDE_CORE_ONLY): use only that
#   TOOLCHAIN_FILE          cross trees: configure and build the consumer with it, and
#   EMULATOR                run its core program under this (commas between the arguments)
#   PKG_CONFIG              other trees: pkg-config, to compile the core program from stride.pc
# Other trees build and run the consumer (stride::core, and stride::host on the colours of the
# installed share/stride/data) and compile the core program from `pkg-config --cflags --libs`.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
set(consumer_src ${SOURCE_DIR}/tests/install/consumer)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    list(JOIN ARGN " " command)
    message(FATAL_ERROR "failed (${rc}): ${command}\n${out}${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(file IN ITEMS lib/libstride_core.a include/stride/status.h
                      lib/cmake/stride/strideConfig.cmake lib/cmake/stride/strideConfigVersion.cmake
                      lib/pkgconfig/stride.pc)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "not installed: ${file}")
  endif()
endforeach()

if(NOT CORE_ONLY)
  foreach(file IN ITEMS lib/libstride_host.a include/stride/host/cli.h include/stride/plan_t.hpp
                        bin/stride-sim share/stride/data/colors/marathon.yaml
                        share/stride/lcm/plan_t.lcm lib/pkgconfig/stride-host.pc)
    if(NOT EXISTS ${prefix}/${file})
      message(FATAL_ERROR "not installed: ${file}")
    endif()
  endforeach()
endif()

set(consumer_args -DSTRIDE_CONSUMER_CORE_ONLY=${CORE_ONLY})
if(TOOLCHAIN_FILE)
  # The toolchain confines find_package to the ARM root, so the package is named by its dir.
  list(APPEND consumer_args -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN_FILE}
       -Dstride_DIR=${prefix}/lib/cmake/stride)
else()
  list(APPEND consumer_args -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_PREFIX_PATH=${prefix})
endif()
run(${CMAKE_COMMAND} -S ${consumer_src} -B ${WORK_DIR}/consumer -G ${GENERATOR}
    -DCMAKE_BUILD_TYPE=Release ${consumer_args})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
string(REPLACE "," ";" EMULATOR "${EMULATOR}")
run(${EMULATOR} ${WORK_DIR}/consumer/core_consumer)
message(STATUS "${run_output}")
if(TOOLCHAIN_FILE)
  return()
endif()
if(NOT CORE_ONLY)
  run(${WORK_DIR}/consumer/host_consumer ${prefix}/share/stride/data/colors/marathon.yaml)
  message(STATUS "${run_output}")
endif()

set(ENV{PKG_CONFIG_PATH} ${prefix}/lib/pkgconfig)
run(${PKG_CONFIG} --cflags --libs stride)
string(STRIP "${run_output}" flags)
message(STATUS "pkg-config stride: ${flags}")
separate_arguments(flags UNIX_COMMAND "${flags}")
run(${CXX} -std=c++17 ${consumer_src}/core_main.cpp ${flags} -o ${WORK_DIR}/core_pkgconfig)
run(${WORK_DIR}/core_pkgconfig)
if(NOT CORE_ONLY)
  run(${PKG_CONFIG} --cflags --libs stride-host)
  message(STATUS "pkg-config stride-host: resolves")
endif()
