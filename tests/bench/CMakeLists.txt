# Benchmarks are host-only (they compare against OpenCV and friends in the same process).
if(STRIDE_CORE_ONLY OR NOT STRIDE_BUILD_BENCH)
  return()
endif()
stride_add_subdirectories()
