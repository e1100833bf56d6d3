#include "BrickRecords.h"

#include "../encoding/BrickCoding.h"

#include <algorithm>

namespace svx
{

namespace
{
template<class T>
std::vector<T> cutBrick(const std::vector<T>& rows, const Dims& rowDims, int zBegin, const BrickBox& box)
{
  std::vector<T> out;
  out.reserve(box.count());
  for (int z = box.lo.z; z < box.hi.z; ++z)
  {
    for (int y = box.lo.y; y < box.hi.y; ++y)
    {
      const T* row = &rows[linearIndex(rowDims, 0, y, z - zBegin)];
      out.insert(out.end(), row + box.lo.x, row + box.hi.x);
    }
  }
  return out;
}

/// Sets the uniform and empty flags from the statistics; true when the brick needs its data.
/// A brick whose cells keep planes for shading is not uniform.
bool needsData(BrickRecord& brick, int zeroCode, bool planes = false)
{
  const bool uniform = brick.minCode == brick.maxCode && brick.splitVoxels == 0 && !planes;
  if (uniform)
  {
    brick.uniformCode = brick.minCode;
  }
  brick.empty = uniform && static_cast<int>(brick.minCode) == zeroCode;
  return !uniform;
}
} // namespace

BrickBox brickBox(const Dims& dims, int brickSize, const Dims& coord)
{
  const Dims lo = coord * brickSize;
  return { lo, glm::min(lo + brickSize, dims) };
}

std::vector<BrickRecord> encodeRowBricks(
  const LevelRows& rows, int brickSize, int valueBytes, int zeroCode, const TaskOptions& options)
{
  const Dims levelSize(rows.dims.x, rows.dims.y, rows.zBegin + rows.dims.z);
  const Dims grid = blockGridDims(Dims(rows.dims.x, rows.dims.y, rows.dims.z), brickSize);
  const int firstRow = rows.zBegin / brickSize;
  std::vector<BrickRecord> bricks(voxelCount(grid));
  parallelFor(bricks.size(), options,
    [&](size_t begin, size_t end)
    {
      for (size_t i = begin; i < end; ++i)
      {
        BrickRecord& brick = bricks[i];
        brick.representation = rows.representation;
        brick.level = rows.level;
        brick.coord = Dims(static_cast<int>(i % grid.x), static_cast<int>((i / grid.x) % grid.y),
          firstRow + static_cast<int>(i / (static_cast<size_t>(grid.x) * grid.y)));
        const BrickBox box = brickBox(levelSize, brickSize, brick.coord);
        if (rows.representation == Representation::Split)
        {
          const std::vector<SplitVoxel> voxels = cutBrick(rows.split, rows.dims, rows.zBegin, box);
          brick.minCode = 0xFFFF;
          bool planes = false;
          for (const SplitVoxel& v : voxels)
          {
            brick.minCode = std::min({ brick.minCode, v.front, v.back });
            brick.maxCode = std::max({ brick.maxCode, v.front, v.back });
            brick.splitVoxels += v.isSplit();
            planes = planes || v.hasPlane();
          }
          if (needsData(brick, zeroCode, planes))
          {
            brick.data = encodeBrick(voxels, valueBytes);
          }
        }
        else
        {
          const std::vector<uint16_t> codes = cutBrick(rows.values, rows.dims, rows.zBegin, box);
          const auto [lo, hi] = std::minmax_element(codes.begin(), codes.end());
          brick.minCode = *lo;
          brick.maxCode = *hi;
          if (needsData(brick, zeroCode))
          {
            brick.data = encodeValueBrick(codes, valueBytes);
          }
        }
      }
    });
  return bricks;
}

} // namespace svx
