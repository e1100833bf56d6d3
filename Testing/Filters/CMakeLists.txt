# C++ tests of the VTK modules, VTK's way: one function per file, one driver.
set(svx_vtk_tests
  TestSplitVoxelConverter.cxx
  TestSplitVoxelResampler.cxx
  TestSplitVoxelTransferFunction.cxx)
create_test_sourcelist(svx_vtk_test_sources svxVTKTests.cxx ${svx_vtk_tests})
add_executable(svxVTKTests ${svx_vtk_test_sources})
target_link_libraries(svxVTKTests PRIVATE SplitVoxel::Filters SplitVoxel::Rendering svxcore
  VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore)
foreach (test IN LISTS svx_vtk_tests)
  get_filename_component(name "${test}" NAME_WE)
  add_test(NAME "vtk.${name}" COMMAND svxVTKTests "${name}")
  set_tests_properties("vtk.${name}" PROPERTIES LABELS vtk SKIP_RETURN_CODE 125)
endforeach ()
