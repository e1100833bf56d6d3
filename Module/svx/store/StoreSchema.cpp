#include "StoreSchema.h"

#include "../encoding/BrickCoding.h"
#include "BrickRecords.h"
#include "../encoding/Checksum.h"
#include "VolumeInfoJson.h"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>

namespace svx::store
{

namespace
{
const char* const Schema = R"sql(
CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE levels(representation TEXT NOT NULL, level INTEGER NOT NULL,
  dim_x INTEGER NOT NULL, dim_y INTEGER NOT NULL, dim_z INTEGER NOT NULL,
  PRIMARY KEY(representation, level));
CREATE TABLE bricks(representation TEXT NOT NULL, level INTEGER NOT NULL,
  bx INTEGER NOT NULL, by INTEGER NOT NULL, bz INTEGER NOT NULL,
  min_code INTEGER NOT NULL, max_code INTEGER NOT NULL, empty INTEGER NOT NULL,
  uniform_code INTEGER, split_voxels INTEGER NOT NULL, data BLOB, checksum INTEGER NOT NULL,
  PRIMARY KEY(representation, level, bx, by, bz)) WITHOUT ROWID;
)sql";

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

std::string brickName(const std::string& path, Representation r, int level, const Dims& b)
{
  return path + ": " + representationName(r) + " brick (level " + std::to_string(level) + "; " + std::to_string(b.x) +
    ", " + std::to_string(b.y) + ", " + std::to_string(b.z) + ")";
}

/// The memory a reader may take at once: what the system says is available (MemAvailable), or
/// the physical memory where it does not say. A store that needs more is refused before its
/// reader allocates, rather than letting a small hostile file (or a level too large for the
/// machine) exhaust it.
uint64_t availableMemory()
{
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  uint64_t kib = 0;
  while (meminfo >> key >> kib)
  {
    if (key == "MemAvailable:")
    {
      return kib * 1024;
    }
    meminfo.ignore(256, '\n');
  }
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long pageSize = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && pageSize > 0 ? static_cast<uint64_t>(pages) * static_cast<uint64_t>(pageSize) : (1ull << 34);
}

std::string gib(uint64_t bytes)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f GiB", static_cast<double>(bytes) / (1u << 30));
  return text;
}

/// The cells of one brick, T being SplitVoxel or uint16_t; every code checked against the codec.
template<class T>
std::vector<T> brickCells(const StoredBrick& brick, size_t count, const ValueCodec& codec, const std::string& where)
{
  const int codeCount = codec.codeCount();
  if (brick.uniformCode)
  {
    if (*brick.uniformCode < 0 || *brick.uniformCode >= codeCount)
    {
      throw StoreError(where + " has an out-of-range value code");
    }
    const auto code = static_cast<uint16_t>(*brick.uniformCode);
    if constexpr (std::is_same_v<T, SplitVoxel>)
    {
      return std::vector<T>(count, makeUniformVoxel(code));
    }
    else
    {
      return std::vector<T>(count, code);
    }
  }
  try
  {
    std::vector<T> cells;
    if constexpr (std::is_same_v<T, SplitVoxel>)
    {
      cells = decodeBrick(brick.data, count, codec.valueBytes());
      for (const SplitVoxel& v : cells)
      {
        if (v.front >= codeCount || v.back >= codeCount)
        {
          throw std::runtime_error("it has an out-of-range value code");
        }
      }
    }
    else
    {
      cells = decodeValueBrick(brick.data, count, codec.valueBytes());
      if (*std::max_element(cells.begin(), cells.end()) >= codeCount)
      {
        throw std::runtime_error("it has an out-of-range value code");
      }
    }
    return cells;
  }
  catch (const std::runtime_error& e)
  {
    throw StoreError(where + ": " + e.what());
  }
}

