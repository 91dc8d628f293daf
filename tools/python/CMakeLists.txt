# stride-sweep and stride-tune (tools/stride-sweep, tools/stride-tune): Python launchers of the
# stride_tools package here (docs/sweeps.md). The build tree links them into bin/ beside the
# binaries they run; the install puts them in bin/ and the package in share/stride/python.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
foreach(tool IN ITEMS stride-sweep stride-tune)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/tools/${tool} ${PROJECT_BINARY_DIR}/bin/${tool} SYMBOLIC)
  install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/${tool} DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/stride_tools
        DESTINATION ${CMAKE_INSTALL_DATADIR}/stride/python PATTERN __pycache__ EXCLUDE)
