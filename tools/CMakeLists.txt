# Host command-line tools, one folder each (found automatically); their shared code is host/.
stride_add_subdirectories()
