#include "DirectLabelFit.h"

#include "BlockFit.h"

#include <algorithm>
#include <utility>

namespace svx
{

namespace
{
/// ClassMoments counts are int: cells of 2^31 voxels and more count in units of 2^k voxels,
/// which leaves barycentres and shares as they are.
double countUnit(uint64_t total)
{
  double unit = 1.0;
  while (static_cast<double>(total) / unit > 1e9)
  {
    unit *= 2.0;
  }
  return unit;
}

/// The moments of `count` voxels whose columns at `level` sum to `columns`, in the cell's frame.
ClassMoments momentsOf(uint64_t count, const PositionColumns& columns, int level, double unit)
{
  const int n = static_cast<int>(static_cast<double>(count) / unit);
  const LabelMoment m{ 0, count, columns };
  return { glm::vec3(m.barycentre(level)) * static_cast<float>(n), n };
}

/// The 3^3 cells around `cell` that the rows hold: [lo, hi).
std::pair<Dims, Dims> neighbourhood(const LabelStatisticsRows& statistics, const Dims& cell)
{
  return { glm::max(cell - 1, Dims(0, 0, statistics.zBegin)),
    glm::min(cell + 2, Dims(statistics.dims.x, statistics.dims.y, statistics.zBegin + statistics.dims.z)) };
}

/// True when every cell around `cell` holds `code` alone (most cells of a level).
bool surroundedBy(const LabelStatisticsRows& statistics, const Dims& cell, uint16_t code)
{
  const auto [lo, hi] = neighbourhood(statistics, cell);
  for (int z = lo.z; z < hi.z; ++z)
    for (int y = lo.y; y < hi.y; ++y)
      for (int x = lo.x; x < hi.x; ++x)
      {
        const size_t c = statistics.cell(x, y, z);
        if (statistics.labelCount(c) != 1 || statistics.labels(c)[0].code != code)
        {
          return false;
        }
      }
  return true;
}

/// The labels of the 3^3 cells around `cell` (those the rows hold), in the cell's frame.
void gatherNeighbourhood(const LabelStatisticsRows& statistics, const Dims& cell, CellLabelSums& sums)
{
  const auto [lo, hi] = neighbourhood(statistics, cell);
  sums.clear();
  for (int z = lo.z; z < hi.z; ++z)
    for (int y = lo.y; y < hi.y; ++y)
      for (int x = lo.x; x < hi.x; ++x)
      {
        const size_t c = statistics.cell(x, y, z);
        const LabelMoment* labels = statistics.labels(c);
        // Columns from the first voxel of `cell`: 2 offset 2^level more per voxel.
        const PositionColumns shift = (int64_t(2) << statistics.level) * PositionColumns(Dims(x, y, z) - cell);
        for (int l = 0; l < statistics.labelCount(c); ++l)
        {
          const int64_t n = static_cast<int64_t>(labels[l].count);
          sums.add(labels[l].code, labels[l].count, labels[l].columns + shift * n);
        }
      }
}

const CellLabelSums::Sum* find(const CellLabelSums& sums, uint16_t code)
{
  for (const CellLabelSums::Sum& s : sums.sums())
  {
    if (s.code == code)
    {
      return &s;
    }
  }
  return nullptr;
}

/// The plane between two labels' voxels over the neighbourhood.
bool neighbourhoodPlane(
  const CellLabelSums::Sum& front, const CellLabelSums::Sum& back, int level, float minSeparation, Plane& plane)
{
  const double unit = countUnit(front.count + back.count);
  return planeFromMoments(momentsOf(front.count, front.columns, level, unit),
    momentsOf(back.count, back.columns, level, unit), minSeparation, plane);
}

/// A uniform cell keeps, for shading, the plane between its label and the most frequent other
/// label around it.
SplitVoxel uniformWithNeighbours(const CellLabelSums& around, uint16_t code, int level, float minSeparation)
{
  const CellLabelSums::Sum* own = find(around, code);
  const CellLabelSums::Sum* other = nullptr;
  for (const CellLabelSums::Sum& s : around.sums())
  {
    if (s.code != code && (!other || s.count > other->count))
    {
      other = &s;
    }
  }
  Plane plane;
  return own && other && neighbourhoodPlane(*own, *other, level, minSeparation, plane) ? uniformNear(code, plane)
                                                                                       : makeUniformVoxel(code);
}

} // namespace

SplitVoxel fitCellLabels(const LabelMoment* labels, int count, int level, float minSeparation, PlanePlacement placement)
{
  if (count == 0)
  {
    return SplitVoxel{};
  }
  if (count == 1)
  {
    return makeUniformVoxel(labels[0].code);
  }
  const LabelMoment& first = labels[0];
  const LabelMoment& second = labels[1];
  const double unit = countUnit(first.count + second.count);
  const ClassMoments front = momentsOf(first.count, first.columns, level, unit);
  const ClassMoments back = momentsOf(second.count, second.columns, level, unit);
  Plane plane;
  if (!planeFromMoments(front, back, minSeparation, plane))
  {
    return makeUniformVoxel(first.code);
  }
  return makeSplitVoxel(placedBy(placement, plane, front, back), first.code, second.code);
}

std::vector<SplitVoxel> fitLabelRows(
  const LabelStatisticsRows& statistics, int rowBegin, int rowEnd, const FitParameters& fit, const TaskOptions& options)
{
  const Dims rows(statistics.dims.x, statistics.dims.y, rowEnd - rowBegin);
  std::vector<SplitVoxel> voxels(voxelCount(rows));
  const float minSeparation = static_cast<float>(fit.separationThreshold / static_cast<double>(1 << statistics.level));
  parallelForRows(rows.y, rows.z, options,
    [&](int y, int row)
    {
      CellLabelSums around;
      const int z = rowBegin + row;
      for (int x = 0; x < rows.x; ++x)
      {
        const size_t c = statistics.cell(x, y, z);
        SplitVoxel voxel = fitCellLabels(
          statistics.labels(c), statistics.labelCount(c), statistics.level, minSeparation, fit.planePlacement);
        // Split cells keep their own planes: turning them to the neighbourhood's direction (as
        // BlockFitter::fitBlockInWindow does) steadies normals but misplaces thin and curved
        // structures (label disagreement up by a third on labels_frog).
        if (!voxel.isSplit() && !voxel.hasPlane() && !surroundedBy(statistics, Dims(x, y, z), voxel.front))
        {
          gatherNeighbourhood(statistics, Dims(x, y, z), around);
          voxel = uniformWithNeighbours(around, voxel.front, statistics.level, minSeparation);
        }
        voxels[linearIndex(rows, x, y, row)] = voxel;
      }
    });
  return voxels;
}

} // namespace svx
