/**
 * @file BrickRecords.h
 * @brief Cutting a level's rows into bricks with their statistics, and putting decoded bricks
 * back into dense rows: the step between LevelRows and the store's bricks table.
 */
#pragma once

#include "../octree/LevelSink.h"
#include "../Parallel.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace svx
{

/// Cells [lo, hi) of brick `coord` in a level grid of `dims`.
struct BrickBox
{
  Dims lo;
  Dims hi;
  size_t count() const { return voxelCount(hi - lo); }
};
BrickBox brickBox(const Dims& dims, int brickSize, const Dims& coord);

/// One brick as stored: statistics for skipping it, and its data unless it is uniform.
struct BrickRecord
{
  Representation representation = Representation::Split;
  int level = 0;
  Dims coord{ 0 };
  uint16_t minCode = 0; ///< smallest value code the brick holds (front or back)
  uint16_t maxCode = 0;
  bool empty = false; ///< every value is the data value 0 (air, background)
  size_t splitVoxels = 0;
  std::optional<uint16_t> uniformCode; ///< set when every cell holds this one value
  std::vector<uint8_t> data;           ///< BrickCoding.h; empty when uniform
};

/// The bricks of rows that start on a brick row, encoded in parallel. zeroCode: the code of
/// the data value 0, or -1.
std::vector<BrickRecord> encodeRowBricks(
  const LevelRows& rows, int brickSize, int valueBytes, int zeroCode, const TaskOptions& options = {});

/// Copies a decoded brick's cells into dense cells z in [zBegin, zEnd) of its level.
template<class T>
void placeBrick(
  const std::vector<T>& cells, const BrickBox& box, const Dims& levelDims, int zBegin, int zEnd, std::vector<T>& out)
{
  const Dims extent = box.hi - box.lo;
  const Dims outDims(levelDims.x, levelDims.y, zEnd - zBegin);
  for (int z = std::max(box.lo.z, zBegin); z < std::min(box.hi.z, zEnd); ++z)
  {
    for (int y = box.lo.y; y < box.hi.y; ++y)
    {
      const T* from = &cells[linearIndex(extent, 0, y - box.lo.y, z - box.lo.z)];
      std::copy(from, from + extent.x, &out[linearIndex(outDims, box.lo.x, y, z - zBegin)]);
    }
  }
}

} // namespace svx
