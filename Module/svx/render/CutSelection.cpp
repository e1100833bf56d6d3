#include "CutSelection.h"

#include <algorithm>
#include <stdexcept>

namespace svx
{

VisibleCodes::VisibleCodes(const TransferFunctionTable& table, bool every)
  : Prefix(static_cast<size_t>(table.size()) + 1, 0)
{
  for (int c = 0; c < table.size(); ++c)
  {
    Prefix[static_cast<size_t>(c) + 1] =
      Prefix[static_cast<size_t>(c)] + (every || table[static_cast<uint16_t>(c)].a > 0.0f);
  }
}

bool VisibleCodes::any(uint16_t low, uint16_t high) const
{
  return view().any(low, high);
}

OctreeIndex::OctreeIndex(const VolumeSource& volume, Representation representation)
  : Kind(representation)
  , BrickSize(volume.brickSize())
  , VolumeDims(volume.info().dims)
{
  // Labels keep their split levels finest: their planes may come from the surface the labels
  // were made from, which the input's voxels have lost.
  InputLevel = representation == Representation::Split && volume.info().kind() != VolumeKind::Labels &&
    volume.find(Representation::Linear, 0) && !volume.find(Representation::Split, 0);
  for (const LevelSummary& l : volume.levels())
  {
    if (l.representation == representation || (InputLevel && l.representation == Representation::Linear && l.level == 0))
    {
      Levels.push_back(l.level);
    }
  }
  if (Levels.empty())
  {
    throw std::runtime_error(std::string("the volume has no ") + representationName(representation) + " levels");
  }
  std::sort(Levels.begin(), Levels.end());
  Ranges.resize(static_cast<size_t>(Levels.back()) + 1);
  for (int level : Levels)
  {
    Ranges[static_cast<size_t>(level)] = volume.brickRanges(levelRepresentation(level), level);
  }
  // Fold each level's ranges into the level above: a coarse brick stands for its subtree.
  for (size_t i = 1; i < Levels.size(); ++i)
  {
    const int fine = Levels[i - 1];
    const int coarse = Levels[i];
    const Dims fineGrid = brickGrid(fine);
    const Dims coarseGrid = brickGrid(coarse);
    const int ratio = 1 << (coarse - fine);
    for (int z = 0; z < fineGrid.z; ++z)
      for (int y = 0; y < fineGrid.y; ++y)
        for (int x = 0; x < fineGrid.x; ++x)
        {
          const auto& f = Ranges[static_cast<size_t>(fine)][linearIndex(fineGrid, x, y, z)];
          auto& c = Ranges[static_cast<size_t>(coarse)][linearIndex(coarseGrid, x / ratio, y / ratio, z / ratio)];
          c.first = std::min(c.first, f.first);
          c.second = std::max(c.second, f.second);
        }
  }
}

bool OctreeIndex::hasLevel(int level) const
{
  return std::binary_search(Levels.begin(), Levels.end(), level);
}

Dims OctreeIndex::brickGrid(int level) const
{
  return blockGridDims(levelDims(VolumeDims, level), BrickSize);
}

std::pair<uint16_t, uint16_t> OctreeIndex::subtreeRange(int level, const Dims& brick) const
{
  return Ranges[static_cast<size_t>(level)][linearIndex(brickGrid(level), brick.x, brick.y, brick.z)];
}

namespace
{
/// Voxels [lo, hi) that brick b of a level covers.
std::pair<Dims, Dims> brickVoxels(const OctreeIndex& octree, int level, const Dims& b)
{
  const int span = octree.brickSize() << level;
  const Dims lo = b * span;
  return { lo, glm::min(lo + span, octree.volumeDims()) };
}

/// The finest level below `level` that the octree has and the request takes, for refining into.
int nextFinerLevel(const OctreeIndex& octree, const CutRequest& request, int level)
{
  const bool noInput = octree.hasInputLevel() && !request.inputLevel;
  for (int l = level - 1; l >= octree.finestLevel(); --l)
  {
    if (octree.hasLevel(l) && !(noInput && l == 0))
    {
      return l;
    }
  }
  return -1;
}

/// How many pixels one cell of the level spans at the brick's nearest point to the camera.
float projectedCell(
  const Camera& camera, const glm::vec3& origin, const glm::vec3& spacing, int level, const Dims& lo, const Dims& hi)
{
  const glm::vec3 worldLo = origin + (glm::vec3(lo) - 0.5f) * spacing;
  const glm::vec3 worldHi = origin + (glm::vec3(hi) - 0.5f) * spacing;
  const glm::vec3 centre = 0.5f * (worldLo + worldHi);
  const float radius = 0.5f * glm::length(worldHi - worldLo);
  const float depth = glm::max(glm::dot(centre - camera.position, camera.forward) - radius, 1e-3f * radius);
  const float cell = static_cast<float>(1 << level) * glm::max(spacing.x, glm::max(spacing.y, spacing.z));
  return cell / camera.pixelSizeAt(depth);
}
} // namespace

Cut selectCut(const OctreeIndex& octree, const Camera& camera, const glm::vec3& origin, const glm::vec3& spacing,
  const VisibleCodes& visible, const CutRequest& request, const RayClip& clip)
{
  if (request.forcedLevel >= 0 &&
    (!octree.hasLevel(request.forcedLevel) ||
      (request.forcedLevel == 0 && octree.hasInputLevel() && !request.inputLevel)))
  {
    throw std::invalid_argument("the volume has no " + std::string(representationName(octree.representation())) +
      " level " + std::to_string(request.forcedLevel));
  }
  Cut cut;
  std::vector<CutLeaf> pending;
  const int root = octree.coarsestLevel();
  const Dims rootGrid = octree.brickGrid(root);
  for (int z = 0; z < rootGrid.z; ++z)
    for (int y = 0; y < rootGrid.y; ++y)
      for (int x = 0; x < rootGrid.x; ++x)
        pending.push_back({ root, Dims(x, y, z) });
  while (!pending.empty())
  {
    const CutLeaf brick = pending.back();
    pending.pop_back();
    const auto [low, high] = octree.subtreeRange(brick.level, brick.brick);
    if (!visible.any(low, high))
    {
      continue;
    }
    const auto [lo, hi] = brickVoxels(octree, brick.level, brick.brick);
    if (clip.active() &&
      boxCutAway(clip, origin + (glm::vec3(lo) - 0.5f) * spacing, origin + (glm::vec3(hi) - 0.5f) * spacing))
    {
      continue; // and every brick below it
    }
    const int finer = nextFinerLevel(octree, request, brick.level);
    const bool refine = finer >= 0 &&
      (request.forcedLevel >= 0 ? brick.level > request.forcedLevel
                                : projectedCell(camera, origin, spacing, brick.level, lo, hi) > request.pixelTolerance);
    if (!refine)
    {
      cut.leaves.push_back(brick);
      cut.cells += voxelCount(levelDims(hi - lo, brick.level));
      continue;
    }
    const Dims grid = octree.brickGrid(finer);
    const int ratio = 1 << (brick.level - finer);
    const Dims first = brick.brick * ratio;
    const Dims last = glm::min(first + ratio, grid);
    for (int z = first.z; z < last.z; ++z)
      for (int y = first.y; y < last.y; ++y)
        for (int x = first.x; x < last.x; ++x)
          pending.push_back({ finer, Dims(x, y, z) });
  }
  // The index grid at the finest leaf's brick size; every leaf fills the cells it covers.
  int finest = root;
  for (const CutLeaf& leaf : cut.leaves)
  {
    finest = std::min(finest, leaf.level);
  }
  cut.indexEdge = octree.brickSize() << finest;
  cut.indexDims = blockGridDims(octree.volumeDims(), cut.indexEdge);
  cut.index.assign(voxelCount(cut.indexDims), -1);
  // A fixed order (by level, then brick) makes the leaf ids the same whatever the traversal.
  std::sort(cut.leaves.begin(), cut.leaves.end(),
    [](const CutLeaf& a, const CutLeaf& b)
    {
      if (a.level != b.level)
        return a.level < b.level;
      if (a.brick.z != b.brick.z)
        return a.brick.z < b.brick.z;
      if (a.brick.y != b.brick.y)
        return a.brick.y < b.brick.y;
      return a.brick.x < b.brick.x;
    });
  for (size_t id = 0; id < cut.leaves.size(); ++id)
  {
    const CutLeaf& leaf = cut.leaves[id];
    const int ratio = 1 << (leaf.level - finest);
    const Dims first = leaf.brick * ratio;
    const Dims last = glm::min(first + ratio, cut.indexDims);
    for (int z = first.z; z < last.z; ++z)
      for (int y = first.y; y < last.y; ++y)
        for (int x = first.x; x < last.x; ++x)
          cut.index[linearIndex(cut.indexDims, x, y, z)] = static_cast<int32_t>(id);
  }
  return cut;
}

} // namespace svx