/// Decodes the bricks of rows covering [zBegin, zEnd) into dense cells, T being SplitVoxel or
/// uint16_t.
template<class T>
std::vector<T> readCells(SqliteDatabase& db, const StoreInfo& info, Representation r, int level, int zBegin, int zEnd,
  std::optional<uint16_t> missing)
{
  const LevelSummary* shape = info.find(r, level);
  if (!shape)
  {
    throw StoreError(
      db.path() + ": the store has no " + std::string(representationName(r)) + " level " + std::to_string(level));
  }
  const Dims dims = shape->dims;
  if (zBegin < 0 || zEnd > dims.z || zBegin > zEnd)
  {
    throw StoreError(db.path() + ": rows outside " + representationName(r) + " level " + std::to_string(level));
  }
  const int b = info.brickSize;
  const int rowBegin = zBegin / b;
  const int rowEnd = (zEnd + b - 1) / b;
  const Dims grid = blockGridDims(dims, b);
  const uint64_t bytes = static_cast<uint64_t>(dims.x) * static_cast<uint64_t>(dims.y) *
    static_cast<uint64_t>(zEnd - zBegin) * sizeof(T);
  if (const uint64_t available = availableMemory(); bytes > available)
  {
    throw StoreError(db.path() + ": " + representationName(r) + " level " + std::to_string(level) + " would take " +
      gib(bytes) + " in memory, more than this machine's " + gib(available) + " available");
  }
  std::vector<T> out(static_cast<size_t>(dims.x) * dims.y * (zEnd - zBegin));
  SqliteStatement query = db.prepare("SELECT " + std::string(BrickColumns) +
    ", data FROM bricks WHERE representation = ? AND level = ? AND bz >= ? AND bz < ?");
  query.bind(1, std::string(representationName(r))).bind(2, level).bind(3, rowBegin).bind(4, rowEnd);
  std::vector<uint8_t> seen(static_cast<size_t>(grid.x) * grid.y * (rowEnd - rowBegin), 0);
  while (query.step())
  {
    const StoredBrick brick = readBrickRow(query, db.path(), r, level, grid, true);
    uint8_t& mark = seen[(static_cast<size_t>(brick.coord.z - rowBegin) * grid.y + brick.coord.y) * grid.x + brick.coord.x];
    if (mark)
    {
      throw StoreError(brickName(db.path(), r, level, brick.coord) + " repeats");
    }
    mark = 1;
    const BrickBox box = brickBox(dims, b, brick.coord);
    placeBrick(brickCells<T>(brick, box.count(), info.volume.codec, brickName(db.path(), r, level, brick.coord)), box,
      dims, zBegin, zEnd, out);
  }
  for (size_t i = 0; i < seen.size(); ++i)
  {
    if (seen[i])
    {
      continue;
    }
    if (!missing)
    {
      throw StoreError(
        db.path() + ": " + representationName(r) + " level " + std::to_string(level) + " is missing bricks");
    }
    StoredBrick absent;
    absent.coord = Dims(static_cast<int>(i % grid.x), static_cast<int>(i / grid.x % grid.y),
      rowBegin + static_cast<int>(i / grid.x / grid.y));
    absent.uniformCode = *missing;
    const BrickBox box = brickBox(dims, b, absent.coord);
    placeBrick(brickCells<T>(absent, box.count(), info.volume.codec, "a missing brick"), box, dims, zBegin, zEnd, out);
  }
  return out;
}

/// One brick's cells (x fastest over its box), T being SplitVoxel or uint16_t.
template<class T>
std::vector<T> readOneBrick(SqliteDatabase& db, const StoreInfo& info, Representation r, int level, const Dims& coord,
  std::optional<uint16_t> missing)
{
  const LevelSummary* shape = info.find(r, level);
  if (!shape)
  {
    throw StoreError(
      db.path() + ": the store has no " + std::string(representationName(r)) + " level " + std::to_string(level));
  }
  const Dims grid = blockGridDims(shape->dims, info.brickSize);
  const std::string where = brickName(db.path(), r, level, coord);
  if (glm::any(glm::lessThan(coord, Dims(0))) || glm::any(glm::greaterThanEqual(coord, grid)))
  {
    throw StoreError(where + " lies outside its level");
  }
  const BrickBox box = brickBox(shape->dims, info.brickSize, coord);
  SqliteStatement query = db.prepare("SELECT " + std::string(BrickColumns) +
    ", data FROM bricks WHERE representation = ? AND level = ? AND bx = ? AND by = ? AND bz = ?");
  query.bind(1, std::string(representationName(r))).bind(2, level).bind(3, coord.x).bind(4, coord.y).bind(5, coord.z);
  if (!query.step())
  {
    if (!missing)
    {
      throw StoreError(where + " is missing");
    }
    StoredBrick absent;
    absent.coord = coord;
    absent.uniformCode = *missing;
    return brickCells<T>(absent, box.count(), info.volume.codec, where);
  }
  return brickCells<T>(readBrickRow(query, db.path(), r, level, grid, true), box.count(), info.volume.codec, where);
}

