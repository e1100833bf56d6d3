/**
 * @file SameVolumes.h
 * @brief Test helper: where two octrees' cells differ (split levels and pyramids).
 */
#pragma once

#include "svx/octree/SplitVoxelVolume.h"

#include <string>

namespace svx::test
{

/// Empty when every level of both volumes holds the same cells; else the first difference.
inline std::string cellDifference(const SplitVoxelVolume& a, const SplitVoxelVolume& b)
{
  if (a.shapes().size() != b.shapes().size())
  {
    return "different numbers of levels";
  }
  for (size_t l = 0; l < a.levels.size(); ++l)
  {
    if (a.levels[l].dims != b.levels[l].dims || a.levels[l].blockSize != b.levels[l].blockSize)
    {
      return "split level " + std::to_string(l) + " has another shape";
    }
    for (size_t i = 0; i < a.levels[l].voxels.size(); ++i)
    {
      const SplitVoxel &u = a.levels[l].voxels[i], &v = b.levels[l].voxels[i];
      if (u.plane != v.plane || u.front != v.front || u.back != v.back)
      {
        return "split level " + std::to_string(l) + " voxel " + std::to_string(i);
      }
    }
  }
  for (const auto* pyramid : { &a.nearest, &a.linear })
  {
    const auto& other = pyramid == &a.nearest ? b.nearest : b.linear;
    if (pyramid->size() != other.size())
    {
      return "different numbers of pyramid levels";
    }
    for (size_t l = 0; l < pyramid->size(); ++l)
    {
      if ((*pyramid)[l].codes != other[l].codes)
      {
        return std::string(pyramid == &a.nearest ? "nearest" : "linear") + " level " + std::to_string(l);
      }
    }
  }
  return {};
}

} // namespace svx::test
