# The ParaView plugin, built from the same VTK modules and one that needs ParaView: the
# representation (its own package: the plugin's modules are built under the plugin's name).
vtk_module_scan(
  MODULE_FILES "${CMAKE_SOURCE_DIR}/Plugin/Representations/vtk.module"
  REQUEST_MODULES SplitVoxel::Representations
  PROVIDES_MODULES svx_paraview_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${svx_paraview_modules}
  PACKAGE SplitVoxelParaView
  INSTALL_EXPORT SplitVoxelParaView
  INSTALL_HEADERS OFF
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/splitvoxel"
  LICENSE_DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/licenses/splitvoxel")
paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS svx_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  PLUGINS ${svx_plugins}
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${SVX_PLUGIN_LIBRARY_DESTINATION}"
  LIBRARY_SUBDIRECTORY "${SVX_PLUGIN_SUBDIRECTORY}"
  PLUGINS_FILE_NAME "splitvoxel.plugins.xml"
  INSTALL_HEADERS OFF)
# In the build folder it is under lib/ itself (the libraries' output folder).
set(SVX_PLUGIN_BUILD_DIR "${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/${SVX_PLUGIN_SUBDIRECTORY}/SplitVoxel")