/// Hash of the metadata (but its checksum entry) and of the level table.
int64_t metaChecksum(SqliteDatabase& db)
{
  Checksum sum;
  SqliteStatement meta = db.prepare("SELECT key, value FROM meta WHERE key <> 'checksum' ORDER BY key");
  while (meta.step())
  {
    sum.add(meta.text(0)).add(meta.text(1));
  }
  SqliteStatement levels =
    db.prepare("SELECT representation, level, dim_x, dim_y, dim_z FROM levels ORDER BY representation, level");
  while (levels.step())
  {
    sum.add(levels.text(0));
    for (int c = 1; c < 5; ++c)
    {
      sum.add(levels.integer(c));
    }
  }
  return sum.value();
}
} // namespace

void createSchema(SqliteDatabase& db)
{
  db.execute(Schema);
}

int64_t brickChecksum(Representation representation, int level, const Dims& coord, int64_t minCode, int64_t maxCode,
  int64_t empty, std::optional<int64_t> uniformCode, int64_t splitVoxels, int64_t dataBytes)
{
  Checksum sum;
  sum.add(std::string(representationName(representation))).add(level);
  sum.add(coord.x).add(coord.y).add(coord.z).add(minCode).add(maxCode).add(empty);
  sum.add(uniformCode ? 1 : 0).add(uniformCode.value_or(0)).add(splitVoxels).add(dataBytes);
  return sum.value();
}

StoredBrick readBrickRow(const SqliteStatement& row, const std::string& path, Representation representation,
  int level, const Dims& grid, bool withData)
{
  StoredBrick b;
  b.coord = Dims(static_cast<int>(row.integer(0)), static_cast<int>(row.integer(1)), static_cast<int>(row.integer(2)));
  b.minCode = row.integer(3);
  b.maxCode = row.integer(4);
  b.empty = row.integer(5);
  if (!row.isNull(6))
  {
    b.uniformCode = row.integer(6);
  }
  b.splitVoxels = row.integer(7);
  const int64_t dataBytes = row.isNull(8) ? -1 : row.integer(8);
  b.dataBytes = dataBytes < 0 ? 0 : dataBytes;
  const std::string where = brickName(path, representation, level, b.coord);
  if (row.integer(9) != brickChecksum(representation, level, b.coord, b.minCode, b.maxCode, b.empty, b.uniformCode,
                         b.splitVoxels, dataBytes))
  {
    throw StoreError(where + " is damaged (its checksum does not match)");
  }
  if (glm::any(glm::lessThan(b.coord, Dims(0))) || glm::any(glm::greaterThanEqual(b.coord, grid)))
  {
    throw StoreError(where + " lies outside its level");
  }
  if (b.uniformCode.has_value() == (dataBytes >= 0))
  {
    throw StoreError(where + " has both a uniform value and data, or neither");
  }
  if (dataBytes >= 0 && withData)
  {
    b.data = row.blob(10);
  }
  return b;
}

void sealMeta(SqliteDatabase& db)
{
  setMeta(db, "checksum", std::to_string(metaChecksum(db)));
}

