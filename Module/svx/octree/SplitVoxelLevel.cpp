#include "SplitVoxelLevel.h"

#include <algorithm>

namespace svx
{

size_t SplitVoxelLevel::splitCount() const
{
  return static_cast<size_t>(
    std::count_if(voxels.begin(), voxels.end(), [](const SplitVoxel& v) { return v.isSplit(); }));
}

double SplitVoxelLevel::splitFraction() const
{
  return voxels.empty() ? 0.0 : static_cast<double>(splitCount()) / static_cast<double>(voxels.size());
}

int SplitVoxelLevel::levelNumber() const
{
  int level = 0;
  for (int n = 1; n < blockSize; n *= 2)
  {
    ++level;
  }
  return (1 << level) == blockSize ? level : -1;
}

} // namespace svx
