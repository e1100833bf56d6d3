# cmake --install: the core libraries and headers, the VTK modules (installed by
# vtk_module_build), their Python package, the plugin, svx and the GPU benchmark, and a CMake
# package for find_package(SplitVoxel). The installed files find one another through run paths
# relative to themselves, never into the build folder.
include(CMakePackageConfigHelpers)

set(SVX_CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/splitvoxel")
set(SVX_HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/splitvoxel")

# The VTK-free core, exported beside the VTK modules (they link it publicly).
# Exported as SplitVoxel::core, ::vdb, ::imageio and ::cuda, the names of their aliases.
set(svx_core_targets)
foreach (_svx_part IN ITEMS core vdb imageio cuda)
  if (TARGET svx${_svx_part})
    set_target_properties(svx${_svx_part} PROPERTIES EXPORT_NAME ${_svx_part})
    list(APPEND svx_core_targets svx${_svx_part})
  endif ()
endforeach ()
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
  # The VTK components the modules depend on, which the package's config finds: the private ones
  # too, since the exported libraries name them as what they link (and VTK finds their own
  # dependencies, X11 and GLEW for its OpenGL, only for the components asked for).
  set(SVX_VTK_COMPONENTS)
  foreach (_svx_module IN LISTS svx_vtk_modules)
    foreach (_svx_kind IN ITEMS depends private_depends)
      vtk_module_get_property(${_svx_module} PROPERTY INTERFACE_vtk_module_${_svx_kind} VARIABLE _svx_depends)
      foreach (_svx_depend IN LISTS _svx_depends)
        if (_svx_depend MATCHES "^VTK::(.+)$")
          list(APPEND SVX_VTK_COMPONENTS "${CMAKE_MATCH_1}")
        endif ()
      endforeach ()
    endforeach ()
  endforeach ()
  list(REMOVE_DUPLICATES SVX_VTK_COMPONENTS)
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
