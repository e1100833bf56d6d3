#include "LevelLayout.h"

#include <stdexcept>

namespace svx
{

const char* representationName(Representation representation)
{
  switch (representation)
  {
    case Representation::Split:
      return "split";
    case Representation::Nearest:
      return "nearest";
    case Representation::Linear:
      return "linear";
  }
  return "?";
}

Representation representationFromName(const std::string& name)
{
  for (Representation r : { Representation::Split, Representation::Nearest, Representation::Linear })
  {
    if (name == representationName(r))
    {
      return r;
    }
  }
  throw std::invalid_argument("unknown representation '" + name + "' (expected split, nearest or linear)");
}

int levelOfBlockSize(int blockSize)
{
  int level = 0;
  while ((1 << level) < blockSize)
  {
    ++level;
  }
  return blockSize >= 1 && (1 << level) == blockSize ? level : -1;
}

int rootLevel(const Dims& volume, int brickSize, int firstLevel)
{
  int level = firstLevel;
  while (glm::any(glm::greaterThan(levelDims(volume, level), Dims(brickSize))))
  {
    ++level;
  }
  return level;
}

std::vector<LevelShape> octreeLevels(const Dims& volume, int blockSize, int brickSize, bool baselines, bool inputLevel)
{
  const int first = levelOfBlockSize(blockSize);
  if (first < 0)
  {
    throw std::invalid_argument("the block size of an octree must be a power of two, got " + std::to_string(blockSize));
  }
  const int root = rootLevel(volume, brickSize, first);
  std::vector<LevelShape> levels;
  for (int level = first; level <= root; ++level)
  {
    levels.push_back({ Representation::Split, level, levelDims(volume, level) });
  }
  if (baselines)
  {
    for (Representation r : { Representation::Nearest, Representation::Linear })
    {
      for (int level = 0; level <= root; ++level)
      {
        levels.push_back({ r, level, levelDims(volume, level) });
      }
    }
  }
  else if (inputLevel)
  {
    levels.push_back({ Representation::Linear, 0, volume });
  }
  return levels;
}

} // namespace svx
