/**
 * @file SameVolumes.h
 * @brief Test helpers: where two octrees' cells differ (split levels and pyramids); whether a
 * box read from a volume is that part of it.
 */
#pragma once

#include "svx/octree/SplitVoxelVolume.h"

#include <string>
#include <vector>

namespace svx::test
{

/// How many values of `part` (the voxels [lo, hi) of a volume of dims d, x fastest) differ
/// from the volume's `values` there.
template<class T>
size_t boxMismatches(const std::vector<T>& values, const Dims& d, const glm::ivec3& lo, const glm::ivec3& hi,
  const std::vector<T>& part)
{
  size_t i = 0, wrong = 0;
  for (int z = lo.z; z < hi.z; ++z)
    for (int y = lo.y; y < hi.y; ++y)
      for (int x = lo.x; x < hi.x; ++x)
        wrong += part[i++] != values[x + size_t(d.x) * (y + size_t(d.y) * z)];
  return wrong;
}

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
