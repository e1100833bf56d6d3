#include "StoreReader.h"

#include "StoreSchema.h"

#include "../InputFile.h"

#include <filesystem>

namespace svx
{

StoreReader::StoreReader(const std::string& path, Incomplete incomplete)
  : Path(path)
  , WhenIncomplete(incomplete)
{
  if (const std::string problem = inputFileProblem(path); !problem.empty())
  {
    throw StoreError(path + ": " + problem + (problem == "no such file" ? "" : ", so not a split-voxel store"));
  }
  std::error_code ec;
  const size_t fileBytes = static_cast<size_t>(std::filesystem::file_size(path, ec));
  if (!looksLikeSqlite(path))
  {
    throw StoreError(path + ": not a split-voxel store (not an SQLite file)");
  }
  Db = std::make_unique<SqliteDatabase>(path, SqliteDatabase::Mode::ReadOnly);
  // SQLite reads only the pages it needs: a file cut short can look whole until a reader
  // reaches its end. Its header knows how long it is (pages still in a WAL are beside it).
  SqliteStatement pages = Db->prepare("SELECT page_count * page_size FROM pragma_page_count, pragma_page_size");
  const uint64_t expected = pages.step() ? static_cast<uint64_t>(pages.integer(0)) : 0;
  if (fileBytes < expected && !std::filesystem::exists(path + "-wal", ec))
  {
    throw StoreError(path + ": the file is truncated (" + std::to_string(fileBytes) + " of " +
      std::to_string(expected) + " bytes)");
  }
  Info = store::readInfo(*Db);
  Info.fileBytes = fileBytes;
}

void StoreReader::requireComplete() const
{
  if (!Info.complete && WhenIncomplete == Incomplete::Refuse)
  {
    throw StoreError(Path + ": the store is incomplete (its conversion did not finish; run it again to resume)");
  }
}

SplitVoxelLevel StoreReader::readSplitLevel(int level)
{
  requireComplete();
  const std::lock_guard<std::mutex> lock(Mutex);
  const LevelSummary* shape = Info.find(Representation::Split, level);
  if (!shape)
  {
    throw StoreError(Path + ": the store has no split level " + std::to_string(level));
  }
  SplitVoxelLevel out;
  out.blockSize = 1 << level;
  out.dims = shape->dims;
  out.voxels = store::readSplitCells(*Db, Info, level, 0, shape->dims.z, missingCode());
  return out;
}

ValueLevel StoreReader::readValueLevel(Representation representation, int level)
{
  requireComplete();
  const std::lock_guard<std::mutex> lock(Mutex);
  const LevelSummary* shape = Info.find(representation, level);
  if (!shape || representation == Representation::Split)
  {
    throw StoreError(
      Path + ": the store has no " + representationName(representation) + " level " + std::to_string(level));
  }
  ValueLevel out;
  out.level = level;
  out.dims = shape->dims;
  out.codes = store::readValueCells(*Db, Info, representation, level, 0, shape->dims.z, missingCode());
  return out;
}

void StoreReader::visitBrickRows(
  Representation representation, int level, const std::function<void(size_t, const store::StoredBrick&)>& visit)
{
  requireComplete();
  const std::lock_guard<std::mutex> lock(Mutex);
  const LevelSummary* shape = Info.find(representation, level);
  if (!shape)
  {
    throw StoreError(
      Path + ": the store has no " + representationName(representation) + " level " + std::to_string(level));
  }
  const Dims grid = blockGridDims(shape->dims, Info.brickSize);
  SqliteStatement query = Db->prepare(
    "SELECT " + std::string(store::BrickColumns) + " FROM bricks WHERE representation = ? AND level = ?");
  query.bind(1, std::string(representationName(representation))).bind(2, level);
  while (query.step())
  {
    const store::StoredBrick b = store::readBrickRow(query, Path, representation, level, grid, false);
    visit(linearIndex(grid, b.coord.x, b.coord.y, b.coord.z), b);
  }
}

std::vector<std::pair<uint16_t, uint16_t>> StoreReader::readBrickRanges(Representation representation, int level)
{
  const LevelSummary* shape = Info.find(representation, level);
  std::vector<std::pair<uint16_t, uint16_t>> ranges(
    shape ? voxelCount(blockGridDims(shape->dims, Info.brickSize)) : 0, { 0xFFFF, 0 });
  visitBrickRows(representation, level, [&](size_t i, const store::StoredBrick& b)
    { ranges[i] = { static_cast<uint16_t>(b.minCode), static_cast<uint16_t>(b.maxCode) }; });
  return ranges;
}

std::vector<size_t> StoreReader::readBrickBytes(Representation representation, int level)
{
  const LevelSummary* shape = Info.find(representation, level);
  std::vector<size_t> bytes(shape ? voxelCount(blockGridDims(shape->dims, Info.brickSize)) : 0, 0);
  visitBrickRows(representation, level,
    [&](size_t i, const store::StoredBrick& b) { bytes[i] = static_cast<size_t>(b.dataBytes); });
  return bytes;
}

std::vector<SplitVoxel> StoreReader::readSplitBrick(int level, const Dims& coord)
{
  requireComplete();
  const std::lock_guard<std::mutex> lock(Mutex);
  return store::readSplitBrick(*Db, Info, level, coord, missingCode());
}

std::vector<uint16_t> StoreReader::readValueBrick(Representation representation, int level, const Dims& coord)
{
  requireComplete();
  const std::lock_guard<std::mutex> lock(Mutex);
  if (representation == Representation::Split)
  {
    throw StoreError(Path + ": split bricks are read with readSplitBrick");
  }
  return store::readValueBrick(*Db, Info, representation, level, coord, missingCode());
}

std::optional<uint16_t> StoreReader::missingCode() const
{
  if (Info.complete || WhenIncomplete == Incomplete::Refuse)
  {
    return std::nullopt;
  }
  const int zero = Info.volume.codec.zeroCode();
  return static_cast<uint16_t>(zero >= 0 ? zero : 0);
}

size_t StoreReader::check(const TaskOptions& options)
{
  const std::lock_guard<std::mutex> lock(Mutex);
  store::checkBricks(*Db, Info, options.progress);
  size_t bricks = 0;
  for (const LevelSummary& level : Info.levels)
  {
    bricks += level.bricks;
  }
  return bricks;
}

} // namespace svx
