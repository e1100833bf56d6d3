vtk_module_add_module(SplitVoxel::Representations
  CLASSES
    vtkSplitVoxelRepresentation)
