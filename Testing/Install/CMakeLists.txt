# The installed tree and the Debian package (issue 14).
add_test(NAME install.examples
  COMMAND ${SVX_XVFB} "${SVX_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/test_installed_tree.py" "${CMAKE_BINARY_DIR}"
    "${CMAKE_SOURCE_DIR}")
set_tests_properties(install.examples PROPERTIES LABELS install TIMEOUT 900 RESOURCE_LOCK ${SVX_XSERVER_LOCK}
  ENVIRONMENT "PV_PLUGIN_PATH=" FAIL_REGULAR_EXPRESSION "Traceback|ERR\\|")
find_program(SVX_DPKG_DEB dpkg-deb)
find_program(SVX_DPKG_SHLIBDEPS dpkg-shlibdeps)
if (SVX_DPKG_DEB AND SVX_DPKG_SHLIBDEPS)
  add_test(NAME install.debian_package
    COMMAND "${SVX_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/test_debian_package.py" "${CMAKE_BINARY_DIR}")
  set_tests_properties(install.debian_package PROPERTIES LABELS install TIMEOUT 900)
endif ()
