# svx: the command-line tool (convert, info, resample, generate, demo).

# First in svx's link order so that it interposes XML_ParserCreate (see the file).
add_library(svxexpatfix SHARED ExpatReparseFix.cpp)
target_link_libraries(svxexpatfix PRIVATE ${CMAKE_DL_LIBS})

add_executable(svx
  main.cpp
  CommonOptions.cpp
  ConvertVolume.cpp
  MergeCommand.cpp
  MpiSession.cpp
  GeneratedVolumes.cpp
  GeneratedVolumeSource.cpp
  ImageFiles.cpp
  CompareCommand.cpp
  ConvertCommand.cpp
  DemoCommand.cpp
  GenerateCommand.cpp
  InfoCommand.cpp
  StreamingMetaImageReader.cpp
  RenderCommand.cpp
  RenderView.cpp
  ResampleCommand.cpp
  PlaneNormalError.cpp
  StatueScene.cpp
  StatuesCommand.cpp
  Progress.cpp
  StoreReport.cpp
  TransferFunctionFile.cpp
  TransferFunctionSpec.cpp
  VolumeFiles.cpp)
target_link_libraries(svx PRIVATE
  -Wl,--no-as-needed svxexpatfix -Wl,--as-needed
  SplitVoxel::Filters SplitVoxel::Rendering svxcore svxvdb svximageio svx_openimageio CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersSources VTK::IOGeometry VTK::IOPLY VTK::IOImage VTK::IOXML
  VTK::IOLegacy VTK::RenderingCore VTK::ParallelCore)
if (TARGET VTK::ParallelMPI)
  # mpirun -np N svx convert: each rank a piece (MpiSession.h).
  target_link_libraries(svx PRIVATE VTK::ParallelMPI)
  target_compile_definitions(svx PRIVATE SVX_HAVE_MPI)
endif ()
if (TARGET svxcuda)
  target_link_libraries(svx PRIVATE svxcuda)
endif ()
vtk_module_autoinit(TARGETS svx MODULES VTK::IOImage VTK::IOXML)
target_compile_options(svx PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
target_compile_definitions(svx PRIVATE SVX_VERSION="${PROJECT_VERSION}")
