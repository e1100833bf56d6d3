#include "Store.h"

#include "StoreReader.h"
#include "StoreWriter.h"
#include "../octree/VolumeSource.h"

#include <filesystem>
#include <fstream>

namespace svx
{

const LevelSummary* StoreInfo::find(Representation representation, int level) const
{
  for (const LevelSummary& l : levels)
  {
    if (l.representation == representation && l.level == level)
    {
      return &l;
    }
  }
  return nullptr;
}

bool looksLikeSqlite(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  char header[16] = {};
  in.read(header, sizeof(header));
  return in.gcount() == 16 && std::string(header, 16) == std::string("SQLite format 3\0", 16);
}

bool isStorePath(const std::string& path)
{
  const size_t n = path.size();
  return looksLikeSqlite(path) || (n > 4 && path.compare(n - 4, 4, ".svx") == 0);
}

void removeStoreFiles(const std::string& path, bool keepMain)
{
  std::error_code ec;
  for (const char* suffix : { "", "-wal", "-shm", "-journal" })
  {
    if (*suffix || !keepMain)
    {
      std::filesystem::remove(path + suffix, ec);
    }
  }
}

StoreInfo readStoreInfo(const std::string& path)
{
  return StoreReader(path).info();
}

void writeStore(const std::string& path, const VolumeSource& volume, const TaskOptions& options)
{
  const bool baselines = volume.find(Representation::Nearest, 0) != nullptr;
  const VolumeInfo& info = volume.info();
  StoreWriter writer(path, info, info.kind(), volume.brickSize(), baselines, "", options);
  std::vector<LevelShape> shapes;
  for (const LevelSummary& level : volume.levels())
  {
    shapes.push_back({ level.representation, level.level, level.dims });
  }
  writer.create(info, shapes);
  for (const LevelShape& shape : shapes)
  {
    LevelRows rows;
    rows.representation = shape.representation;
    rows.level = shape.level;
    rows.dims = shape.dims;
    if (shape.representation == Representation::Split)
    {
      rows.split = volume.splitLevel(shape.level)->voxels;
    }
    else
    {
      rows.values = volume.valueLevel(shape.representation, shape.level)->codes;
    }
    writer.commit({ rows }, {}, writer.progress());
  }
  writer.finish();
}

void writeStore(const std::string& path, const SplitVoxelVolume& volume, const TaskOptions& options)
{
  // A source over the caller's volume, which outlives the call.
  writeStore(
    path, *memorySource(std::shared_ptr<const SplitVoxelVolume>(&volume, [](const SplitVoxelVolume*) {})), options);
}

SplitVoxelVolume readStore(const std::string& path, const TaskOptions& options)
{
  StoreReader reader(path);
  SplitVoxelVolume volume;
  volume.info = reader.info().volume;
  volume.brickSize = reader.info().brickSize;
  const size_t count = reader.info().levels.size();
  size_t done = 0;
  for (const LevelSummary& level : reader.info().levels)
  {
    if (level.representation == Representation::Split)
    {
      volume.levels.push_back(reader.readSplitLevel(level.level));
    }
    else
    {
      (level.representation == Representation::Nearest ? volume.nearest : volume.linear)
        .push_back(reader.readValueLevel(level.representation, level.level));
    }
    if (options.progress && !options.progress(static_cast<double>(++done) / count))
    {
      throw Cancelled();
    }
  }
  return volume;
}

} // namespace svx
