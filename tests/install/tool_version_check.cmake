# cmake -P tool_version_check.cmake -DVERSION=X -DTOOLS=path1,path2,...: every tool answers
# --version with one line "NAME VERSION" and exit 0.
string(REPLACE "," ";" TOOLS "${TOOLS}")
if(NOT TOOLS)
  message(FATAL_ERROR "no tools given")
endif()
foreach(tool IN LISTS TOOLS)
  get_filename_component(name ${tool} NAME)
  execute_process(COMMAND ${tool} --version RESULT_VARIABLE rc OUTPUT_VARIABLE out)
  if(NOT rc EQUAL 0 OR NOT out STREQUAL "${name} ${VERSION}\n")
    message(FATAL_ERROR
            "${name} --version: exit ${rc}, output '${out}' (want '${name} ${VERSION}')")
  endif()
  message(STATUS "${out}")
endforeach()