void checkBricks(SqliteDatabase& db, const StoreInfo& info, const std::function<bool(double)>& progress)
{
  size_t total = 0;
  for (const LevelSummary& level : info.levels)
  {
    total += level.bricks;
  }
  size_t done = 0;
  for (const LevelSummary& level : info.levels)
  {
    const Dims grid = blockGridDims(level.dims, info.brickSize);
    SqliteStatement query = db.prepare(
      "SELECT " + std::string(BrickColumns) + ", data FROM bricks WHERE representation = ? AND level = ?");
    query.bind(1, std::string(representationName(level.representation))).bind(2, level.level);
    while (query.step())
    {
      const StoredBrick brick = readBrickRow(query, db.path(), level.representation, level.level, grid, true);
      const std::string where = brickName(db.path(), level.representation, level.level, brick.coord);
      const size_t count = brickBox(level.dims, info.brickSize, brick.coord).count();
      if (level.representation == Representation::Split)
      {
        brickCells<SplitVoxel>(brick, count, info.volume.codec, where);
      }
      else
      {
        brickCells<uint16_t>(brick, count, info.volume.codec, where);
      }
      if (progress && !progress(static_cast<double>(++done) / std::max<size_t>(total, 1)))
      {
        throw Cancelled();
      }
    }
  }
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

void setMeta(SqliteDatabase& db, const std::string& key, const std::string& value)
{
  db.prepare("INSERT OR REPLACE INTO meta(key, value) VALUES (?, ?)").bind(1, key).bind(2, value).run();
}

std::string buildSettings(
  const VolumeInfo& info, VolumeKind kind, int brickSize, bool baselines, const std::string& input)
{
  nlohmann::json volume = nlohmann::json::parse(volumeInfoToJson(info));
  volume.erase("codec");
  volume["kind"] = volumeKindName(kind);
  return nlohmann::json{
    { "volume", volume }, { "brick_size", brickSize }, { "baselines", baselines }, { "input", input }
  }.dump();
}

std::string progressToJson(const BuildProgress& progress)
{
  return nlohmann::json{ { "rows_done", progress.rowsDone } }.dump();
}

BuildProgress progressFromJson(const SqliteDatabase& db, const std::string& text)
{
  try
  {
    BuildProgress progress;
    progress.rowsDone = nlohmann::json::parse(text).at("rows_done").get<std::vector<int>>();
    return progress;
  }
  catch (const std::exception& e)
  {
    throw StoreError(db.path() + ": malformed progress entry (" + e.what() + ")");
  }
}

StoreInfo readInfo(SqliteDatabase& db)
{
  if (db.isEmpty())
  {
    throw StoreError(db.path() + ": the store is empty: its conversion stopped before it committed anything (run it "
                                 "again to start it over)");
  }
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
      " is not supported (this build reads version " + std::to_string(StoreSchemaVersion) +
      "): convert its input again");
  }
  const std::string checksum = metaValue(db, "checksum");
  if (checksum != std::to_string(metaChecksum(db)))
  {
    throw StoreError(db.path() + ": the store's metadata is damaged (its checksum does not match)");
  }
  info.complete = metaValue(db, "complete") == "1";
  info.brickSize = parseInt(db, "brick_size", metaValue(db, "brick_size"));
  if (info.brickSize < 2 || info.brickSize > MaxBrickSize)
  {
    throw StoreError(db.path() + ": malformed brick size");
  }
  info.baselines = metaValue(db, "baselines") == "1";
  info.input = metaValue(db, "input");
  info.progress = progressFromJson(db, metaValue(db, "progress"));
  info.progress.complete = info.complete;
  try
  {
    info.volume = volumeInfoFromJson(metaValue(db, "volume"));
  }
  catch (const std::runtime_error& e)
  {
    throw StoreError(db.path() + ": " + e.what());
  }
  SqliteStatement levels = db.prepare("SELECT representation, level, dim_x, dim_y, dim_z FROM levels "
                                      "ORDER BY CASE representation WHEN 'split' THEN 0 WHEN 'nearest' THEN 1 "
                                      "ELSE 2 END, level");
  while (levels.step())
  {
    LevelSummary level;
    try
    {
      level.representation = representationFromName(levels.text(0));
    }
    catch (const std::invalid_argument& e)
    {
      throw StoreError(db.path() + ": malformed level table (" + e.what() + ")");
    }
    level.level = static_cast<int>(levels.integer(1));
    level.dims = Dims(levels.integer(2), levels.integer(3), levels.integer(4));
    if (level.level < 0 || level.level > 30 || level.dims != levelDims(info.volume.dims, level.level))
    {
      throw StoreError(db.path() + ": malformed level table");
    }
    info.levels.push_back(level);
  }
  SqliteStatement bricks = db.prepare("SELECT representation, level, COUNT(*), SUM(uniform_code IS NOT NULL), "
                                      "SUM(empty), SUM(split_voxels), COALESCE(SUM(LENGTH(data)), 0) FROM bricks "
                                      "GROUP BY representation, level");
  while (bricks.step())
  {
    LevelSummary* level = nullptr;
    for (LevelSummary& l : info.levels)
    {
      if (representationName(l.representation) == bricks.text(0) && l.level == bricks.integer(1))
      {
        level = &l;
      }
    }
    if (!level)
    {
      throw StoreError(db.path() + ": a brick belongs to no level");
    }
    level->bricks = static_cast<size_t>(bricks.integer(2));
    level->uniformBricks = static_cast<size_t>(bricks.integer(3));
    level->emptyBricks = static_cast<size_t>(bricks.integer(4));
    level->splitVoxels = static_cast<size_t>(bricks.integer(5));
    level->storedBytes = static_cast<size_t>(bricks.integer(6));
  }
  for (const LevelSummary& level : info.levels)
  {
    const size_t expected = voxelCount(blockGridDims(level.dims, info.brickSize));
    if (level.bricks > expected || (info.complete && level.bricks < expected))
    {
      throw StoreError(db.path() + ": " + representationName(level.representation) + " level " +
        std::to_string(level.level) + " has " + std::to_string(level.bricks) + " bricks instead of " +
        std::to_string(expected) + (level.bricks < expected ? " (it is missing bricks)" : ""));
    }
  }
  return info;
}

