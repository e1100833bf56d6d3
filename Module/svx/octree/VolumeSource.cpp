#include "VolumeSource.h"

#include "../store/BrickRecords.h"
#include "../store/StoreReader.h"

#include <algorithm>
#include <map>
#include <mutex>
#include <stdexcept>

namespace svx
{

const LevelSummary* VolumeSource::find(Representation representation, int level) const
{
  for (const LevelSummary& l : levels())
  {
    if (l.representation == representation && l.level == level)
    {
      return &l;
    }
  }
  return nullptr;
}

std::vector<int> VolumeSource::splitLevels() const
{
  std::vector<int> out;
  for (const LevelSummary& l : levels())
  {
    if (l.representation == Representation::Split)
    {
      out.push_back(l.level);
    }
  }
  return out;
}

namespace
{
/// Ranges of the bricks of a dense level, computed from its cells.
template<class Cell, class Codes>
std::vector<std::pair<uint16_t, uint16_t>> rangesOf(
  const std::vector<Cell>& cells, const Dims& dims, int brickSize, const Codes& codes)
{
  const Dims grid = blockGridDims(dims, brickSize);
  std::vector<std::pair<uint16_t, uint16_t>> ranges(voxelCount(grid), { 0xFFFF, 0 });
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x)
      {
        auto& r = ranges[linearIndex(grid, x / brickSize, y / brickSize, z / brickSize)];
        const auto [lo, hi] = codes(cells[linearIndex(dims, x, y, z)]);
        r.first = std::min(r.first, lo);
        r.second = std::max(r.second, hi);
      }
  return ranges;
}

std::runtime_error missing(Representation representation, int level)
{
  return std::runtime_error(
    std::string("the volume has no ") + representationName(representation) + " level " + std::to_string(level));
}

/// Bricks copied out of the levels of a volume in memory.
class MemoryBrickReader : public BrickReader
{
public:
  MemoryBrickReader(std::shared_ptr<const SplitVoxelVolume> volume)
    : Volume(std::move(volume))
  {
  }

  std::vector<SplitVoxel> splitBrick(int level, const Dims& coord) override
  {
    const SplitVoxelLevel* l = Volume->splitLevel(level);
    if (!l)
    {
      throw missing(Representation::Split, level);
    }
    return copyBrick(l->voxels, l->dims, coord);
  }

  std::vector<uint16_t> valueBrick(Representation representation, int level, const Dims& coord) override
  {
    const ValueLevel* l = Volume->valueLevel(representation, level);
    if (!l)
    {
      throw missing(representation, level);
    }
    return copyBrick(l->codes, l->dims, coord);
  }

private:
  template<class Cell>
  std::vector<Cell> copyBrick(const std::vector<Cell>& cells, const Dims& dims, const Dims& coord) const
  {
    const BrickBox box = brickBox(dims, Volume->brickSize, coord);
    std::vector<Cell> out;
    out.reserve(box.count());
    for (int z = box.lo.z; z < box.hi.z; ++z)
      for (int y = box.lo.y; y < box.hi.y; ++y)
      {
        const auto row = cells.begin() + static_cast<std::ptrdiff_t>(linearIndex(dims, box.lo.x, y, z));
        out.insert(out.end(), row, row + (box.hi.x - box.lo.x));
      }
    return out;
  }

  std::shared_ptr<const SplitVoxelVolume> Volume;
};

/// Bricks read from a store through a connection of its own.
class StoreBrickReader : public BrickReader
{
public:
  StoreBrickReader(const std::string& path, StoreReader::Incomplete incomplete)
    : Reader(path, incomplete)
  {
  }

  std::vector<SplitVoxel> splitBrick(int level, const Dims& coord) override
  {
    return Reader.readSplitBrick(level, coord);
  }

  std::vector<uint16_t> valueBrick(Representation representation, int level, const Dims& coord) override
  {
    return Reader.readValueBrick(representation, level, coord);
  }

private:
  StoreReader Reader;
};

class MemorySource : public VolumeSource
{
public:
  explicit MemorySource(std::shared_ptr<const SplitVoxelVolume> volume)
    : Volume(std::move(volume))
  {
    for (const LevelShape& shape : Volume->shapes())
    {
      LevelSummary summary;
      summary.representation = shape.representation;
      summary.level = shape.level;
      summary.dims = shape.dims;
      if (shape.representation == Representation::Split)
      {
        summary.splitVoxels = Volume->splitLevel(shape.level)->splitCount();
      }
      Summaries.push_back(summary);
    }
  }

  const VolumeInfo& info() const override { return Volume->info; }
  int brickSize() const override { return Volume->brickSize; }
  const std::vector<LevelSummary>& levels() const override { return Summaries; }

