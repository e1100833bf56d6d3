/**
 * @file LevelLayout.h
 * @brief Which levels an octree has. Level L has cells of 2^L input voxels on a side: level 0
 * is the input itself (nearest and trilinear pyramids only), the split-voxel levels start at
 * log2(N) and every level up to the root, whose grid fits one brick, is built.
 */
#pragma once

#include "../Volume.h"

#include <string>
#include <vector>

namespace svx
{

/// Split voxels (or pyramid cells) per brick edge, unless chosen otherwise (the paper's 32).
constexpr int DefaultBrickSize = 32;
/// The largest brick edge: a brick of split voxels is then 128 MiB decoded, which a store
/// reader must be able to hold at once.
constexpr int MaxBrickSize = 256;

enum class Representation
{
  Split,
  Nearest,
  Linear
};

/// "split", "nearest" or "linear".
const char* representationName(Representation representation);
/// Inverse of representationName; throws std::invalid_argument naming the bad value.
Representation representationFromName(const std::string& name);

struct LevelShape
{
  Representation representation = Representation::Split;
  int level = 0;
  Dims dims{ 0 };

  int edge() const { return 1 << level; }
};

/// Cells per axis of level L of a volume.
inline Dims levelDims(const Dims& volume, int level)
{
  return blockGridDims(volume, 1 << level);
}

/// log2 of a block size N; -1 unless N is a power of two.
int levelOfBlockSize(int blockSize);

/// The coarsest level: the first, from `firstLevel` on, whose grid fits one brick.
int rootLevel(const Dims& volume, int brickSize, int firstLevel);

/// Every level a build makes, finest first: split levels from log2(N) to the root, then, with
/// baselines, the nearest and linear pyramids from level 0 to the same root; without them but
/// with `inputLevel`, the input level alone (level 0 of the linear pyramid: the input's codes,
/// which renderers draw beneath the split levels when zoomed in).
std::vector<LevelShape> octreeLevels(
  const Dims& volume, int blockSize, int brickSize, bool baselines, bool inputLevel = false);

} // namespace svx
