# docs/tools.md holds every tool's exact --help text (scripts/gen-tools-doc.py): this test fails,
# with the diff, when a tool's flags and the document disagree. Host trees only: the cross trees
# build no tools. Regenerate with `scripts/gen-tools-doc.py` after changing a flag.
if(STRIDE_CORE_ONLY)
  return()
endif()
add_test(NAME docs_tools_help
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/gen-tools-doc.py --check
                 --bin ${CMAKE_BINARY_DIR}/bin --doc ${PROJECT_SOURCE_DIR}/docs/tools.md)
set_tests_properties(docs_tools_help PROPERTIES LABELS "host;docs" TIMEOUT 120)
