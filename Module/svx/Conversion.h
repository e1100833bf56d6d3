/**
 * @file Conversion.h
 * @brief Converting a whole in-memory volume into a level of split voxels.
 */
#pragma once

#include "FitParameters.h"
#include "Parallel.h"
#include "SplitVoxelVolume.h"
#include "ValueCodec.h"
#include "VolumeEncoding.h"

#include <stdexcept>
#include <vector>

namespace svx
{

/// Fits one split voxel per N^3 block of a code volume, in parallel.
SplitVoxelLevel fitLevel(const VolumeView<uint16_t>& codes, const ValueCodec& codec, const FitParameters& params,
  const TaskOptions& options = {});

/// Encodes values of type T and fits the finest level. Throws std::invalid_argument on bad input.
template<class T>
SplitVoxelVolume convertVolume(
  const T* values, const Dims& dims, VolumeKind kind, const FitParameters& params, const TaskOptions& options = {})
{
  const std::string problem = params.validate();
  if (!problem.empty())
  {
    throw std::invalid_argument(problem);
  }
  if (dims.x < 1 || dims.y < 1 || dims.z < 1)
  {
    throw std::invalid_argument("the volume has no voxels");
  }
  SplitVoxelVolume volume;
  volume.info.dims = dims;
  volume.info.scalarType = scalarTypeOf<T>();
  volume.info.fit = params;
  volume.info.codec = makeCodec(kind, values, voxelCount(dims));
  std::vector<uint16_t> codes(voxelCount(dims));
  encodeValues(values, codes.size(), volume.info.codec, codes.data());
  volume.levels.push_back(fitLevel({ codes.data(), dims }, volume.info.codec, params, options));
  return volume;
}

} // namespace svx
