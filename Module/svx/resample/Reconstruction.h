/**
 * @file Reconstruction.h
 * @brief How faithfully a level gives back its input: sharp values at every input voxel centre
 * compared with the input.
 */
#pragma once

#include "../Parallel.h"
#include "../octree/SplitVoxelLevel.h"
#include "../encoding/ValueCodec.h"
#include "../Volume.h"

#include <cstddef>

namespace svx
{

struct ReconstructionStats
{
  size_t voxels = 0;
  /// Voxels whose resampled code equals the input's.
  size_t equal = 0;
  /// Mean absolute and root-mean-square error in data units (intensities; 0 for labels).
  double meanAbsError = 0.0;
  double rmsError = 0.0;

  double agreement() const { return voxels ? static_cast<double>(equal) / static_cast<double>(voxels) : 0.0; }
};

ReconstructionStats measureReconstruction(const SplitVoxelLevel& level, const VolumeView<uint16_t>& codes,
  const ValueCodec& codec, const TaskOptions& options = {});

} // namespace svx
