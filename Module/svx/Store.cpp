#include "Store.h"

#include "BrickCoding.h"
#include "VolumeInfoJson.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace svx
{

namespace fs = std::filesystem;

namespace
{
const char* const Schema = R"sql(
CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE levels(level_index INTEGER PRIMARY KEY, block_size INTEGER NOT NULL,
  dim_x INTEGER NOT NULL, dim_y INTEGER NOT NULL, dim_z INTEGER NOT NULL,
  voxels INTEGER NOT NULL, split_voxels INTEGER NOT NULL);
CREATE TABLE bricks(level_index INTEGER NOT NULL, bx INTEGER NOT NULL, by INTEGER NOT NULL,
  bz INTEGER NOT NULL, uniform_code INTEGER, split_voxels INTEGER NOT NULL, data BLOB,
  PRIMARY KEY(level_index, bx, by, bz)) WITHOUT ROWID;
)sql";

/// The voxel range [lo, hi) of brick b in a grid of dims.
struct BrickRange
{
  Dims lo;
  Dims hi;
  size_t count() const { return voxelCount(hi - lo); }
};

BrickRange brickRange(const Dims& dims, int brickSize, const Dims& b)
{
  const Dims lo = b * brickSize;
  return { lo, glm::min(lo + brickSize, dims) };
}

std::vector<SplitVoxel> extractBrick(const SplitVoxelLevel& level, const BrickRange& r)
{
  std::vector<SplitVoxel> out;
  out.reserve(r.count());
  for (int z = r.lo.z; z < r.hi.z; ++z)
  {
    for (int y = r.lo.y; y < r.hi.y; ++y)
    {
      for (int x = r.lo.x; x < r.hi.x; ++x)
      {
        out.push_back(level.voxels[linearIndex(level.dims, x, y, z)]);
      }
    }
  }
  return out;
}

void insertBrick(SplitVoxelLevel& level, const BrickRange& r, const std::vector<SplitVoxel>& voxels)
{
  size_t i = 0;
  for (int z = r.lo.z; z < r.hi.z; ++z)
  {
    for (int y = r.lo.y; y < r.hi.y; ++y)
    {
      for (int x = r.lo.x; x < r.hi.x; ++x)
      {
        level.voxels[linearIndex(level.dims, x, y, z)] = voxels[i++];
      }
    }
  }
}

struct EncodedBrick
{
  Dims coord;
  bool uniform = false;
  uint16_t code = 0;
  size_t splitVoxels = 0;
  std::vector<uint8_t> data;
};

EncodedBrick encodeBrickAt(const SplitVoxelLevel& level, int brickSize, const Dims& b, int valueBytes)
{
  EncodedBrick brick;
  brick.coord = b;
  const std::vector<SplitVoxel> voxels = extractBrick(level, brickRange(level.dims, brickSize, b));
  brick.splitVoxels =
    static_cast<size_t>(std::count_if(voxels.begin(), voxels.end(), [](const SplitVoxel& v) { return v.isSplit(); }));
  const uint16_t first = voxels.front().front;
  brick.uniform = brick.splitVoxels == 0 &&
    std::all_of(voxels.begin(), voxels.end(), [&](const SplitVoxel& v) { return v.front == first; });
  if (brick.uniform)
  {
    brick.code = first;
  }
  else
  {
    brick.data = encodeBrick(voxels, valueBytes);
  }
  return brick;
}

std::string metaValue(SqliteDatabase& db, const std::string& key)
{
  SqliteStatement query = db.prepare("SELECT value FROM meta WHERE key = ?");
  query.bind(1, key);
  if (!query.step())
  {
    throw StoreError(db.path() + ": the store has no '" + key + "' entry");
  }
  return query.text(0);
}

int parseInt(const SqliteDatabase& db, const std::string& key, const std::string& text)
{
  try
  {
    size_t used = 0;
    const int value = std::stoi(text, &used);
    if (used == text.size())
    {
      return value;
    }
  }
  catch (const std::exception&)
  {
  }
  throw StoreError(db.path() + ": malformed '" + key + "' entry '" + text + "'");
}

/// Opens a store for reading and checks that it is one this build understands.
StoreInfo openStore(SqliteDatabase& db)
{
  if (!db.hasTable("meta"))
  {
    throw StoreError(db.path() + ": not a split-voxel store (no meta table)");
  }
  StoreInfo info;
  if (metaValue(db, "format") != "splitvoxel")
  {
    throw StoreError(db.path() + ": not a split-voxel store (wrong format tag)");
  }
  info.schemaVersion = parseInt(db, "schema_version", metaValue(db, "schema_version"));
  if (info.schemaVersion != StoreSchemaVersion)
  {
    throw StoreError(db.path() + ": store schema version " + std::to_string(info.schemaVersion) +
      " is not supported (this build reads version " + std::to_string(StoreSchemaVersion) + ")");
  }
  info.complete = metaValue(db, "complete") == "1";
  info.brickSize = parseInt(db, "brick_size", metaValue(db, "brick_size"));
  if (info.brickSize < 1)
  {
    throw StoreError(db.path() + ": malformed brick size");
  }
  try
  {
    info.volume = volumeInfoFromJson(metaValue(db, "volume"));
  }
  catch (const std::runtime_error& e)
  {
    throw StoreError(db.path() + ": " + e.what());
  }
  SqliteStatement levels =
    db.prepare("SELECT block_size, dim_x, dim_y, dim_z, voxels, split_voxels FROM levels ORDER BY level_index");
  while (levels.step())
  {
    StoreLevelInfo level;
    level.blockSize = static_cast<int>(levels.integer(0));
    level.dims = Dims(levels.integer(1), levels.integer(2), levels.integer(3));
    level.voxels = static_cast<size_t>(levels.integer(4));
    level.splitVoxels = static_cast<size_t>(levels.integer(5));
    if (level.blockSize < 1 || glm::any(glm::lessThan(level.dims, Dims(1))) || level.voxels != voxelCount(level.dims))
    {
      throw StoreError(db.path() + ": malformed level table");
    }
    info.levels.push_back(level);
  }
  SqliteStatement bricks = db.prepare("SELECT level_index, COUNT(*), SUM(data IS NULL), "
                                      "COALESCE(SUM(LENGTH(data)), 0) FROM bricks GROUP BY level_index");
  while (bricks.step())
  {
    const int64_t index = bricks.integer(0);
    if (index < 0 || index >= static_cast<int64_t>(info.levels.size()))
    {
      throw StoreError(db.path() + ": a brick belongs to no level");
    }
    StoreLevelInfo& level = info.levels[static_cast<size_t>(index)];
    level.bricks = static_cast<size_t>(bricks.integer(1));
    level.uniformBricks = static_cast<size_t>(bricks.integer(2));
    level.storedBytes = static_cast<size_t>(bricks.integer(3));
  }
  return info;
}

void checkReadable(const std::string& path)
{
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
  {
    throw StoreError(path + ": no such file");
  }
  if (!looksLikeSqlite(path))
  {
    throw StoreError(path + ": not a split-voxel store (not an SQLite file)");
  }
}
} // namespace

