#include "LeafPlacement.h"

#include <algorithm>

namespace svx
{

namespace
{
/// The leaf's box of visible macro cells, in cells.
void visibleBox(const CellGridView& g, Leaf& leaf)
{
  const Dims macroLo = leaf.lo / MacroCellEdge;
  const Dims macroHi = (leaf.hi + (MacroCellEdge - 1)) / MacroCellEdge;
  Dims lo = macroHi, hi = macroLo;
  for (int z = macroLo.z; z < macroHi.z; ++z)
    for (int y = macroLo.y; y < macroHi.y; ++y)
      for (int x = macroLo.x; x < macroHi.x; ++x)
      {
        if (g.macroCellVisible(Dims(x, y, z)))
        {
          lo = glm::min(lo, Dims(x, y, z));
          hi = glm::max(hi, Dims(x, y, z) + 1);
        }
      }
  if (hi.x <= lo.x)
  {
    leaf.visibleLo = leaf.visibleHi = leaf.lo; // nothing visible: an empty box
    return;
  }
  leaf.visibleLo = glm::clamp(lo * MacroCellEdge, leaf.lo, leaf.hi);
  leaf.visibleHi = glm::clamp(hi * MacroCellEdge, leaf.lo, leaf.hi);
}
} // namespace

LeafPlacer::LeafPlacer(
  const VolumeInfo& info, const OctreeIndex& octree, Representation representation, const RenderScene& host)
  : Info(info)
  , Octree(octree)
  , Kind(representation)
  , Host(host)
  , BrickSize(octree.brickSize())
{
}

Leaf LeafPlacer::own(const CutLeaf& leaf, int slot) const
{
  Leaf l;
  l.boxLo = leaf.brick * (BrickSize << leaf.level);
  l.boxHi = glm::min(l.boxLo + (BrickSize << leaf.level), levelDims(Info.dims, leaf.level) << leaf.level);
  drawFrom(l, leaf.level, leaf.brick, slot);
  return l;
}

void LeafPlacer::drawFrom(Leaf& l, int level, const Dims& brick, int slot) const
{
  const int edge = 1 << level;
  const Dims cells = levelDims(Info.dims, level);
  const Dims lo = brick * BrickSize;
  const Dims hi = glm::min(lo + BrickSize, cells);
  l.slot = slot;
  l.level = level;
  l.input = Octree.levelRepresentation(level) != Kind ? 1 : 0;
  l.levelDims = cells;
  l.slotOrigin = slotOrigin(brick, BrickSize);
  l.lo = glm::clamp(l.boxLo / edge, lo, hi);
  l.hi = glm::clamp((l.boxHi + (edge - 1)) / edge, lo, hi);
  if (slot >= 0)
  {
    visibleBox(leafCells(Host, l), l);
  }
}

size_t placeOnDevice(std::vector<Leaf>& leaves, const LeafPlacer& place, CacheOnDevice split, CacheOnDevice input,
  const VisibleCodes& visible, size_t uploadLimit)
{
  split.pool->beginFrame(visible, uploadLimit);
  if (input.pool)
  {
    input.pool->beginFrame(visible, uploadLimit);
  }
  std::vector<size_t> order(leaves.size());
  for (size_t i = 0; i < order.size(); ++i)
  {
    order[i] = i;
  }
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return leaves[a].level > leaves[b].level; });
  const auto onDevice = [&](const BrickKey& key) -> std::optional<int>
  {
    // The brick cache's slot (the visible box is read there), if the device has the brick too.
    const std::optional<int> host = split.cache->use(key);
    return host && split.pool->use(key, split.cache->slotData(*host), key.level == place.root()) ? host : std::nullopt;
  };
  size_t standIns = 0;
  bool inputLimited = false;
  for (const size_t i : order)
  {
    Leaf& l = leaves[i];
    const CacheOnDevice& home = l.input ? input : split;
    if (l.input && !inputLimited && uploadLimit)
    {
      // The input level's leaves come last (level 0): theirs is what the split levels left of
      // the frame's uploads.
      const size_t used = split.pool->bytesUploaded();
      input.pool->limitUploads(used < uploadLimit ? uploadLimit - used : 1);
      inputLimited = true;
    }
    if (const std::optional<int> slot =
          home.pool->use(place.key(l), home.cache->slotData(l.slot), l.level == place.root()))
    {
      l.slot = *slot;
      continue;
    }
    place.fromAncestor(l, onDevice);
    l.slot = *split.pool->use(place.key(l), split.cache->slotData(l.slot));
    ++standIns;
  }
  DevicePool::finishUploads(input.pool ? std::vector<DevicePool*>{ split.pool, input.pool }
                                       : std::vector<DevicePool*>{ split.pool });
  return standIns;
}

} // namespace svx
