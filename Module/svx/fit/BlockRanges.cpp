#include "BlockRanges.h"

#include <algorithm>

namespace svx
{

BlockRanges::BlockRanges(
  const SlabView<uint16_t>& codes, int blockSize, int rowBegin, int rowEnd, const TaskOptions& options)
  : Grid(blockGridDims(codes.dims, blockSize))
  , RowBegin(std::max(0, rowBegin))
  , RowEnd(std::min(Grid.z, rowEnd))
{
  const int rows = std::max(0, RowEnd - RowBegin);
  const size_t count = static_cast<size_t>(Grid.x) * Grid.y * rows;
  Low.assign(count, 0xFFFF);
  High.assign(count, 0);
  const int n = blockSize;
  parallelForRows(Grid.y, rows, options,
    [&](int by, int row)
    {
      const int bz = RowBegin + row;
      const int z0 = std::max(bz * n, codes.zBegin);
      const int z1 = std::min((bz + 1) * n, codes.zEnd);
      const int y0 = by * n;
      const int y1 = std::min(y0 + n, codes.dims.y);
      uint16_t* low = &Low[(static_cast<size_t>(row) * Grid.y + by) * Grid.x];
      uint16_t* high = &High[(static_cast<size_t>(row) * Grid.y + by) * Grid.x];
      for (int z = z0; z < z1; ++z)
      {
        for (int y = y0; y < y1; ++y)
        {
          const uint16_t* line = &codes.at(0, y, z);
          for (int x = 0; x < codes.dims.x; ++x)
          {
            const int bx = x / n;
            low[bx] = std::min(low[bx], line[x]);
            high[bx] = std::max(high[bx], line[x]);
          }
        }
      }
    });
}

std::pair<uint16_t, uint16_t> BlockRanges::around(const Dims& block, int reach) const
{
  const Dims lo = glm::max(block - reach, Dims(0, 0, RowBegin));
  const Dims hi = glm::min(block + reach + 1, Dims(Grid.x, Grid.y, RowEnd));
  uint16_t low = 0xFFFF;
  uint16_t high = 0;
  for (int z = lo.z; z < hi.z; ++z)
  {
    for (int y = lo.y; y < hi.y; ++y)
    {
      const size_t row = (static_cast<size_t>(z - RowBegin) * Grid.y + y) * Grid.x;
      for (int x = lo.x; x < hi.x; ++x)
      {
        low = std::min(low, Low[row + x]);
        high = std::max(high, High[row + x]);
      }
    }
  }
  return { low, high };
}

} // namespace svx
