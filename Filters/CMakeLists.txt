vtk_module_add_module(SplitVoxel::Filters
  CLASSES
    vtkSplitVoxelConverter
    vtkSplitVoxelImageData
    vtkSplitVoxelImageStackReader
    vtkSplitVoxelReader
    vtkSplitVoxelResampler
    vtkSplitVoxelVDBReader
    vtkSplitVoxelVoxelizer
    vtkSplitVoxelWriter
  HEADERS
    vtkSplitVoxelScalarTypes.h
  SOURCES
    vtkSplitVoxelRanks.cxx
  PRIVATE_HEADERS
    vtkSplitVoxelPipeline.h
    vtkSplitVoxelRanks.h)
vtk_module_link(SplitVoxel::Filters PUBLIC svxcore PRIVATE svxvdb svximageio)
