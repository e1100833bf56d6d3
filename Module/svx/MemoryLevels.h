/**
 * @file MemoryLevels.h
 * @brief A LevelSink that keeps every level in memory and hands them over as a
 * SplitVoxelVolume once the build is done.
 */
#pragma once

#include "LevelSink.h"
#include "SplitVoxelVolume.h"

namespace svx
{

class MemoryLevels : public LevelSink
{
public:
  /// Allocates every level of `shapes` for a volume described by `info`.
  MemoryLevels(const VolumeInfo& info, int brickSize, const std::vector<LevelShape>& shapes);

  void commit(const std::vector<LevelRows>& rows, const BuildProgress& progress) override;
  std::vector<SplitVoxel> readSplit(int level, int zBegin, int zEnd) override;
  std::vector<uint16_t> readValues(Representation representation, int level, int zBegin, int zEnd) override;
  BuildProgress progress() override { return Progress; }
  void finish() override { Progress.complete = true; }

  /// The built volume; the sink is empty afterwards.
  SplitVoxelVolume release();

private:
  SplitVoxelLevel& split(int level);
  ValueLevel& values(Representation representation, int level);

  SplitVoxelVolume Volume;
  BuildProgress Progress;
};

} // namespace svx
