stride_add_subdirectories()
