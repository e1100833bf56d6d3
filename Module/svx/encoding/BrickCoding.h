/**
 * @file BrickCoding.h
 * @brief The byte form of a brick, compressed with zstd. Split voxels whose planes all have
 * a code (VoxelSplitCode.h, the cells of level 1 of a label volume): the plane codes, one
 * byte each, then front codes, then the back codes of the split voxels only. Other split
 * voxels: planes, then front codes, then back codes (4 + 2 * valueBytes bytes a voxel). The
 * frame's size tells the two apart. Pyramid cells: their codes (valueBytes each). Codes are
 * little-endian.
 */
#pragma once

#include "../SplitVoxel.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace svx
{

std::vector<uint8_t> encodeBrick(const std::vector<SplitVoxel>& voxels, int valueBytes);
std::vector<uint8_t> encodeValueBrick(const std::vector<uint16_t>& codes, int valueBytes);

/// A zstd frame of any bytes (the store's other blobs), and back; decompressBytes throws
/// std::runtime_error on a damaged frame, or one that declares more than maxBytes (which the
/// caller knows its data cannot exceed: a small damaged frame must not cost a large allocation).
std::vector<uint8_t> compressBytes(const std::vector<uint8_t>& raw);
std::vector<uint8_t> decompressBytes(const std::vector<uint8_t>& frame, size_t maxBytes);

/// Throw std::runtime_error when the bytes are not a brick of `count` cells.
std::vector<SplitVoxel> decodeBrick(const std::vector<uint8_t>& bytes, size_t count, int valueBytes);
std::vector<uint16_t> decodeValueBrick(const std::vector<uint8_t>& bytes, size_t count, int valueBytes);

} // namespace svx
