# The VTK modules SplitVoxel::Filters and SplitVoxel::Rendering, and their Python package.
vtk_module_scan(
  MODULE_FILES
    "${CMAKE_SOURCE_DIR}/Filters/vtk.module"
    "${CMAKE_SOURCE_DIR}/Rendering/vtk.module"
  REQUEST_MODULES SplitVoxel::Filters SplitVoxel::Rendering
  PROVIDES_MODULES svx_vtk_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${svx_vtk_modules}
  INSTALL_EXPORT SplitVoxel
  INSTALL_HEADERS ON
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/splitvoxel"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/splitvoxel"
  LICENSE_DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/licenses/splitvoxel")

set(SVX_PYTHON_BUILD_DIR "")
if (TARGET VTK::WrappingPythonCore)
  vtk_module_wrap_python(
    MODULES ${svx_vtk_modules}
    TARGET SplitVoxel::Python
    WRAPPED_MODULES svx_python_modules
    PYTHON_PACKAGE "splitvoxel"
    MODULE_DESTINATION "${SVX_PYTHON_MODULE_DESTINATION}"
    BUILD_STATIC OFF
    INSTALL_HEADERS OFF)
  set(SVX_PYTHON_BUILD_DIR "${CMAKE_BINARY_DIR}/${SVX_PYTHON_MODULE_DESTINATION}")
  # vtk-dicom's pattern: a package __init__ that loads vtkmodules, then the wrapped modules.
  configure_file("${CMAKE_SOURCE_DIR}/Python/splitvoxel/__init__.py"
    "${SVX_PYTHON_BUILD_DIR}/splitvoxel/__init__.py" COPYONLY)
  install(FILES "${CMAKE_SOURCE_DIR}/Python/splitvoxel/__init__.py"
    DESTINATION "${SVX_PYTHON_MODULE_DESTINATION}/splitvoxel")
else ()
  message(STATUS "SplitVoxel: this VTK has no Python wrapping; the splitvoxel package is not built")
endif ()
