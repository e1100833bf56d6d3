/**
 * @file ResampleKernel.h
 * @brief The per-sample step of resampling, shared by the CPU loop and the CUDA kernel.
 */
#pragma once

#include "../HostDevice.h"
#include "../octree/SplitVoxelLevel.h"

namespace svx
{

/// Where output sample (x, y, z) lies, in input-voxel units, at `rate` samples per voxel.
SVX_HOSTDEV inline glm::vec3 samplePoint(int rate, int x, int y, int z)
{
  return (glm::vec3(x, y, z) + 0.5f) / static_cast<float>(rate);
}

SVX_HOSTDEV inline uint16_t resampleAt(const LevelView& view, int rate, int x, int y, int z)
{
  return view.sample(samplePoint(rate, x, y, z));
}

} // namespace svx
