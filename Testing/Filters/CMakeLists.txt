# C++ tests of the VTK modules, VTK's way: one function per file, one driver. Those that open a
# window run under xvfb-run.
set(svx_vtk_tests
  TestSplitVoxelConverter.cxx
  TestSplitVoxelResampler.cxx
  TestSplitVoxelTransferFunction.cxx)
set(svx_vtk_window_tests
  TestSplitVoxelVolumeMapper.cxx)
create_test_sourcelist(svx_vtk_test_sources svxVTKTests.cxx ${svx_vtk_tests} ${svx_vtk_window_tests})
add_executable(svxVTKTests ${svx_vtk_test_sources})
target_link_libraries(svxVTKTests PRIVATE SplitVoxel::Filters SplitVoxel::Rendering svxcore
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS svxVTKTests MODULES VTK::RenderingOpenGL2)
foreach (test IN LISTS svx_vtk_tests)
  get_filename_component(name "${test}" NAME_WE)
  add_test(NAME "vtk.${name}" COMMAND svxVTKTests "${name}")
  set_tests_properties("vtk.${name}" PROPERTIES LABELS vtk SKIP_RETURN_CODE 125)
endforeach ()
foreach (test IN LISTS svx_vtk_window_tests)
  get_filename_component(name "${test}" NAME_WE)
  add_test(NAME "vtk.${name}" COMMAND ${SVX_XVFB} $<TARGET_FILE:svxVTKTests> "${name}")
  set_tests_properties("vtk.${name}" PROPERTIES LABELS "vtk;opengl" SKIP_RETURN_CODE 125
    RESOURCE_LOCK ${SVX_XSERVER_LOCK})
endforeach ()
