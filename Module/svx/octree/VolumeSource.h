/**
 * @file VolumeSource.h
 * @brief Where a converted volume's levels come from: memory, or a store on disk that is read
 * a level at a time when asked. vtkSplitVoxelImageData carries one of these.
 */
#pragma once

#include "SplitVoxelVolume.h"
#include "../store/Store.h"
#include "../store/StoreReader.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace svx
{

/// Reads single bricks, for the brick cache; each loading thread opens its own.
class BrickReader
{
public:
  virtual ~BrickReader() = default;
  /// A brick's cells, x fastest over brickBox(level dims, brickSize, coord); throws
  /// std::runtime_error when the level is absent or the brick unreadable.
  virtual std::vector<SplitVoxel> splitBrick(int level, const Dims& coord) = 0;
  virtual std::vector<uint16_t> valueBrick(Representation representation, int level, const Dims& coord) = 0;
};

class VolumeSource
{
public:
  virtual ~VolumeSource() = default;
  virtual const VolumeInfo& info() const = 0;
  /// Cells per brick edge of the build.
  virtual int brickSize() const = 0;
  /// Every level, split levels finest first, then the pyramids (bricks and stored bytes are
  /// zero for a volume in memory).
  virtual const std::vector<LevelSummary>& levels() const = 0;
  /// A level, loaded on first use; throws std::runtime_error when absent or unreadable.
  virtual std::shared_ptr<const SplitVoxelLevel> splitLevel(int level) const = 0;
  virtual std::shared_ptr<const ValueLevel> valueLevel(Representation representation, int level) const = 0;
  /// The store file behind the levels, or empty for memory.
  virtual std::string fileName() const { return {}; }
  /// Smallest and largest value code of every brick of a level (brickSize() cells on a side),
  /// bricks in x-fastest order.
  virtual std::vector<std::pair<uint16_t, uint16_t>> brickRanges(Representation representation, int level) const = 0;
  /// Stored bytes of every brick of a level (x-fastest): what each costs to read and draw. Empty
  /// for a volume in memory.
  virtual std::vector<size_t> brickBytes(Representation, int) const { return {}; }
  /// A reader of single bricks, independent of every other (its own store connection).
  virtual std::unique_ptr<BrickReader> openBrickReader() const = 0;

  const LevelSummary* find(Representation representation, int level) const;
  /// Level numbers of the split levels, finest first.
  std::vector<int> splitLevels() const;
};

std::shared_ptr<const VolumeSource> memorySource(std::shared_ptr<const SplitVoxelVolume> volume);

/// Opens a store (an incomplete one only when asked); throws StoreError when it cannot be read.
std::shared_ptr<const VolumeSource> storeSource(
  const std::string& path, StoreReader::Incomplete incomplete = StoreReader::Incomplete::Refuse);

} // namespace svx
