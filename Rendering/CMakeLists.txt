vtk_module_add_module(SplitVoxel::Rendering
  CLASSES
    vtkSplitVoxelTransferFunction
    vtkSplitVoxelVolumeMapper
  PRIVATE_HEADERS
    vtkSplitVoxelCamera.h)
vtk_module_link(SplitVoxel::Rendering PUBLIC svxcore)
if (TARGET svxcuda)
  vtk_module_link(SplitVoxel::Rendering PRIVATE svxcuda)
endif ()