std::vector<SplitVoxel> readSplitCells(
  SqliteDatabase& db, const StoreInfo& info, int level, int zBegin, int zEnd, std::optional<uint16_t> missing)
{
  return readCells<SplitVoxel>(db, info, Representation::Split, level, zBegin, zEnd, missing);
}

std::vector<uint16_t> readValueCells(SqliteDatabase& db, const StoreInfo& info, Representation representation,
  int level, int zBegin, int zEnd, std::optional<uint16_t> missing)
{
  return readCells<uint16_t>(db, info, representation, level, zBegin, zEnd, missing);
}

std::vector<SplitVoxel> readSplitBrick(
  SqliteDatabase& db, const StoreInfo& info, int level, const Dims& coord, std::optional<uint16_t> missing)
{
  return readOneBrick<SplitVoxel>(db, info, Representation::Split, level, coord, missing);
}

std::vector<uint16_t> readValueBrick(SqliteDatabase& db, const StoreInfo& info, Representation representation,
  int level, const Dims& coord, std::optional<uint16_t> missing)
{
  return readOneBrick<uint16_t>(db, info, representation, level, coord, missing);
}

void createStatisticsTable(SqliteDatabase& db)
{
  db.execute("CREATE TABLE IF NOT EXISTS " + std::string(StatisticsTable) +
    "(level INTEGER NOT NULL, z INTEGER NOT NULL, data BLOB NOT NULL, PRIMARY KEY(level, z)) WITHOUT ROWID");
}

std::vector<PackedLabelRow> readLabelStatistics(SqliteDatabase& db, int level, int zBegin, int zEnd)
{
  std::vector<PackedLabelRow> rows;
  if (db.hasTable(StatisticsTable))
  {
    SqliteStatement query = db.prepare(
      "SELECT z, data FROM " + std::string(StatisticsTable) + " WHERE level = ? AND z >= ? AND z < ? ORDER BY z");
    query.bind(1, level).bind(2, zBegin).bind(3, zEnd);
    while (query.step() && query.integer(0) == zBegin + static_cast<int64_t>(rows.size()))
    {
      rows.push_back({ level, static_cast<int>(query.integer(0)), query.blob(1) });
    }
  }
  if (static_cast<int>(rows.size()) != zEnd - zBegin)
  {
    throw StoreError(db.path() + ": the label statistics of level " + std::to_string(level) + " row " +
      std::to_string(zBegin + static_cast<int>(rows.size())) + " are missing");
  }
  return rows;
}

} // namespace svx::store
