/**
 * @file WindowBuilder.h
 * @brief Test helper: the fit window of the block at (1, 1, 1) of a small volume whose codes
 * come from a function of the voxel centre in that block's local frame.
 */
#pragma once

#include "svx/fit/FitWindow.h"

#include <functional>
#include <vector>

namespace svx::test
{

/// The volume is (3N)^3 voxels: block (1, 1, 1) has its whole window inside when M <= N.
inline FitWindow windowOf(const FitParameters& params, const std::function<uint16_t(const glm::vec3&)>& codeAt)
{
  const int n = params.blockSize;
  const Dims dims(3 * n);
  std::vector<uint16_t> codes(voxelCount(dims));
  for (int z = 0; z < dims.z; ++z)
  {
    for (int y = 0; y < dims.y; ++y)
    {
      for (int x = 0; x < dims.x; ++x)
      {
        const glm::vec3 local = (glm::vec3(x, y, z) + 0.5f - static_cast<float>(n)) / static_cast<float>(n);
        codes[linearIndex(dims, x, y, z)] = codeAt(local);
      }
    }
  }
  FitWindow window;
  window.gather(VolumeView<uint16_t>{ codes.data(), dims }, Dims(1), params);
  return window;
}

} // namespace svx::test
