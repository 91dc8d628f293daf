cmake_minimum_required(VERSION 3.25)
project(stride VERSION 0.1.0 DESCRIPTION "Vision-guided walking for kid-size humanoids" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# CI sets CI=true: warnings become errors there (and anywhere STRIDE_WERROR is ON).
if("$ENV{CI}" STREQUAL "true")
  set(stride_werror_default ON)
else()
  set(stride_werror_default OFF)
endif()
option(STRIDE_WERROR "Treat warnings as errors" ${stride_werror_default})
# Cross builds (ARM) carry only the core and its unit tests.
option(STRIDE_CORE_ONLY "Build only stride_core and its unit tests" ${CMAKE_CROSSCOMPILING})
option(STRIDE_BUILD_TESTS "Build the test suite" ON)
option(STRIDE_BUILD_BENCH "Build the benchmarks" ON)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(StrideFlags)
include(StrideSubdirs)

add_subdirectory(src)
if(NOT STRIDE_CORE_ONLY)
  include(StrideHostDeps)
  foreach(dir IN ITEMS lcm host tools sim)
    if(EXISTS ${PROJECT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
else()
  # Cross trees: stride-robot too when STRIDE_BUILD_ROBOT=ON (make cross; docs/robot.md).
  include(StrideRobotCross)
endif()
# cmake --install: the libraries, headers, tools and data, and the CMake and pkg-config packages.
include(StrideInstall)
if(STRIDE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
