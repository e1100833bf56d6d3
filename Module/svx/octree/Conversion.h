/**
 * @file Conversion.h
 * @brief Converting a whole in-memory volume into a level of split voxels.
 */
#pragma once

#include "../Parallel.h"
#include "../encoding/ValueCodec.h"
#include "../encoding/VolumeEncoding.h"
#include "../fit/FitParameters.h"
#include "../fit/SurfacePlanes.h"
#include "LevelLayout.h"
#include "SplitVoxelVolume.h"

#include <memory>
#include <stdexcept>
#include <vector>

namespace svx
{

/// Fits one split voxel per N^3 block of a code volume, in parallel.
SplitVoxelLevel fitLevel(const VolumeView<uint16_t>& codes, const ValueCodec& codec, const FitParameters& params,
  const TaskOptions& options = {});

/// Fits the block rows [rowBegin, rowEnd) (block z) of a code volume from a slab of it that
/// holds their windows; the result has the level's x and y and rowEnd - rowBegin rows.
std::vector<SplitVoxel> fitRows(const SlabView<uint16_t>& codes, const ValueCodec& codec, const FitParameters& params,
  int rowBegin, int rowEnd, const TaskOptions& options = {});

struct OctreeOptions
{
  FitParameters fit;
  int brickSize = DefaultBrickSize;
  /// Also build the nearest and linear pyramids (level 0 = the input).
  bool baselines = false;
  /// Without baselines: keep the input level alone (level 0 of the linear pyramid), which the
  /// renderer draws beneath the split levels where their cells project larger than the tolerance.
  bool inputLevel = false;
  /// Labels: planes from the surface the labels came from (OctreeBuilder::setSurfacePlanes).
  std::shared_ptr<const SurfacePlanes> surfacePlanes;
};

/// Builds the octree of a whole in-memory code volume (made with info.codec), in memory.
SplitVoxelVolume buildOctree(
  const VolumeInfo& info, const uint16_t* codes, const OctreeOptions& octree, const TaskOptions& options = {});

/// Encodes a whole in-memory volume and builds its octree in memory (OctreeBuilder.h).
/// Throws std::invalid_argument on bad input or parameters.
template<class T>
SplitVoxelVolume buildOctree(
  const T* values, const Dims& dims, VolumeKind kind, const OctreeOptions& octree, const TaskOptions& options = {})
{
  if (dims.x < 1 || dims.y < 1 || dims.z < 1)
  {
    throw std::invalid_argument("the volume has no voxels");
  }
  VolumeInfo info;
  info.dims = dims;
  info.scalarType = scalarTypeOf<T>();
  info.fit = octree.fit.forKind(kind);
  info.codec = makeCodec(kind, values, voxelCount(dims));
  std::vector<uint16_t> codes(voxelCount(dims));
  encodeValues(values, codes.size(), info.codec, codes.data());
  return buildOctree(info, codes.data(), octree, options);
}

} // namespace svx
