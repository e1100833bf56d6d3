/**
 * @file VoxelSplitCode.h
 * @brief One byte for the plane of a cell of 2^3 voxels: the split of its eight voxels.
 *
 * A plane in a cell of eight voxels says, at the input's resolution, no more than which of
 * them lie in front of it. Of the 256 ways to split eight voxels, 102 are made by a plane
 * (besides "all" and "none"); each has one canonical plane here, the one of widest margin
 * between the two sets of voxel centres. A uniform cell's plane only gives the renderer its
 * normal (SplitVoxel.h); its canonical planes take the 26 directions of the voxel lattice, on
 * either side of the cell. So a cell's plane word, where it is one of these, fits one byte:
 *
 *   0            no plane;
 *   1 .. 52      a uniform cell's plane: lattice direction (code - 1) / 2, the cell on the
 *                plane's front side for odd codes and its back side for even ones;
 *   53 .. 154    a split cell's plane: the (code - 53)-th split, in increasing order of its
 *                mask (bit x + 2 y + 4 z set for the voxel at (x, y, z) in front).
 *
 * Level 1 of a label volume is made of these planes (fit/VoxelSplits.h), and its bricks store
 * the byte instead of the word (BrickCoding.h).
 */
#pragma once

#include "../SplitVoxel.h"

#include <array>
#include <cstdint>
#include <optional>

namespace svx::voxel_split
{

constexpr int UniformCodes = 52;
constexpr int SplitCodes = 102;
constexpr int FirstSplitCode = 1 + UniformCodes;
constexpr int CodeCount = FirstSplitCode + SplitCodes;

/// Which of a cell's eight voxel centres (local (x + 0.5) / 2 ...) lie strictly in front of
/// the plane: bit x + 2 y + 4 z.
uint8_t frontMask(const Plane& plane);

/// The canonical plane word of the split `mask`; nothing where no plane makes it (and for 0
/// and 255).
std::optional<uint32_t> splitWord(uint8_t mask);

/// The canonical word of a uniform cell's plane: the lattice direction nearest `normal`, the
/// plane touching the cell on the side `offset` puts it on (front where offset >= 0).
uint32_t uniformWord(const glm::vec3& normal, float offset);

/// The code of a split voxel's plane; nothing when its word is not a canonical one.
std::optional<uint8_t> encode(const SplitVoxel& voxel);

/// The plane word of every code (a code from FirstSplitCode on is a split cell's); one table,
/// so that decoding a brick indexes it instead of calling per cell.
const std::array<uint32_t, CodeCount>& codeWords();

} // namespace svx::voxel_split
