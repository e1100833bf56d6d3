#include "MacroCells.h"

#include "SplitField.h"

#include <algorithm>

namespace svx
{

namespace
{
/// Folds every cell's codes into the macro cells within `apron` cells of it.
template<class Codes>
MacroRanges rangesOf(const Dims& dims, int apron, Codes codesAt)
{
  MacroRanges r;
  r.dims = (dims + (MacroCellEdge - 1)) / MacroCellEdge;
  r.low.assign(voxelCount(r.dims), 0xFFFF);
  r.high.assign(voxelCount(r.dims), 0);
  for (int z = 0; z < dims.z; ++z)
  {
    const int mz0 = std::max(z - apron, 0) / MacroCellEdge, mz1 = std::min(z + apron, dims.z - 1) / MacroCellEdge;
    for (int y = 0; y < dims.y; ++y)
    {
      const int my0 = std::max(y - apron, 0) / MacroCellEdge, my1 = std::min(y + apron, dims.y - 1) / MacroCellEdge;
      for (int x = 0; x < dims.x; ++x)
      {
        const int mx0 = std::max(x - apron, 0) / MacroCellEdge, mx1 = std::min(x + apron, dims.x - 1) / MacroCellEdge;
        uint16_t lo, hi;
        codesAt(linearIndex(dims, x, y, z), lo, hi);
        for (int mz = mz0; mz <= mz1; ++mz)
          for (int my = my0; my <= my1; ++my)
            for (int mx = mx0; mx <= mx1; ++mx)
            {
              const size_t m = linearIndex(r.dims, mx, my, mz);
              r.low[m] = std::min(r.low[m], lo);
              r.high[m] = std::max(r.high[m], hi);
            }
      }
    }
  }
  return r;
}
} // namespace

MacroRanges macroRanges(const SplitVoxel* cells, const Dims& dims, int apron)
{
  return rangesOf(dims, apron,
    [&](size_t i, uint16_t& lo, uint16_t& hi)
    {
      lo = std::min(cells[i].front, cells[i].back);
      hi = std::max(cells[i].front, cells[i].back);
    });
}

MacroRanges macroRanges(const uint16_t* cells, const Dims& dims, int apron)
{
  return rangesOf(dims, apron, [&](size_t i, uint16_t& lo, uint16_t& hi) { lo = hi = cells[i]; });
}

std::vector<float> cellMeans(const SplitVoxel* cells, const Dims& dims)
{
  std::vector<float> means(voxelCount(dims));
  for (size_t i = 0; i < means.size(); ++i)
  {
    means[i] = raycast::cellMean(cells[i]);
  }
  return means;
}

std::vector<uint8_t> visibleMacroCells(const MacroRanges& ranges, const VisibleCodes& visible)
{
  std::vector<uint8_t> out(ranges.low.size());
  for (size_t m = 0; m < out.size(); ++m)
  {
    out[m] = ranges.low[m] <= ranges.high[m] && visible.any(ranges.low[m], ranges.high[m]) ? 1 : 0;
  }
  return out;
}

} // namespace svx
