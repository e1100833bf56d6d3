#include "VoxelSplits.h"

#include "../encoding/VoxelSplitCode.h"

#include <optional>

namespace svx
{

SplitVoxel asVoxelSplit(const SplitVoxel& fitted, const FitWindow& window)
{
  if (!fitted.hasPlane())
  {
    return fitted;
  }
  const Plane plane = decodePlane(fitted.plane);
  if (!fitted.isSplit())
  {
    SplitVoxel uniform = fitted;
    uniform.plane = voxel_split::uniformWord(plane.normal, plane.offset);
    return uniform;
  }
  // The fitted plane's split, with the voxels of either label put on their own side.
  uint8_t mask = voxel_split::frontMask(plane);
  const uint8_t planeMask = mask;
  for (const uint32_t i : window.blockIndices())
  {
    const uint16_t code = window.codes()[i];
    if (code != fitted.front && code != fitted.back)
    {
      continue;
    }
    const glm::vec3 p = window.position(i);
    const int bit = 1 << ((p.x > 0.5f ? 1 : 0) + (p.y > 0.5f ? 2 : 0) + (p.z > 0.5f ? 4 : 0));
    mask = static_cast<uint8_t>(code == fitted.front ? (mask | bit) : (mask & ~bit));
  }
  for (const uint8_t m : { mask, planeMask })
  {
    if (const std::optional<uint32_t> word = voxel_split::splitWord(m))
    {
      SplitVoxel v = fitted;
      v.plane = *word;
      return v;
    }
  }
  // The fitted plane leaves every voxel centre on one side: the cell holds that side's label.
  SplitVoxel uniform = makeUniformVoxel(planeMask == 0 ? fitted.back : fitted.front);
  uniform.plane = voxel_split::uniformWord(plane.normal, planeMask == 0 ? -1.0f : 1.0f);
  return uniform;
}

} // namespace svx
