# cmake --install: the core libraries and headers, the VTK modules (installed by
# vtk_module_build), their Python package, the plugin, svx and the GPU benchmark, and a CMake
# package for find_package(SplitVoxel). The installed files find one another through run paths
# relative to themselves, never into the build folder.
include(CMakePackageConfigHelpers)

set(SVX_CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/splitvoxel")
set(SVX_HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/splitvoxel")

# The VTK-free core, exported beside the VTK modules (they link it publicly).
set(svx_core_targets svxcore svxvdb svximageio)
if (TARGET svxcuda)
  list(APPEND svx_core_targets svxcuda)
endif ()
set_target_properties(svxcore PROPERTIES EXPORT_NAME core)
set_target_properties(svxvdb PROPERTIES EXPORT_NAME vdb)
set_target_properties(svximageio PROPERTIES EXPORT_NAME imageio)
if (TARGET svxcuda)
  set_target_properties(svxcuda PROPERTIES EXPORT_NAME cuda)
endif ()
target_include_directories(svxcore PUBLIC "$<INSTALL_INTERFACE:${SVX_HEADERS_DESTINATION}>")
install(TARGETS ${svx_core_targets} EXPORT SplitVoxel
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(DIRECTORY "${CMAKE_SOURCE_DIR}/Module/svx" DESTINATION "${SVX_HEADERS_DESTINATION}"
  FILES_MATCHING PATTERN "*.h")

if (SVX_HAVE_VTK)
  install(TARGETS svx svxexpatfix
    LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
  install(EXPORT SplitVoxel NAMESPACE SplitVoxel:: FILE SplitVoxel-targets.cmake
    DESTINATION "${SVX_CMAKE_DESTINATION}")
  # The find_package calls for what the VTK modules depend on (VTK's components).
  vtk_module_export_find_packages(
    CMAKE_DESTINATION "${SVX_CMAKE_DESTINATION}"
    FILE_NAME "SplitVoxel-vtk-module-find-packages.cmake"
    MODULES ${svx_vtk_modules})
  configure_package_config_file("${CMAKE_SOURCE_DIR}/cmake/SplitVoxelConfig.cmake.in"
    "${CMAKE_BINARY_DIR}/package/SplitVoxelConfig.cmake"
    INSTALL_DESTINATION "${SVX_CMAKE_DESTINATION}")
  write_basic_package_version_file("${CMAKE_BINARY_DIR}/package/SplitVoxelConfigVersion.cmake"
    VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion)
  install(FILES "${CMAKE_BINARY_DIR}/package/SplitVoxelConfig.cmake"
    "${CMAKE_BINARY_DIR}/package/SplitVoxelConfigVersion.cmake"
    DESTINATION "${SVX_CMAKE_DESTINATION}")
endif ()
if (TARGET svx-gpu-bench)
  install(TARGETS svx-gpu-bench RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif ()