bool looksLikeSqlite(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  char header[16] = {};
  in.read(header, sizeof(header));
  return in.gcount() == 16 && std::string(header, 16) == std::string("SQLite format 3\0", 16);
}

void writeStore(const std::string& path, const SplitVoxelVolume& volume, int brickSize, const TaskOptions& options)
{
  if (brickSize < 1 || brickSize > 1024)
  {
    throw StoreError(path + ": brick size must be between 1 and 1024, got " + std::to_string(brickSize));
  }
  const std::string partial = path + ".partial";
  std::error_code ec;
  fs::remove(partial, ec);
  {
    SqliteDatabase db(partial, SqliteDatabase::Mode::Create);
    db.execute("PRAGMA journal_mode = DELETE");
    db.execute("BEGIN");
    db.execute(Schema);
    SqliteStatement meta = db.prepare("INSERT INTO meta(key, value) VALUES (?, ?)");
    meta.bind(1, std::string("format")).bind(2, std::string("splitvoxel")).run();
    meta.bind(1, std::string("schema_version")).bind(2, std::to_string(StoreSchemaVersion)).run();
    meta.bind(1, std::string("brick_size")).bind(2, std::to_string(brickSize)).run();
    meta.bind(1, std::string("volume")).bind(2, volumeInfoToJson(volume.info)).run();

    SqliteStatement levelRow = db.prepare("INSERT INTO levels VALUES (?, ?, ?, ?, ?, ?, ?)");
    SqliteStatement brickRow = db.prepare("INSERT INTO bricks VALUES (?, ?, ?, ?, ?, ?, ?)");
    const int valueBytes = volume.info.codec.valueBytes();
    for (size_t index = 0; index < volume.levels.size(); ++index)
    {
      const SplitVoxelLevel& level = volume.levels[index];
      levelRow.bind(1, static_cast<int64_t>(index)).bind(2, level.blockSize);
      levelRow.bind(3, level.dims.x).bind(4, level.dims.y).bind(5, level.dims.z);
      levelRow.bind(6, static_cast<int64_t>(level.voxels.size()));
      levelRow.bind(7, static_cast<int64_t>(level.splitCount())).run();

      const Dims grid = blockGridDims(level.dims, brickSize);
      std::vector<EncodedBrick> bricks(voxelCount(grid));
      parallelFor(bricks.size(), options,
        [&](size_t begin, size_t end)
        {
          for (size_t i = begin; i < end; ++i)
          {
            const Dims b(i % grid.x, (i / grid.x) % grid.y, i / (static_cast<size_t>(grid.x) * grid.y));
            bricks[i] = encodeBrickAt(level, brickSize, b, valueBytes);
          }
        });
      for (const EncodedBrick& brick : bricks)
      {
        brickRow.bind(1, static_cast<int64_t>(index));
        brickRow.bind(2, brick.coord.x).bind(3, brick.coord.y).bind(4, brick.coord.z);
        if (brick.uniform)
        {
          brickRow.bind(5, brick.code).bindNull(7);
        }
        else
        {
          brickRow.bindNull(5).bind(7, brick.data);
        }
        brickRow.bind(6, static_cast<int64_t>(brick.splitVoxels)).run();
      }
    }
    meta.bind(1, std::string("complete")).bind(2, std::string("1")).run();
    db.execute("COMMIT");
  }
  fs::rename(partial, path, ec);
  if (ec)
  {
    throw StoreError(path + ": cannot move the finished store into place (" + ec.message() + ")");
  }
}

