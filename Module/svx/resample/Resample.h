/**
 * @file Resample.h
 * @brief Sampling a level of split voxels back onto a regular grid of sharp value codes.
 */
#pragma once

#include "../octree/LevelLayout.h"
#include "../Parallel.h"
#include "../octree/SplitVoxelLevel.h"
#include "../octree/ValueLevel.h"
#include "../Volume.h"

#include <cstdint>
#include <vector>

namespace svx
{

/// Output grid of resampling a volume of `volumeDims` voxels at `rate` samples per voxel edge.
inline Dims resampledDims(const Dims& volumeDims, int rate)
{
  return volumeDims * rate;
}

/// Sample (i, j, k) of the output lies at ((i, j, k) + 0.5) / rate in input-voxel units, so
/// rate 1 samples every input voxel centre. `out` holds resampledDims(volumeDims, rate) codes.
void resampleLevel(
  const SplitVoxelLevel& level, const Dims& volumeDims, int rate, uint16_t* out, const TaskOptions& options = {});

/// The same for the box of samples [first, first + count) only: out holds voxelCount(count)
/// codes, sample first + (i, j, k) at index (i, j, k).
void resampleRegion(const SplitVoxelLevel& level, int rate, const Dims& first, const Dims& count, uint16_t* out,
  const TaskOptions& options = {});

/// The same from a pyramid level, reconstructed as `representation` says (Nearest: the cell's
/// value; Linear: trilinear between cell centres).
void resampleRegion(const ValueLevel& level, Representation representation, int rate, const Dims& first,
  const Dims& count, uint16_t* out, const TaskOptions& options = {});

} // namespace svx
