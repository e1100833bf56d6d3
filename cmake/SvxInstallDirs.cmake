# Where the installed files go (relative to the prefix), and the run paths by which they find
# the project's libraries relative to themselves, so that an installed tree needs neither the
# build folder nor LD_LIBRARY_PATH.

# The Python package where Debian's /usr/bin/python3 looks: lib/python3/dist-packages under
# /usr, lib/python3.X/dist-packages under /usr/local; under any other prefix, on PYTHONPATH.
if (CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(SVX_PYTHON_MODULE_DESTINATION "lib/python3/dist-packages")
else ()
  set(SVX_PYTHON_MODULE_DESTINATION "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages")
endif ()

# The plugin where ParaView's loader looks, relative to its executable: under the prefix /usr,
# Debian's ParaView's own plugin folder, where LoadDistributedPlugin("SplitVoxel") finds it.
set(SVX_PLUGIN_LIBRARY_DESTINATION "lib/${CMAKE_LIBRARY_ARCHITECTURE}")
set(SVX_PLUGIN_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins")
set(SVX_PLUGIN_DESTINATION "${SVX_PLUGIN_LIBRARY_DESTINATION}/${SVX_PLUGIN_SUBDIRECTORY}/SplitVoxel")

set(CMAKE_INSTALL_RPATH "$ORIGIN" "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
foreach (_svx_destination IN ITEMS "${SVX_PYTHON_MODULE_DESTINATION}/splitvoxel" "${SVX_PLUGIN_DESTINATION}")
  file(RELATIVE_PATH _svx_to_libraries "${CMAKE_INSTALL_PREFIX}/${_svx_destination}"
    "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}")
  list(APPEND CMAKE_INSTALL_RPATH "$ORIGIN/${_svx_to_libraries}")
endforeach ()
list(REMOVE_DUPLICATES CMAKE_INSTALL_RPATH)
