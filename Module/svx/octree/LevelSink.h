/**
 * @file LevelSink.h
 * @brief Where an octree build puts the rows it makes, and reads finished rows back from to
 * build the next level: memory (MemoryLevels.h) or a store on disk (StoreWriter.h).
 *
 * A direct coarse fit of labels (DirectLabelFit.h) also keeps each level's label statistics
 * there until the level above is built from them; they are a build's scratch, not part of the
 * result.
 */
#pragma once

#include "../fit/LabelStatistics.h"
#include "LevelLayout.h"
#include "../SplitVoxel.h"

#include <cstdint>
#include <vector>

namespace svx
{

/// Cells z in [zBegin, zBegin + dims.z) of one level, dense (x fastest), covering whole brick
/// rows (the last row may be short at the level's end).
struct LevelRows
{
  Representation representation = Representation::Split;
  int level = 0;
  int zBegin = 0;
  Dims dims{ 0 };
  std::vector<SplitVoxel> split; ///< Split
  std::vector<uint16_t> values;  ///< Nearest and Linear
};

/// How far a build got: per level, the brick rows (brick z) complete in every representation.
struct BuildProgress
{
  std::vector<int> rowsDone;
  bool complete = false;

  int rows(int level) const { return level < static_cast<int>(rowsDone.size()) ? rowsDone[level] : 0; }
};

class LevelSink
{
public:
  virtual ~LevelSink() = default;
  /// Keeps the rows, the label statistics of some cell rows and the progress they complete, all
  /// or none.
  virtual void commit(const std::vector<LevelRows>& rows, const std::vector<PackedLabelRow>& statistics,
    const BuildProgress& progress) = 0;
  /// Cells z in [zBegin, zEnd) of a level already committed, dense.
  virtual std::vector<SplitVoxel> readSplit(int level, int zBegin, int zEnd) = 0;
  virtual std::vector<uint16_t> readValues(Representation representation, int level, int zBegin, int zEnd) = 0;
  /// Label statistics of cell rows z in [zBegin, zEnd) of a level, committed earlier, in order.
  virtual std::vector<PackedLabelRow> readStatistics(int level, int zBegin, int zEnd) = 0;
  /// Forgets a level's label statistics, once nothing needs them.
  virtual void dropStatistics(int level) = 0;
  /// What an earlier, interrupted build left (nothing for a new sink).
  virtual BuildProgress progress() = 0;
  /// Called once every level is complete.
  virtual void finish() = 0;
};

} // namespace svx
