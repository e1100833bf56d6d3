# cpack -G DEB (./setup.sh package): a Debian package of the installed tree under /usr. The
# libraries go to /usr/lib, the Python package to /usr/lib/python3.X/dist-packages (both on
# Debian's search paths), the plugin into ParaView's own plugin folder. The dependencies are
# Debian's ParaView (its VTK) and the shared libraries dpkg-shlibdeps finds the files need.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME splitvoxel)
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_CONTACT "Split-Voxel for VTK developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "Split-voxel volumes for VTK and ParaView: multiresolution octrees that keep sharp boundaries")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The package's own libraries need no package to provide them.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS
  "${CMAKE_BINARY_DIR}/lib")
# What dpkg-shlibdeps cannot see: the Python modules the package imports (paraview itself it finds).
set(CPACK_DEBIAN_PACKAGE_DEPENDS
  "python3-paraview (>= ${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}), python3-numpy")
# The package alone (never cmake --install) adds /etc/profile.d/splitvoxel.sh: ParaView then
# loads the plugin at start-up in every login session (PV_PLUGIN_PATH). Its own component,
# left out of a plain install; CPack installs it after everything else.
set(SVX_PACKAGE_PLUGIN_DIR "${CPACK_PACKAGING_INSTALL_PREFIX}/${SVX_PLUGIN_DESTINATION}")
configure_file("${CMAKE_SOURCE_DIR}/cmake/splitvoxel-profile.sh.in" "${CMAKE_BINARY_DIR}/package/splitvoxel.sh" @ONLY)
install(FILES "${CMAKE_BINARY_DIR}/package/splitvoxel.sh" DESTINATION /etc/profile.d COMPONENT deb EXCLUDE_FROM_ALL)
set(CPACK_INSTALL_CMAKE_PROJECTS "${CMAKE_BINARY_DIR};SplitVoxel;ALL;/;${CMAKE_BINARY_DIR};SplitVoxel;deb;/")
include(CPack)
