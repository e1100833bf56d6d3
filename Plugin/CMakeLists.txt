# The GUI's part, where ParaView's Qt components are found: a display switched to Split Voxel is
# coloured by its scalars (Client/). pvpython, pvbatch and pvserver load the plugin either way.
set(svx_ui_interfaces)
set(svx_ui_sources)
if (SVX_HAVE_PARAVIEW_QT)
  set(CMAKE_AUTOMOC ON)
  paraview_plugin_add_auto_start(
    CLASS_NAME pqSplitVoxelColoringBehavior
    INTERFACES svx_ui_interfaces
    SOURCES svx_ui_sources)
  list(APPEND svx_ui_sources Client/pqSplitVoxelColoringBehavior.cxx Client/pqSplitVoxelColoringBehavior.h)
endif ()

paraview_add_plugin(SplitVoxel
  VERSION "${PROJECT_VERSION}"
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  MODULES SplitVoxel::Filters SplitVoxel::Rendering SplitVoxel::Representations
  SERVER_MANAGER_XML SplitVoxel.xml SplitVoxelRepresentation.xml
  UI_INTERFACES ${svx_ui_interfaces}
  SOURCES ${svx_ui_sources}
  XML_DOCUMENTATION OFF)
if (svx_ui_sources)
  target_include_directories(SplitVoxel PRIVATE Client)
  target_link_libraries(SplitVoxel PRIVATE ParaView::pqComponents)
endif ()
