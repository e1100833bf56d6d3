# The VTK-free core: namespace svx. Its folders: the basic types at the top; encoding (value
# codes, plane words, brick bytes, checksums), fit (split voxels from voxels), octree (levels,
# their building, where they come from), store (the SQLite file), cache (the brick pool of
# out-of-core rendering), input (volume headers, generated volumes), resample (reconstruction
# on a grid), render (the ray caster), cuda, vdb (OpenVDB: meshes into labels).
set(svx_sources
  svx/Parallel.cpp
  svx/ScalarType.cpp
  svx/cache/BrickCache.cpp
  svx/cache/BrickPool.cpp
  svx/cache/BrickSlot.cpp
  svx/encoding/BrickCoding.cpp
  svx/encoding/ValueCodec.cpp
  svx/encoding/VoxelSplitCode.cpp
  svx/fit/BlockFit.cpp
  svx/fit/BlockRanges.cpp
  svx/fit/DirectLabelFit.cpp
  svx/fit/FitParameters.cpp
  svx/fit/FitWindow.cpp
  svx/fit/LabelStatistics.cpp
  svx/fit/VoxelSplits.cpp
  svx/fit/WindowKernels.cpp
  svx/input/Phantoms.cpp
  svx/input/VolumeHeader.cpp
  svx/octree/Conversion.cpp
  svx/octree/LevelLayout.cpp
  svx/octree/MemoryLevels.cpp
  svx/octree/OctreeBuilder.cpp
  svx/octree/Pieces.cpp
  svx/octree/Pyramid.cpp
  svx/octree/SplitVoxelLevel.cpp
  svx/octree/SplitVoxelVolume.cpp
  svx/octree/VolumeSource.cpp
  svx/render/CpuRays.cpp
  svx/render/DeviceBackend.cpp
  svx/render/DevicePool.cpp
  svx/render/LeafPlacement.cpp
  svx/render/SplitFieldCells.cpp
  svx/render/Renderer.cpp
  svx/render/CutSelection.cpp
  svx/resample/Reconstruction.cpp
  svx/resample/Resample.cpp
  svx/store/BrickRecords.cpp
  svx/store/Sqlite.cpp
  svx/store/Store.cpp
  svx/store/StoreReader.cpp
  svx/store/StoreSchema.cpp
  svx/store/StorePieces.cpp
  svx/store/StoreWriter.cpp
  svx/store/VolumeInfoJson.cpp
  svx/store/WriteLock.cpp)

# Shared: the VTK modules, the tool and the tests all use one copy.
add_library(svxcore SHARED ${svx_sources})
add_library(SplitVoxel::core ALIAS svxcore)
target_include_directories(svxcore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(svxcore
  PUBLIC glm::glm
  PRIVATE TBB::tbb SQLite::SQLite3 zstd::libzstd_shared nlohmann_json::nlohmann_json)
target_compile_options(svxcore PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

# OpenVDB's part (issue 12): meshes voxelized into label volumes, VDB files. VTK-free too.
add_library(svxvdb SHARED svx/vdb/MeshSurfacePlanes.cpp svx/vdb/MeshVoxelizer.cpp svx/vdb/MorphologicalClosing.cpp
  svx/vdb/VdbFile.cpp)
add_library(SplitVoxel::vdb ALIAS svxvdb)
target_link_libraries(svxvdb PUBLIC svxcore PRIVATE svx_openvdb)
target_compile_options(svxvdb PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
svx_exempt_from_alignment_checks(svxvdb)

# OpenImageIO's part (issue 12): image stacks as volumes. VTK-free too.
add_library(svximageio SHARED svx/imageio/ImageComparison.cpp svx/imageio/ImageStack.cpp)
add_library(SplitVoxel::imageio ALIAS svximageio)
target_link_libraries(svximageio PUBLIC svxcore PRIVATE svx_openimageio)
target_compile_options(svximageio PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

if (SVX_HAVE_CUDA)
  # Shared, one copy of the kernels and of the (static) CUDA runtime for the tool, the VTK
  # modules and the GPU benchmark; it needs no CUDA installed where it runs, only the driver.
  add_library(svxcuda SHARED svx/cuda/CudaBackend.cu svx/cuda/CudaDevice.cu svx/cuda/ResampleCuda.cu)
  add_library(SplitVoxel::cuda ALIAS svxcuda)
  target_link_libraries(svxcuda PUBLIC svxcore PRIVATE CUDA::cudart_static)
  target_compile_definitions(svxcuda PUBLIC SVX_HAVE_CUDA=1)
endif ()
