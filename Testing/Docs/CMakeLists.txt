# The documentation (issue 30): every command and script of the README and docs/ is run, every
# link followed; every public method of the VTK classes is documented.
add_test(NAME docs.examples
  COMMAND ${SVX_XVFB} "${SVX_PYTHON}" -m pytest -q -p no:cacheprovider
    "${CMAKE_CURRENT_SOURCE_DIR}/test_doc_blocks.py")
set_tests_properties(docs.examples PROPERTIES LABELS docs TIMEOUT 1800 RESOURCE_LOCK ${SVX_XSERVER_LOCK}
  ENVIRONMENT "SVX_BUILD_DIR=${CMAKE_BINARY_DIR};SVX_DATA_DIR=${SVX_DATA_DIR}")
add_test(NAME docs.headers
  COMMAND "${SVX_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/check_header_docs.py" "${CMAKE_SOURCE_DIR}")
set_tests_properties(docs.headers PROPERTIES LABELS docs)
