/**
 * @file ResampleKernel.h
 * @brief The per-sample step of resampling, shared by the CPU loop and the CUDA kernel.
 */
#pragma once

#include "HostDevice.h"
#include "SplitVoxelLevel.h"

namespace svx
{

SVX_HOSTDEV inline uint16_t resampleAt(const LevelView& view, int rate, int x, int y, int z)
{
  const glm::vec3 point = (glm::vec3(x, y, z) + 0.5f) / static_cast<float>(rate);
  return view.sample(point);
}

} // namespace svx
