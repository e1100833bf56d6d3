# Libraries of the VTK-free core.
find_package(glm REQUIRED)
find_package(TBB REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(zstd REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
# OpenImageIO by its header and libraries: Debian's CMake config of it also demands OpenCV's
# headers and OIIO's command-line tools, which nothing here uses.
find_path(SVX_OIIO_INCLUDE_DIR OpenImageIO/imageio.h REQUIRED)
find_library(SVX_OIIO_LIBRARY OpenImageIO REQUIRED)
find_library(SVX_OIIO_UTIL_LIBRARY OpenImageIO_Util REQUIRED)
add_library(svx_openimageio INTERFACE IMPORTED)
target_include_directories(svx_openimageio INTERFACE "${SVX_OIIO_INCLUDE_DIR}")
target_link_libraries(svx_openimageio INTERFACE "${SVX_OIIO_LIBRARY}" "${SVX_OIIO_UTIL_LIBRARY}")
# OpenVDB by its header and library (Debian's FindOpenVDB module wants Blosc and more); its
# headers use Imath's half.
find_path(SVX_OPENVDB_INCLUDE_DIR openvdb/openvdb.h REQUIRED)
find_library(SVX_OPENVDB_LIBRARY openvdb REQUIRED)
find_package(Imath CONFIG REQUIRED)
add_library(svx_openvdb INTERFACE IMPORTED)
target_include_directories(svx_openvdb INTERFACE "${SVX_OPENVDB_INCLUDE_DIR}")
target_link_libraries(svx_openvdb INTERFACE "${SVX_OPENVDB_LIBRARY}" Imath::Imath TBB::tbb)
if (SVX_ENABLE_TESTING)
  find_package(GTest REQUIRED)
endif ()

# One VTK per build: ParaView's when ParaView is wanted and found, else a plain VTK >= 9.1.
set(SVX_HAVE_VTK OFF)
set(SVX_HAVE_PARAVIEW OFF)
if (SVX_ENABLE_VTK)
  if (SVX_ENABLE_PARAVIEW)
    # Only the components a plugin needs: asking for all of ParaView pulls in every optional
    # dependency of its VTK (HDF5, NetCDF, GDAL, FFmpeg, ...).
    find_package(ParaView QUIET COMPONENTS RemotingCore RemotingClientServerStream RemotingServerManager
      RemotingViews OPTIONAL_COMPONENTS pqCore pqComponents)
    if (ParaView_FOUND)
      set(SVX_HAVE_PARAVIEW ON)
      include("${CMAKE_CURRENT_LIST_DIR}/SvxParaViewQt.cmake")
    else ()
      message(STATUS "SplitVoxel: ParaView not found, building without the plugin")
    endif ()
  endif ()
  if (NOT SVX_HAVE_PARAVIEW AND NOT VTK_DIR)
    # Debian's ParaView ships its own VTK; prefer it so that one VTK serves every part.
    file(GLOB _svx_pv_vtk "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-*/vtk")
    if (_svx_pv_vtk)
      list(GET _svx_pv_vtk 0 VTK_DIR)
    endif ()
  endif ()
  # Every component a target here links, so that VTK finds their own dependencies (X11 for
  # RenderingOpenGL2) without ParaView's config having done it first.
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonExecutionModel IOImage IOXML IOLegacy IOGeometry IOPLY
    RenderingCore RenderingVolume RenderingOpenGL2 RenderingVolumeOpenGL2 InteractionStyle
    ImagingCore FiltersCore FiltersGeneral FiltersSources ParallelCore
    OPTIONAL_COMPONENTS WrappingPythonCore Python ParallelMPI)
  set(SVX_HAVE_VTK ON)
  find_package(Python3 COMPONENTS Interpreter)
endif ()