StoreInfo readStoreInfo(const std::string& path)
{
  checkReadable(path);
  SqliteDatabase db(path, SqliteDatabase::Mode::ReadOnly);
  StoreInfo info = openStore(db);
  info.fileBytes = static_cast<size_t>(fs::file_size(path));
  return info;
}

SplitVoxelVolume readStore(const std::string& path, const TaskOptions& options)
{
  checkReadable(path);
  SqliteDatabase db(path, SqliteDatabase::Mode::ReadOnly);
  const StoreInfo info = openStore(db);
  if (!info.complete)
  {
    throw StoreError(path + ": the store is incomplete (its conversion did not finish)");
  }
  SplitVoxelVolume volume;
  volume.info = info.volume;
  const int valueBytes = volume.info.codec.valueBytes();
  const int codeCount = volume.info.codec.codeCount();
  for (size_t index = 0; index < info.levels.size(); ++index)
  {
    const StoreLevelInfo& levelInfo = info.levels[index];
    SplitVoxelLevel level;
    level.blockSize = levelInfo.blockSize;
    level.dims = levelInfo.dims;
    level.voxels.resize(levelInfo.voxels);
    const Dims grid = blockGridDims(level.dims, info.brickSize);
    std::vector<uint8_t> seen(voxelCount(grid), 0);
    SqliteStatement bricks = db.prepare("SELECT bx, by, bz, uniform_code, data FROM bricks WHERE level_index = ?");
    bricks.bind(1, static_cast<int64_t>(index));
    while (bricks.step())
    {
      const Dims b(bricks.integer(0), bricks.integer(1), bricks.integer(2));
      const std::string where = path + ": brick (" + std::to_string(index) + "; " + std::to_string(b.x) + ", " +
        std::to_string(b.y) + ", " + std::to_string(b.z) + ")";
      if (glm::any(glm::lessThan(b, Dims(0))) || glm::any(glm::greaterThanEqual(b, grid)) ||
        seen[linearIndex(grid, b.x, b.y, b.z)])
      {
        throw StoreError(where + " lies outside its level or repeats");
      }
      seen[linearIndex(grid, b.x, b.y, b.z)] = 1;
      const BrickRange range = brickRange(level.dims, info.brickSize, b);
      std::vector<SplitVoxel> voxels;
      if (!bricks.isNull(3))
      {
        const int64_t code = bricks.integer(3);
        if (code < 0 || code >= codeCount)
        {
          throw StoreError(where + " has an out-of-range value code");
        }
        voxels.assign(range.count(), makeUniformVoxel(static_cast<uint16_t>(code)));
      }
      else
      {
        try
        {
          voxels = decodeBrick(bricks.blob(4), range.count(), valueBytes);
        }
        catch (const std::runtime_error& e)
        {
          throw StoreError(where + ": " + e.what());
        }
        for (const SplitVoxel& v : voxels)
        {
          if (v.front >= codeCount || v.back >= codeCount)
          {
            throw StoreError(where + " has an out-of-range value code");
          }
        }
      }
      insertBrick(level, range, voxels);
    }
    if (std::find(seen.begin(), seen.end(), 0) != seen.end())
    {
      throw StoreError(path + ": level " + std::to_string(index) + " is missing bricks");
    }
    volume.levels.push_back(std::move(level));
    if (options.progress && !options.progress(static_cast<double>(index + 1) / info.levels.size()))
    {
      throw Cancelled();
    }
  }
  return volume;
}

} // namespace svx
