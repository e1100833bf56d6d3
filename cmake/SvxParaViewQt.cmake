# The GUI's part of the plugin (Plugin/Client) links ParaView's Qt components. Their exported
# link interface names, through ParaView's readers and VTK's Qt module, packages that a plugin of
# the Remoting components alone never asks for: HDF5, NetCDF, libxml2, Boost and Qt's OpenGL
# module. Their shared libraries are only needed when the plugin is loaded, and ParaView's own
# package has installed them; so where their development files are absent, an empty stand-in of
# each target satisfies CMake's check of the link interface. SVX_HAVE_PARAVIEW_QT says whether
# the GUI's part is built.
set(SVX_HAVE_PARAVIEW_QT OFF)
if (TARGET ParaView::pqComponents)
  find_package(Qt5 QUIET COMPONENTS Core Gui Widgets Network)
  if (TARGET Qt5::Widgets)
    foreach (_svx_target IN ITEMS LibXml2::LibXml2 hdf5::hdf5 hdf5::hdf5_hl NetCDF::NetCDF Boost::boost
                                  Qt5::OpenGL)
      if (NOT TARGET ${_svx_target})
        add_library(${_svx_target} INTERFACE IMPORTED GLOBAL)
      endif ()
    endforeach ()
    set(SVX_HAVE_PARAVIEW_QT ON)
  endif ()
endif ()
if (NOT SVX_HAVE_PARAVIEW_QT)
  message(STATUS "SplitVoxel: ParaView's Qt components or Qt 5 not found, building the plugin without its GUI part")
endif ()
