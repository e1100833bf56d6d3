/**
 * @file BrickCoding.h
 * @brief The byte form of a brick of split voxels: planes, then front codes, then back codes
 * (4 + 2 * valueBytes bytes a voxel, little-endian), compressed with zstd.
 */
#pragma once

#include "SplitVoxel.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace svx
{

std::vector<uint8_t> encodeBrick(const std::vector<SplitVoxel>& voxels, int valueBytes);

/// Throws std::runtime_error when the bytes are not a brick of `count` voxels.
std::vector<SplitVoxel> decodeBrick(const std::vector<uint8_t>& bytes, size_t count, int valueBytes);

} // namespace svx
