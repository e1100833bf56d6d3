# The VTK-free core: namespace svx.
set(svx_sources
  svx/BlockFit.cpp
  svx/BlockRanges.cpp
  svx/BrickCoding.cpp
  svx/BrickRecords.cpp
  svx/Conversion.cpp
  svx/DirectLabelFit.cpp
  svx/FitParameters.cpp
  svx/FitWindow.cpp
  svx/LabelStatistics.cpp
  svx/LevelLayout.cpp
  svx/MemoryLevels.cpp
  svx/OctreeBuilder.cpp
  svx/Parallel.cpp
  svx/Phantoms.cpp
  svx/Pyramid.cpp
  svx/Reconstruction.cpp
  svx/render/CpuRenderer.cpp
  svx/render/CutSelection.cpp
  svx/render/MacroCells.cpp
  svx/Resample.cpp
  svx/ScalarType.cpp
  svx/Sqlite.cpp
  svx/SplitVoxelLevel.cpp
  svx/SplitVoxelVolume.cpp
  svx/Store.cpp
  svx/StoreReader.cpp
  svx/StoreSchema.cpp
  svx/StoreWriter.cpp
  svx/TransferFunctionTable.cpp
  svx/ValueCodec.cpp
  svx/VolumeHeader.cpp
  svx/VolumeInfoJson.cpp
  svx/VolumeSource.cpp
  svx/WindowKernels.cpp
  svx/WriteLock.cpp)

# Shared: the VTK modules, the tool and the tests all use one copy.
add_library(svxcore SHARED ${svx_sources})
add_library(SplitVoxel::core ALIAS svxcore)
target_include_directories(svxcore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(svxcore
  PUBLIC glm::glm
  PRIVATE TBB::tbb SQLite::SQLite3 zstd::libzstd_shared nlohmann_json::nlohmann_json)
target_compile_options(svxcore PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

if (SVX_HAVE_CUDA)
  add_library(svxcuda svx/cuda/ResampleCuda.cu svx/cuda/CudaDevice.cu)
  add_library(SplitVoxel::cuda ALIAS svxcuda)
  target_link_libraries(svxcuda PUBLIC svxcore PRIVATE CUDA::cudart_static)
  target_compile_definitions(svxcuda PUBLIC SVX_HAVE_CUDA=1)
endif ()
