/**
 * @file VoxelSplits.h
 * @brief Level 1 of a label volume as splits of each cell's eight voxels (beyond the paper).
 *
 * The input knows a label boundary only to the voxel, and a cell of 2^3 voxels holds eight of
 * them: its plane says no more than which lie in front. So the fitted cell keeps its two
 * labels and takes the canonical plane (encoding/VoxelSplitCode.h) of the split that puts its
 * front label's voxels in front, where a plane makes that split, and otherwise of the split
 * its fitted plane makes; voxels of a third label go to the side the fitted plane gives them.
 * A uniform cell's plane becomes the lattice direction nearest its normal. The level then
 * reproduces every cell of two labels whose voxels a plane can split, and its bricks store one
 * byte a plane instead of four.
 */
#pragma once

#include "FitWindow.h"
#include "../SplitVoxel.h"

namespace svx
{

/// The cell of `window` (a block of 2^3 voxels) that `fitted` was fitted to, as a voxel split.
SplitVoxel asVoxelSplit(const SplitVoxel& fitted, const FitWindow& window);

} // namespace svx