  std::shared_ptr<const SplitVoxelLevel> splitLevel(int level) const override
  {
    const SplitVoxelLevel* l = Volume->splitLevel(level);
    if (!l)
    {
      throw missing(Representation::Split, level);
    }
    return std::shared_ptr<const SplitVoxelLevel>(Volume, l);
  }

  std::shared_ptr<const ValueLevel> valueLevel(Representation representation, int level) const override
  {
    const ValueLevel* l = Volume->valueLevel(representation, level);
    if (!l)
    {
      throw missing(representation, level);
    }
    return std::shared_ptr<const ValueLevel>(Volume, l);
  }

  std::vector<std::pair<uint16_t, uint16_t>> brickRanges(Representation representation, int level) const override
  {
    if (representation == Representation::Split)
    {
      const auto l = splitLevel(level);
      return rangesOf(l->voxels, l->dims, brickSize(),
        [](const SplitVoxel& v) { return std::make_pair(std::min(v.front, v.back), std::max(v.front, v.back)); });
    }
    const auto l = valueLevel(representation, level);
    return rangesOf(l->codes, l->dims, brickSize(), [](uint16_t c) { return std::make_pair(c, c); });
  }

  std::unique_ptr<BrickReader> openBrickReader() const override
  {
    return std::make_unique<MemoryBrickReader>(Volume);
  }

private:
  std::shared_ptr<const SplitVoxelVolume> Volume;
  std::vector<LevelSummary> Summaries;
};

/// Reads levels from the store when first asked, and keeps them while someone uses them.
class StoreSource : public VolumeSource
{
public:
  StoreSource(const std::string& path, StoreReader::Incomplete incomplete)
    : Reader(std::make_unique<StoreReader>(path, incomplete))
    , Path(path)
    , WhenIncomplete(incomplete)
  {
    if (!Reader->info().complete && incomplete == StoreReader::Incomplete::Refuse)
    {
      throw StoreError(path + ": the store is incomplete (its conversion did not finish; run it again to resume)");
    }
  }

  const VolumeInfo& info() const override { return Reader->info().volume; }
  int brickSize() const override { return Reader->info().brickSize; }
  const std::vector<LevelSummary>& levels() const override { return Reader->info().levels; }
  std::string fileName() const override { return Path; }

  std::shared_ptr<const SplitVoxelLevel> splitLevel(int level) const override
  {
    return cached(SplitCache, level, [&] { return Reader->readSplitLevel(level); });
  }

  std::vector<std::pair<uint16_t, uint16_t>> brickRanges(Representation representation, int level) const override
  {
    const std::lock_guard<std::mutex> lock(Mutex);
    return Reader->readBrickRanges(representation, level);
  }

  std::vector<size_t> brickBytes(Representation representation, int level) const override
  {
    const std::lock_guard<std::mutex> lock(Mutex);
    return Reader->readBrickBytes(representation, level);
  }

  std::unique_ptr<BrickReader> openBrickReader() const override
  {
    return std::make_unique<StoreBrickReader>(Path, WhenIncomplete);
  }

  std::shared_ptr<const ValueLevel> valueLevel(Representation representation, int level) const override
  {
    if (representation == Representation::Split)
    {
      throw missing(representation, level);
    }
    auto& cache = representation == Representation::Nearest ? NearestCache : LinearCache;
    return cached(cache, level, [&] { return Reader->readValueLevel(representation, level); });
  }

private:
  template<class T, class Load>
  std::shared_ptr<const T> cached(std::map<int, std::weak_ptr<const T>>& cache, int level, const Load& load) const
  {
    const std::lock_guard<std::mutex> lock(Mutex);
    if (std::shared_ptr<const T> held = cache[level].lock())
    {
      return held;
    }
    auto loaded = std::make_shared<const T>(load());
    cache[level] = loaded;
    return loaded;
  }

  std::unique_ptr<StoreReader> Reader;
  std::string Path;
  StoreReader::Incomplete WhenIncomplete;
  mutable std::mutex Mutex;
  mutable std::map<int, std::weak_ptr<const SplitVoxelLevel>> SplitCache;
  mutable std::map<int, std::weak_ptr<const ValueLevel>> NearestCache;
  mutable std::map<int, std::weak_ptr<const ValueLevel>> LinearCache;
};
} // namespace

std::shared_ptr<const VolumeSource> memorySource(std::shared_ptr<const SplitVoxelVolume> volume)
{
  return std::make_shared<MemorySource>(std::move(volume));
}

std::shared_ptr<const VolumeSource> storeSource(const std::string& path, StoreReader::Incomplete incomplete)
{
  return std::make_shared<StoreSource>(path, incomplete);
}

} // namespace svx
