/**
 * @file LeafPlacement.h
 * @brief Where each leaf of a frame's cut is read from: its own brick in the brick cache or,
 * while that is not resident, its finest resident ancestor over the same voxels (no holes);
 * then the same on the device (DevicePool.h), where a brick may also wait for a later frame's
 * uploads.
 */
#pragma once

#include "../cache/BrickCache.h"
#include "CutSelection.h"
#include "DevicePool.h"
#include "RenderScene.h"

#include <optional>
#include <stdexcept>
#include <vector>

namespace svx
{

/// Puts the cut's leaves into slots of a pool (the brick cache's, then the device's): a leaf's
/// own brick, or its finest resident ancestor over the same voxels.
class LeafPlacer
{
public:
  /// `host`: a scene whose pool and mode are the brick cache's (where visible boxes are read).
  LeafPlacer(const VolumeInfo& info, const OctreeIndex& octree, Representation representation, const RenderScene& host);

  int root() const { return Octree.coarsestLevel(); }
  /// The brick a leaf is drawn from now.
  BrickKey key(const Leaf& l) const { return { Octree.levelRepresentation(l.level), l.level, l.lo / BrickSize }; }

  /// A leaf of the cut drawn from its own brick, in the brick cache's slot `slot`.
  Leaf own(const CutLeaf& leaf, int slot) const;

  /// Draws `l` from its finest ancestor that resident(key) gives a brick-cache slot for (the
  /// root's brick always is).
  template<class Resident>
  void fromAncestor(Leaf& l, const Resident& resident) const
  {
    for (int level = l.level + 1; level <= root(); ++level)
    {
      const Dims brick = l.boxLo / (BrickSize << level);
      if (Octree.hasLevel(level))
      {
        if (const std::optional<int> slot = resident(BrickKey{ Kind, level, brick }))
        {
          drawFrom(l, level, brick, *slot);
          return;
        }
      }
    }
    throw std::logic_error("Renderer: a leaf without a resident ancestor");
  }

private:
  void drawFrom(Leaf& l, int level, const Dims& brick, int slot) const;

  const VolumeInfo& Info;
  const OctreeIndex& Octree;
  Representation Kind;
  const RenderScene& Host;
  int BrickSize;
};

/// A brick cache and the device pool that mirrors it.
struct CacheOnDevice
{
  BrickCache* cache = nullptr;
  DevicePool* pool = nullptr;
};

/// Gives the leaves, placed in the brick caches' slots, the device's slots for their bricks,
/// coarse first (an ancestor is there before the bricks it stands for): resident, uploaded now
/// (within `uploadLimit` bytes for both pools, 0: any), or else the finest ancestor on the
/// device. `split`: the cut's levels; `input`: the input level's leaves (Leaf::input), absent
/// without one. Returns how many leaves an ancestor stands for.
size_t placeOnDevice(std::vector<Leaf>& leaves, const LeafPlacer& place, CacheOnDevice split, CacheOnDevice input,
  const VisibleCodes& visible, size_t uploadLimit);

} // namespace svx
