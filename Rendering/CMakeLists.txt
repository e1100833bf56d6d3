vtk_module_add_module(SplitVoxel::Rendering
  CLASSES
    vtkSplitVoxelTransferFunction
    vtkSplitVoxelVolumeMapper
  HEADERS
    vtkSplitVoxelCamera.h)
vtk_module_link(SplitVoxel::Rendering PUBLIC svxcore)
