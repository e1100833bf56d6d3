paraview_add_plugin(SplitVoxel
  VERSION "${PROJECT_VERSION}"
  MODULES SplitVoxel::Filters SplitVoxel::Rendering
  SERVER_MANAGER_XML SplitVoxel.xml
  XML_DOCUMENTATION OFF)
