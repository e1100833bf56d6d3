/**
 * @file ResampleCuda.h
 * @brief resampleLevel (Resample.h) on a CUDA device, with the same per-sample code.
 */
#pragma once

#include "../octree/SplitVoxelLevel.h"

#include <cstdint>

namespace svx::cuda
{

/// Same contract as svx::resampleLevel; throws std::runtime_error on a CUDA error.
void resampleLevel(const SplitVoxelLevel& level, const Dims& volumeDims, int rate, uint16_t* out);

} // namespace svx::cuda
