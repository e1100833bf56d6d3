vtk_module_add_module(SplitVoxel::Rendering
  CLASSES
    vtkSplitVoxelTransferFunction)
vtk_module_link(SplitVoxel::Rendering PUBLIC svxcore)
