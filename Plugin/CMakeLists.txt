paraview_add_plugin(SplitVoxel
  VERSION "${PROJECT_VERSION}"
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  MODULES SplitVoxel::Filters SplitVoxel::Rendering SplitVoxel::Representations
  SERVER_MANAGER_XML SplitVoxel.xml SplitVoxelRepresentation.xml
  XML_DOCUMENTATION OFF)
