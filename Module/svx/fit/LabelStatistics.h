/**
 * @file LabelStatistics.h
 * @brief The most frequent labels under each cell of a level, with their voxel counts and
 * barycentres: what a direct coarse fit (DirectLabelFit.h) needs to know of the input.
 *
 * Counts and first moments add up, so the statistics of a level come from those of the level
 * below, eight cells to one, without reading the input again; both are integers, so a level is
 * the same however it was reached (from the input or merged). Each cell keeps its TopLabels
 * most frequent labels: the counts are exact while no cell holds more labels than that, and
 * otherwise the rarest ones are dropped on the way up. Between the levels of a build they wait
 * in the sink (LevelSink.h) packed, one compressed cell row at a time.
 */
#pragma once

#include "../Parallel.h"
#include "../Volume.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace svx
{

/// Labels kept per cell.
constexpr int TopLabels = 4;

/// Sums of voxel positions as integer columns: a voxel at offset o (in input voxels) from its
/// cell's first voxel counts 2 o + 1, and in a cell of level L lies at column / 2^(L+1) of the
/// cell's local frame (as FitWindow.h does for a window). Sums stay exact up to level 15.
using PositionColumns = glm::vec<3, int64_t>;

/// One label of a cell: how many input voxels of the cell hold it and the sum of their columns.
struct LabelMoment
{
  uint16_t code = 0;
  uint64_t count = 0;
  PositionColumns columns{ 0 };

  /// In the local frame of the cell (the cell is [0,1]^3) of this level.
  glm::dvec3 barycentre(int level) const
  {
    return glm::dvec3(columns) / (static_cast<double>(count) * static_cast<double>(int64_t(2) << level));
  }
};

/// The statistics of cell rows z in [zBegin, zBegin + dims.z) of one level (dims.x and dims.y
/// are the level's), cells x fastest: cell i holds moments[first[i]] to moments[first[i + 1]],
/// most frequent first (ties: lower code first).
struct LabelStatisticsRows
{
  int level = 0;
  int zBegin = 0;
  Dims dims{ 0 };
  std::vector<uint32_t> first{ 0 };
  std::vector<LabelMoment> moments;

  size_t cellCount() const { return first.size() - 1; }
  /// The cell of level coordinates (x, y, z), z within the rows.
  size_t cell(int x, int y, int z) const { return linearIndex(dims, x, y, z - zBegin); }
  const LabelMoment* labels(size_t cell) const { return moments.data() + first[cell]; }
  int labelCount(size_t cell) const { return static_cast<int>(first[cell + 1] - first[cell]); }
  /// Appends the rows that follow these.
  void append(const LabelStatisticsRows& next);
  /// A copy of the rows z in [z0, z1), which these hold.
  LabelStatisticsRows rows(int z0, int z1) const;
};

/// Sums labels with their positions, then keeps the most frequent: one cell's worth.
class CellLabelSums
{
public:
  struct Sum
  {
    uint16_t code;
    uint64_t count;
    PositionColumns columns; ///< in the cell's columns
  };

  void clear() { Sums.clear(); }
  /// count voxels of `code` whose columns (from the cell's first voxel) sum to `columns`.
  void add(uint16_t code, uint64_t count, const PositionColumns& columns);
  const std::vector<Sum>& sums() const { return Sums; }
  /// Appends the TopLabels most frequent labels to `out`.
  void keepTop(std::vector<LabelMoment>& out);

private:
  std::vector<Sum> Sums;
};

/// The statistics of block rows [rowBegin, rowEnd) of a code volume cut into blocks of
/// blockSize^3 voxels (those of level log2 blockSize); the slab must hold their voxels.
LabelStatisticsRows blockLabelStatistics(
  const SlabView<uint16_t>& codes, int blockSize, int rowBegin, int rowEnd, const TaskOptions& options = {});

/// Cell rows [rowBegin, rowEnd) of the level above `finer`, of `dims`: each cell sums its
/// eight children (fewer at the level's far edges), which `finer` must hold.
LabelStatisticsRows mergeLabelStatistics(
  const LabelStatisticsRows& finer, const Dims& dims, int rowBegin, int rowEnd, const TaskOptions& options = {});

/// The byte form a sink keeps: per cell its label count (one byte), then the labels
/// (code 2, count 8, columns 3 x 8 bytes, little-endian).
std::vector<uint8_t> encodeLabelStatistics(const LabelStatisticsRows& rows);
/// Inverse of encodeLabelStatistics for rows of `dims`; throws std::runtime_error on bytes that
/// do not fit them.
LabelStatisticsRows decodeLabelStatistics(const std::vector<uint8_t>& bytes, int level, int zBegin, const Dims& dims);

/// One cell row of a level's statistics as a sink keeps it: the byte form, zstd-compressed.
struct PackedLabelRow
{
  int level = 0;
  int z = 0;
  std::vector<uint8_t> bytes;
};

/// Packs the cell rows z in [z0, z1) of `rows`, one by one, onto `out`.
void packLabelStatistics(const LabelStatisticsRows& rows, int z0, int z1, std::vector<PackedLabelRow>& out);
/// The statistics of consecutive packed rows of one level, whose cells are `levelDims`; throws
/// std::runtime_error on rows that are damaged or do not follow each other.
LabelStatisticsRows unpackLabelStatistics(const std::vector<PackedLabelRow>& packed, const Dims& levelDims);

} // namespace svx
