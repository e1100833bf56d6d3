#include "SplitVoxelVolume.h"

namespace svx
{

const SplitVoxelLevel* SplitVoxelVolume::splitLevel(int level) const
{
  for (const SplitVoxelLevel& l : levels)
  {
    if (l.levelNumber() == level)
    {
      return &l;
    }
  }
  return nullptr;
}

const ValueLevel* SplitVoxelVolume::valueLevel(Representation representation, int level) const
{
  if (representation == Representation::Split)
  {
    return nullptr;
  }
  const std::vector<ValueLevel>& pyramid = representation == Representation::Linear ? linear : nearest;
  for (const ValueLevel& l : pyramid)
  {
    if (l.level == level)
    {
      return &l;
    }
  }
  return nullptr;
}

std::vector<LevelShape> SplitVoxelVolume::shapes() const
{
  std::vector<LevelShape> out;
  for (const SplitVoxelLevel& l : levels)
  {
    out.push_back({ Representation::Split, l.levelNumber(), l.dims });
  }
  for (const ValueLevel& l : nearest)
  {
    out.push_back({ Representation::Nearest, l.level, l.dims });
  }
  for (const ValueLevel& l : linear)
  {
    out.push_back({ Representation::Linear, l.level, l.dims });
  }
  return out;
}

} // namespace svx
