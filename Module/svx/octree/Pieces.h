/**
 * @file Pieces.h
 * @brief A volume in pieces, one for each rank of a parallel server: boxes of whole bricks, cut
 * k-d fashion (each box across its longest side, where the bricks' weights on either side are in
 * proportion to the pieces each side gets). The pieces are disjoint, cover the volume and are
 * convex, so that the ranks' pictures can be composited in depth order.
 */
#pragma once

#include "../Volume.h"

#include <utility>
#include <vector>

namespace svx
{

/// Voxels [lo, hi) of a volume; empty where lo == hi on some axis.
struct VoxelBox
{
  Dims lo{ 0 };
  Dims hi{ 0 };

  bool empty() const { return glm::any(glm::lessThanEqual(hi, lo)); }
  bool operator==(const VoxelBox& o) const { return lo == o.lo && hi == o.hi; }
};

/// `pieces` boxes of whole bricks (brickSize voxels on a side) of a volume of `volumeDims`
/// voxels, balanced by `weights`: one per brick of the grid, x fastest (what drawing the brick
/// costs a rank). Box i is piece i's; where there are more pieces than bricks,
/// the pieces beyond them are empty. Throws std::invalid_argument on a weight count that does not
/// match the grid or fewer than one piece.
std::vector<VoxelBox> splitIntoPieces(const Dims& volumeDims, int brickSize, const std::vector<double>& weights, int pieces);

/// Rows [first, second) of piece `piece` of `pieces` of `rows` (a level's brick rows, the
/// slabs of a parallel conversion: StorePieces.h): even runs, in order.
std::pair<int, int> pieceSlabs(int rows, int piece, int pieces);

} // namespace svx
