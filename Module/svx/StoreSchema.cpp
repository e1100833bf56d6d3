#include "StoreSchema.h"

#include "BrickCoding.h"
#include "BrickRecords.h"
#include "VolumeInfoJson.h"

#include <nlohmann/json.hpp>

#include <algorithm>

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
  uniform_code INTEGER, split_voxels INTEGER NOT NULL, data BLOB,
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

/// Decodes the bricks of rows covering [zBegin, zEnd) into dense cells, T being SplitVoxel or
/// uint16_t.
template<class T>
std::vector<T> readCells(SqliteDatabase& db, const StoreInfo& info, Representation r, int level, int zBegin, int zEnd)
{
  const LevelSummary* shape = info.find(r, level);
  if (!shape)
  {
    throw StoreError(
      db.path() + ": the store has no " + std::string(representationName(r)) + " level " + std::to_string(level));
  }
  const Dims dims = shape->dims;
  const int b = info.brickSize;
  const int rowBegin = zBegin / b;
  const int rowEnd = (zEnd + b - 1) / b;
  const Dims grid = blockGridDims(dims, b);
  const int valueBytes = info.volume.codec.valueBytes();
  const int codeCount = info.volume.codec.codeCount();
  std::vector<T> out(static_cast<size_t>(dims.x) * dims.y * (zEnd - zBegin));
  SqliteStatement query = db.prepare("SELECT bx, by, bz, uniform_code, data FROM bricks WHERE representation = ? "
                                     "AND level = ? AND bz >= ? AND bz < ?");
  query.bind(1, std::string(representationName(r))).bind(2, level).bind(3, rowBegin).bind(4, rowEnd);
  std::vector<uint8_t> seen(static_cast<size_t>(grid.x) * grid.y * (rowEnd - rowBegin), 0);
  while (query.step())
  {
    const Dims coord(query.integer(0), query.integer(1), query.integer(2));
    const std::string where = brickName(db.path(), r, level, coord);
    if (glm::any(glm::lessThan(coord, Dims(0))) || coord.x >= grid.x || coord.y >= grid.y)
    {
      throw StoreError(where + " lies outside its level");
    }
    uint8_t& mark = seen[(static_cast<size_t>(coord.z - rowBegin) * grid.y + coord.y) * grid.x + coord.x];
    if (mark)
    {
      throw StoreError(where + " repeats");
    }
    mark = 1;
    const BrickBox box = brickBox(dims, b, coord);
    std::vector<T> cells;
    if (!query.isNull(3))
    {
      const int64_t code = query.integer(3);
      if (code < 0 || code >= codeCount)
      {
        throw StoreError(where + " has an out-of-range value code");
      }
      if constexpr (std::is_same_v<T, SplitVoxel>)
      {
        cells.assign(box.count(), makeUniformVoxel(static_cast<uint16_t>(code)));
      }
      else
      {
        cells.assign(box.count(), static_cast<uint16_t>(code));
      }
    }
    else
    {
      try
      {
        if constexpr (std::is_same_v<T, SplitVoxel>)
        {
          cells = decodeBrick(query.blob(4), box.count(), valueBytes);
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
          cells = decodeValueBrick(query.blob(4), box.count(), valueBytes);
          if (*std::max_element(cells.begin(), cells.end()) >= codeCount)
          {
            throw std::runtime_error("it has an out-of-range value code");
          }
        }
      }
      catch (const std::runtime_error& e)
      {
        throw StoreError(where + ": " + e.what());
      }
    }
    placeBrick(cells, box, dims, zBegin, zEnd, out);
  }
  if (std::find(seen.begin(), seen.end(), 0) != seen.end())
  {
    throw StoreError(
      db.path() + ": " + representationName(r) + " level " + std::to_string(level) + " is missing bricks");
  }
  return out;
}
} // namespace

void createSchema(SqliteDatabase& db)
{
  db.execute(Schema);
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
  if (info.brickSize < 2 || info.brickSize > 1024)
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
  return info;
}

std::vector<SplitVoxel> readSplitCells(SqliteDatabase& db, const StoreInfo& info, int level, int zBegin, int zEnd)
{
  return readCells<SplitVoxel>(db, info, Representation::Split, level, zBegin, zEnd);
}

std::vector<uint16_t> readValueCells(
  SqliteDatabase& db, const StoreInfo& info, Representation representation, int level, int zBegin, int zEnd)
{
  return readCells<uint16_t>(db, info, representation, level, zBegin, zEnd);
}

} // namespace svx::store
