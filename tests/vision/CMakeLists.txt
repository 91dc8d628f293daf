stride_add_test(color_space_test SOURCES color_space_test.cpp LIBS stride_vision)
stride_add_test(color_table_test SOURCES color_table_test.cpp LIBS stride_vision)
stride_add_test(seed_fill_test SOURCES seed_fill_test.cpp LIBS stride_vision)
stride_add_test(seed_fill_opencv_test SOURCES seed_fill_opencv_test.cpp
                LIBS stride_vision stride_host stride_opencv HOST_ONLY)
stride_add_test(goal_finder_test SOURCES goal_finder_test.cpp LIBS stride_vision)
stride_add_test(line_extractor_test SOURCES line_extractor_test.cpp LIBS stride_vision)
stride_add_test(stride_vision_test SOURCES stride_vision_test.cpp LIBS stride_host HOST_ONLY)
if(TARGET stride_vision_test)
  target_compile_definitions(stride_vision_test PRIVATE
    STRIDE_VISION_BIN="$<TARGET_FILE:stride-vision>")
  add_dependencies(stride_vision_test stride-vision)
endif()
stride_add_test(marker_detector_test SOURCES marker_detector_test.cpp LIBS stride_vision)
stride_add_test(auto_calibrate_test SOURCES auto_calibrate_test.cpp LIBS stride_host HOST_ONLY)
stride_add_test(camera_model_test SOURCES camera_model_test.cpp LIBS stride_vision)
stride_add_test(camera_model_opencv_test SOURCES camera_model_opencv_test.cpp
                LIBS stride_vision stride_opencv HOST_ONLY)
