#include "LabelStatistics.h"

#include "../encoding/BrickCoding.h"

#include <algorithm>
#include <stdexcept>

namespace svx
{

namespace
{
/// Makes rows [rowBegin, rowEnd) of a level of `dims` in parallel, one x-row of cells at a
/// time: cell(x, y, z, sums) adds what the cell holds to `sums`.
template<class Cell>
LabelStatisticsRows makeRows(
  int level, const Dims& dims, int rowBegin, int rowEnd, const TaskOptions& options, const Cell& cell)
{
  const int ny = dims.y;
  const int nz = rowEnd - rowBegin;
  std::vector<std::vector<LabelMoment>> rowMoments(static_cast<size_t>(ny) * nz);
  std::vector<std::vector<uint8_t>> rowSizes(rowMoments.size());
  parallelFor(rowMoments.size(), options,
    [&](size_t begin, size_t end)
    {
      CellLabelSums sums;
      for (size_t r = begin; r < end; ++r)
      {
        const int y = static_cast<int>(r % ny);
        const int z = rowBegin + static_cast<int>(r / ny);
        std::vector<LabelMoment>& moments = rowMoments[r];
        rowSizes[r].resize(static_cast<size_t>(dims.x));
        for (int x = 0; x < dims.x; ++x)
        {
          sums.clear();
          cell(x, y, z, sums);
          const size_t before = moments.size();
          sums.keepTop(moments);
          rowSizes[r][x] = static_cast<uint8_t>(moments.size() - before);
        }
      }
    });
  LabelStatisticsRows rows;
  rows.level = level;
  rows.zBegin = rowBegin;
  rows.dims = Dims(dims.x, dims.y, nz);
  size_t total = 0;
  for (const std::vector<LabelMoment>& m : rowMoments)
  {
    total += m.size();
  }
  rows.moments.reserve(total);
  rows.first.reserve(voxelCount(rows.dims) + 1);
  for (size_t r = 0; r < rowMoments.size(); ++r)
  {
    rows.moments.insert(rows.moments.end(), rowMoments[r].begin(), rowMoments[r].end());
    for (const uint8_t n : rowSizes[r])
    {
      rows.first.push_back(rows.first.back() + n);
    }
    std::vector<LabelMoment>().swap(rowMoments[r]);
  }
  return rows;
}

void putBytes(uint8_t*& out, uint64_t value, int bytes)
{
  for (int b = 0; b < bytes; ++b)
  {
    *out++ = static_cast<uint8_t>(value >> (8 * b));
  }
}

uint64_t getBytes(const uint8_t*& in, int bytes)
{
  uint64_t value = 0;
  for (int b = 0; b < bytes; ++b)
  {
    value |= static_cast<uint64_t>(*in++) << (8 * b);
  }
  return value;
}

constexpr size_t MomentBytes = 2 + 8 + 3 * 8;

/// The byte form of cells [c0, c1) of some rows.
std::vector<uint8_t> encodeCells(const LabelStatisticsRows& rows, size_t c0, size_t c1)
{
  const LabelMoment* first = rows.moments.data() + rows.first[c0];
  const LabelMoment* last = rows.moments.data() + rows.first[c1];
  std::vector<uint8_t> bytes((c1 - c0) + static_cast<size_t>(last - first) * MomentBytes);
  uint8_t* out = bytes.data();
  for (size_t c = c0; c < c1; ++c)
  {
    *out++ = static_cast<uint8_t>(rows.labelCount(c));
  }
  for (const LabelMoment* m = first; m != last; ++m)
  {
    putBytes(out, m->code, 2);
    putBytes(out, m->count, 8);
    for (int a = 0; a < 3; ++a)
    {
      putBytes(out, static_cast<uint64_t>(m->columns[a]), 8);
    }
  }
  return bytes;
}

bool holdsOneCode(const SlabView<uint16_t>& codes, const Dims& lo, const Dims& hi)
{
  const uint16_t first = codes.at(lo.x, lo.y, lo.z);
  for (int z = lo.z; z < hi.z; ++z)
  {
    for (int y = lo.y; y < hi.y; ++y)
    {
      const uint16_t* row = &codes.at(0, y, z);
      for (int x = lo.x; x < hi.x; ++x)
      {
        if (row[x] != first)
        {
          return false;
        }
      }
    }
  }
  return true;
}
} // namespace

void LabelStatisticsRows::append(const LabelStatisticsRows& next)
{
  const uint32_t offset = first.back();
  for (size_t i = 1; i < next.first.size(); ++i)
  {
    first.push_back(offset + next.first[i]);
  }
  moments.insert(moments.end(), next.moments.begin(), next.moments.end());
  dims.z += next.dims.z;
}

LabelStatisticsRows LabelStatisticsRows::rows(int z0, int z1) const
{
  LabelStatisticsRows out;
  out.level = level;
  out.zBegin = z0;
  out.dims = Dims(dims.x, dims.y, z1 - z0);
  const size_t c0 = cell(0, 0, z0);
  const size_t c1 = c0 + voxelCount(out.dims);
  out.first.reserve(c1 - c0 + 1);
  for (size_t c = c0 + 1; c <= c1; ++c)
  {
    out.first.push_back(first[c] - first[c0]);
  }
  out.moments.assign(moments.begin() + first[c0], moments.begin() + first[c1]);
  return out;
}

void CellLabelSums::add(uint16_t code, uint64_t count, const PositionColumns& columns)
{
  for (Sum& e : Sums)
  {
    if (e.code == code)
    {
      e.count += count;
      e.columns += columns;
      return;
    }
  }
  Sums.push_back({ code, count, columns });
}

void CellLabelSums::keepTop(std::vector<LabelMoment>& out)
{
  const auto moreFrequent = [](const Sum& a, const Sum& b)
  { return a.count != b.count ? a.count > b.count : a.code < b.code; };
  const size_t kept = std::min(Sums.size(), static_cast<size_t>(TopLabels));
  if (Sums.size() > 1)
  {
    std::partial_sort(Sums.begin(), Sums.begin() + static_cast<std::ptrdiff_t>(kept), Sums.end(), moreFrequent);
  }
  for (size_t i = 0; i < kept; ++i)
  {
    out.push_back({ Sums[i].code, Sums[i].count, Sums[i].columns });
  }
}

LabelStatisticsRows blockLabelStatistics(
  const SlabView<uint16_t>& codes, int blockSize, int rowBegin, int rowEnd, const TaskOptions& options)
{
  const Dims grid = blockGridDims(codes.dims, blockSize);
  int level = 0;
  while ((1 << level) < blockSize)
  {
    ++level;
  }
  return makeRows(level, grid, rowBegin, rowEnd, options,
    [&](int bx, int by, int bz, CellLabelSums& sums)
    {
      const Dims lo = Dims(bx, by, bz) * blockSize;
      const Dims hi = glm::min(lo + blockSize, codes.dims);
      const Dims extent = hi - lo;
      if (holdsOneCode(codes, lo, hi))
      {
        // Most blocks: one label, whose columns average the extent inside the volume.
        const uint64_t n = voxelCount(extent);
        sums.add(codes.at(lo.x, lo.y, lo.z), n, PositionColumns(extent) * static_cast<int64_t>(n));
        return;
      }
      for (int z = lo.z; z < hi.z; ++z)
      {
        for (int y = lo.y; y < hi.y; ++y)
        {
          const uint16_t* row = &codes.at(0, y, z);
          for (int x = lo.x; x < hi.x; ++x)
          {
            sums.add(row[x], 1, int64_t(2) * PositionColumns(x - lo.x, y - lo.y, z - lo.z) + int64_t(1));
          }
        }
      }
    });
}

LabelStatisticsRows mergeLabelStatistics(
  const LabelStatisticsRows& finer, const Dims& dims, int rowBegin, int rowEnd, const TaskOptions& options)
{
  const Dims fineEnd(finer.dims.x, finer.dims.y, finer.zBegin + finer.dims.z);
  // The last cell row of a level may have one child row.
  if (2 * rowBegin < finer.zBegin || 2 * rowEnd - 1 > fineEnd.z)
  {
    throw std::logic_error("mergeLabelStatistics: the finer rows do not cover the cells");
  }
  // A child's columns, moved from its first voxel to its parent's: 2 octant 2^level per voxel.
  const int64_t childEdge = int64_t(1) << finer.level;
  return makeRows(finer.level + 1, dims, rowBegin, rowEnd, options,
    [&](int x, int y, int z, CellLabelSums& sums)
    {
      for (int k = 2 * z; k < std::min(2 * z + 2, fineEnd.z); ++k)
        for (int j = 2 * y; j < std::min(2 * y + 2, fineEnd.y); ++j)
          for (int i = 2 * x; i < std::min(2 * x + 2, fineEnd.x); ++i)
          {
            const size_t child = finer.cell(i, j, k);
            const PositionColumns shift = int64_t(2) * childEdge * PositionColumns(i - 2 * x, j - 2 * y, k - 2 * z);
            const LabelMoment* labels = finer.labels(child);
            for (int l = 0; l < finer.labelCount(child); ++l)
            {
              const int64_t n = static_cast<int64_t>(labels[l].count);
              sums.add(labels[l].code, labels[l].count, labels[l].columns + shift * n);
            }
          }
    });
}

std::vector<uint8_t> encodeLabelStatistics(const LabelStatisticsRows& rows)
{
  return encodeCells(rows, 0, rows.cellCount());
}

LabelStatisticsRows decodeLabelStatistics(const std::vector<uint8_t>& bytes, int level, int zBegin, const Dims& dims)
{
  LabelStatisticsRows rows;
  rows.level = level;
  rows.zBegin = zBegin;
  rows.dims = dims;
  const size_t cells = voxelCount(dims);
  if (bytes.size() < cells)
  {
    throw std::runtime_error("label statistics are corrupted (too short)");
  }
  rows.first.reserve(cells + 1);
  for (size_t c = 0; c < cells; ++c)
  {
    if (bytes[c] > TopLabels)
    {
      throw std::runtime_error("label statistics are corrupted (too many labels in a cell)");
    }
    rows.first.push_back(rows.first.back() + bytes[c]);
  }
  if (bytes.size() != cells + rows.first.back() * MomentBytes)
  {
    throw std::runtime_error("label statistics are corrupted (wrong size)");
  }
  rows.moments.resize(rows.first.back());
  const uint8_t* in = bytes.data() + cells;
  for (LabelMoment& m : rows.moments)
  {
    m.code = static_cast<uint16_t>(getBytes(in, 2));
    m.count = getBytes(in, 8);
    for (int a = 0; a < 3; ++a)
    {
      m.columns[a] = static_cast<int64_t>(getBytes(in, 8));
    }
  }
  return rows;
}

void packLabelStatistics(const LabelStatisticsRows& rows, int z0, int z1, std::vector<PackedLabelRow>& out)
{
  const size_t slice = static_cast<size_t>(rows.dims.x) * static_cast<size_t>(rows.dims.y);
  for (int z = z0; z < z1; ++z)
  {
    const size_t c0 = rows.cell(0, 0, z);
    out.push_back({ rows.level, z, compressBytes(encodeCells(rows, c0, c0 + slice)) });
  }
}

LabelStatisticsRows unpackLabelStatistics(const std::vector<PackedLabelRow>& packed, const Dims& levelDims)
{
  LabelStatisticsRows rows;
  rows.dims = Dims(levelDims.x, levelDims.y, 0);
  if (!packed.empty())
  {
    rows.level = packed.front().level;
    rows.zBegin = packed.front().z;
  }
  for (const PackedLabelRow& p : packed)
  {
    if (p.level != rows.level || p.z != rows.zBegin + rows.dims.z)
    {
      throw std::runtime_error("label statistics rows do not follow each other");
    }
    const size_t cells = static_cast<size_t>(levelDims.x) * static_cast<size_t>(levelDims.y);
    rows.append(decodeLabelStatistics(decompressBytes(p.bytes, cells * (1 + TopLabels * MomentBytes)), p.level, p.z,
      Dims(levelDims.x, levelDims.y, 1)));
  }
  return rows;
}

} // namespace svx
