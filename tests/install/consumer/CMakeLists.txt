# A project outside Stride's tree that uses an installed Stride (tests/install): the core alone
# (core_consumer; also what a cross install offers) and, unless STRIDE_CONSUMER_CORE_ONLY, the host
# library (host_consumer).
cmake_minimum_required(VERSION 3.25)
project(stride_consumer LANGUAGES CXX)
option(STRIDE_CONSUMER_CORE_ONLY "Use stride::core only" OFF)

if(STRIDE_CONSUMER_CORE_ONLY)
  find_package(stride 0.1 CONFIG REQUIRED COMPONENTS core)
else()
  find_package(stride 0.1 CONFIG REQUIRED COMPONENTS core host)
endif()

add_executable(core_consumer core_main.cpp)
target_link_libraries(core_consumer PRIVATE stride::core)

if(NOT STRIDE_CONSUMER_CORE_ONLY)
  add_executable(host_consumer main.cpp)
  target_link_libraries(host_consumer PRIVATE stride::host)
endif()
