/**
 * @file MemoryLevels.h
 * @brief A LevelSink that keeps every level in memory and hands them over as a
 * SplitVoxelVolume once the build is done.
 */
#pragma once

#include "LevelSink.h"
#include "SplitVoxelVolume.h"

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace svx
{

class MemoryLevels : public LevelSink
{
public:
  /// Allocates every level of `shapes` for a volume described by `info`.
  MemoryLevels(const VolumeInfo& info, int brickSize, const std::vector<LevelShape>& shapes);

  void commit(const std::vector<LevelRows>& rows, const std::vector<PackedLabelRow>& statistics,
    const BuildProgress& progress) override;
  std::vector<SplitVoxel> readSplit(int level, int zBegin, int zEnd) override;
  std::vector<uint16_t> readValues(Representation representation, int level, int zBegin, int zEnd) override;
  std::vector<PackedLabelRow> readStatistics(int level, int zBegin, int zEnd) override;
  void dropStatistics(int level) override;
  BuildProgress progress() override { return Progress; }
  void finish() override;

  /// The built volume; the sink is empty afterwards.
  SplitVoxelVolume release();

private:
  SplitVoxelLevel& split(int level);
  ValueLevel& values(Representation representation, int level);

  SplitVoxelVolume Volume;
  /// Label statistics by (level, cell row z).
  std::map<std::pair<int, int>, PackedLabelRow> Statistics;
  BuildProgress Progress;
};

} // namespace svx
