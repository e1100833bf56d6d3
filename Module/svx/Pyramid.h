/**
 * @file Pyramid.h
 * @brief The steps from one level to the next coarser one: halving a value grid (nearest:
 * median, or most frequent label; linear: mean), and the dominant value of each split voxel,
 * which the paper's coarser split-voxel levels are fitted to.
 */
#pragma once

#include "LevelLayout.h"
#include "Parallel.h"
#include "SplitVoxel.h"
#include "ValueCodec.h"
#include "Volume.h"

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

/// The dominant code of each split voxel: the value that covers more of its block (4^3
/// samples; a tie goes to the front value).
std::vector<uint16_t> dominantCodes(const SplitVoxel* voxels, size_t count, const TaskOptions& options = {});

} // namespace svx
