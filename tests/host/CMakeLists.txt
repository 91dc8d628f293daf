# Host loaders of the marathon's files (yaml-cpp: host only).
stride_add_test(marathon_params_file_test SOURCES marathon_params_file_test.cpp LIBS stride_host
                HOST_ONLY)
# The host's atomic file write (temporary made by mkstemp, renamed into place).
stride_add_test(file_write_test SOURCES file_write_test.cpp LIBS stride_host HOST_ONLY)
# Servo files (data/servos) and robot servo side files.
stride_add_test(servo_file_test SOURCES servo_file_test.cpp LIBS stride_host HOST_ONLY)
# Where the tools find their default data (build tree, install, $STRIDE_DATA_DIR).
stride_add_test(data_dir_test SOURCES data_dir_test.cpp LIBS stride_host HOST_ONLY)
# Robot files (ROBOT.robot.yaml): the joint map, its errors, offsets and signs applied.
stride_add_test(joint_map_test SOURCES joint_map_test.cpp LIBS stride_host HOST_ONLY)
# Camera model files: stride's pinhole, ROS camera_info, and stride's file naming one.
stride_add_test(camera_config_test SOURCES camera_config_test.cpp LIBS stride_host HOST_ONLY)
