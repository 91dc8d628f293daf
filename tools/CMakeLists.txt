# Host command-line tools, one folder each (found automatically); tools/common is stride_host.
stride_add_subdirectories()
