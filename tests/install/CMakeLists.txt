# The install and the packages (cmake/StrideInstall.cmake, docs/install.md), used from outside
# the tree: install_consumer installs this build under build/.../tests/install/ and builds and
# runs tests/install/consumer against it (cross trees: its core part, with the toolchain, under
# the emulator). The tests need the whole tree built, as `make test` has it (ctest after the
# build).
set(work_dir ${CMAKE_CURRENT_BINARY_DIR}/install_consumer)
if(CMAKE_CROSSCOMPILING)
  # The emulator (qemu-arm and its arguments) joined with commas, to reach the script whole.
  list(JOIN CMAKE_CROSSCOMPILING_EMULATOR "," emulator)
  set(check_args -DTOOLCHAIN_FILE=${CMAKE_TOOLCHAIN_FILE} -DEMULATOR=${emulator})
else()
  find_program(STRIDE_PKG_CONFIG pkg-config REQUIRED)
  set(check_args -DPKG_CONFIG=${STRIDE_PKG_CONFIG})
endif()
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${work_dir} -DGENERATOR=${CMAKE_GENERATOR}
                 -DCXX=${CMAKE_CXX_COMPILER} -DCORE_ONLY=${STRIDE_CORE_ONLY} ${check_args}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_check.cmake)
set_tests_properties(install_consumer PROPERTIES LABELS "install" TIMEOUT 120)

# Every tool's --version (host trees: the cross trees build no tools by default).
if(NOT STRIDE_CORE_ONLY)
  # Joined with commas: a list argument would not reach the script whole.
  set(tool_files)
  foreach(tool IN LISTS STRIDE_TOOLS)
    list(APPEND tool_files $<TARGET_FILE:${tool}>)
  endforeach()
  list(JOIN tool_files "," tool_files)
  add_test(NAME tool_version
           COMMAND ${CMAKE_COMMAND} -DVERSION=${PROJECT_VERSION} -DTOOLS=${tool_files}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tool_version_check.cmake)
  set_tests_properties(tool_version PROPERTIES LABELS "host;install" TIMEOUT 60)
endif()
