/**
 * @file Pyramid.h
 * @brief The steps from one level to the next coarser one: halving a value grid (nearest:
 * median, or most frequent label; linear: mean), and the dominant value of each split voxel,
 * which the paper's coarser split-voxel levels are fitted to.
 */
#pragma once

#include "LevelLayout.h"
#include "../Parallel.h"
#include "../SplitVoxel.h"
#include "../encoding/ValueCodec.h"
#include "../Volume.h"

#include <cstdint>
#include <vector>

namespace svx
{

/// Halves a slab of cells [z0, z0 + fine.dims.z) of a level: coarse cell (x, y, z) takes the 8
/// (fewer at the grid's end) fine cells 2(x, y, z) + {0, 1}^3; `fine` starts at an even z.
///  - Nearest, intensities: the lower median of the 8.
///  - Nearest, labels: the most frequent; ties go to a label whose value is not 0 (background),
///    then to the lower code, so that thin structures survive.
///  - Linear: the rounded mean.
std::vector<uint16_t> halveSlab(const VolumeView<uint16_t>& fine, Representation representation,
  const ValueCodec& codec, const TaskOptions& options = {});

/// Each split voxel of a slab (dims cells, x fastest) as 2^3 codes, its value at the centre of
/// each octant, in a grid of 2 dims: what a coarser level is fitted to, so that it sees where
/// the finer boundaries run and not only which value dominates each cell.
std::vector<uint16_t> octantCodes(const SplitVoxel* voxels, const Dims& dims, const TaskOptions& options = {});

} // namespace svx
