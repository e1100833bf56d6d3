/**
 * @file CutSelection.h
 * @brief Choosing the octree cut for a view (DESIGN section 2): from the root down, a brick is
 * refined while its cells project larger than the pixel tolerance; bricks whose values are all
 * transparent under the transfer function (over the brick and every finer brick below it), or
 * cut away by clipping planes or cropping, are skipped. The leaves and a coarse index grid make
 * the spatial index that rays walk.
 */
#pragma once

#include "../octree/LevelLayout.h"
#include "TransferFunctionTable.h"
#include "../octree/VolumeSource.h"
#include "Camera.h"
#include "RayClip.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace svx
{

/// Which codes are visible (extinction > 0), asked for code ranges in constant time.
class VisibleCodes
{
public:
  /// every: each code counts as visible (blends other than composite).
  explicit VisibleCodes(const TransferFunctionTable& table, bool every = false);
  /// True when some code in [low, high] has extinction > 0.
  bool any(uint16_t low, uint16_t high) const;
  /// Visible codes below each code, for per-ray code (VisibleCodeView).
  VisibleCodeView view() const { return { Prefix.data(), static_cast<int>(Prefix.size()) - 1 }; }

private:
  std::vector<uint32_t> Prefix; ///< visible codes below each code
};

/// The bricks of one representation at every level, with the range of values each holds over
/// itself and every finer brick beneath it. Split levels of intensities that start above level
/// 0 have, beneath them, the input level (level 0 of the trilinear pyramid: the input's own
/// voxels) where the volume keeps one.
class OctreeIndex
{
public:
  OctreeIndex(const VolumeSource& volume, Representation representation);

  Representation representation() const { return Kind; }
  /// Split levels over the input level: level 0 is that (and not a split level).
  bool hasInputLevel() const { return InputLevel; }
  /// What a level's bricks are: the representation's, or the input level's (Linear).
  Representation levelRepresentation(int level) const
  {
    return InputLevel && level == 0 ? Representation::Linear : Kind;
  }
  int brickSize() const { return BrickSize; }
  const Dims& volumeDims() const { return VolumeDims; }
  int finestLevel() const { return Levels.front(); }
  int coarsestLevel() const { return Levels.back(); }
  bool hasLevel(int level) const;
  Dims brickGrid(int level) const;
  /// Values of the brick and all bricks below it.
  std::pair<uint16_t, uint16_t> subtreeRange(int level, const Dims& brick) const;

private:
  Representation Kind;
  bool InputLevel = false;
  int BrickSize;
  Dims VolumeDims;
  std::vector<int> Levels;                                        ///< ascending
  std::vector<std::vector<std::pair<uint16_t, uint16_t>>> Ranges; ///< by level, x-fastest bricks
};

struct CutLeaf
{
  int level = 0;
  Dims brick{ 0 };
};

struct Cut
{
  std::vector<CutLeaf> leaves;
  /// Leaf of each index cell (indexEdge voxels on a side), or -1 where nothing is visible.
  std::vector<int32_t> index;
  Dims indexDims{ 0 };
  int indexEdge = 1;
  /// Cells held by the leaves.
  size_t cells = 0;
};

struct CutRequest
{
  /// Refine while a cell projects larger than this many pixels.
  float pixelTolerance = 1.0f;
  /// Use this level everywhere instead (-1: choose by tolerance).
  int forcedLevel = -1;
  /// Split levels: refine into the input level where the octree has one.
  bool inputLevel = true;
};


/// The cut for a camera; the volume's voxel i is centred at origin + i spacing. Bricks that
/// `clip` cuts away whole (in the coordinates of origin and spacing) are left out.
Cut selectCut(const OctreeIndex& octree, const Camera& camera, const glm::vec3& origin, const glm::vec3& spacing,
  const VisibleCodes& visible, const CutRequest& request, const RayClip& clip = RayClip());

} // namespace svx
