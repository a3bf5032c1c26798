# The HTML manual: `cmake --build build --target doc` writes build/doc/html/.
# Both the target and the test run scripts/doc.sh, which fails on any doxygen
# warning, and fails (the test does not skip) when doxygen is missing.
add_custom_target(doc
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/doc.sh ${PROJECT_BINARY_DIR}/doc
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Building the HTML manual with doxygen"
  VERBATIM)

if(GSS_BUILD_TESTS)
  add_test(NAME doc_builds_without_warnings
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/doc.sh ${PROJECT_BINARY_DIR}/doc_test)
endif()
