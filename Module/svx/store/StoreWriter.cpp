#include "StoreWriter.h"

#include "BrickRecords.h"
#include "StoreSchema.h"
#include "VolumeInfoJson.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <cmath>
#include <filesystem>
#include <thread>

namespace svx
{

namespace fs = std::filesystem;

using store::StatisticsTable;
using store::createStatisticsTable;

StoreWriter::StoreWriter(const std::string& path, const VolumeInfo& info, VolumeKind kind, int brickSize,
  bool baselines, const std::string& input, const TaskOptions& options)
  : Path(path)
  , BrickSize(brickSize)
  , Baselines(baselines)
  , Input(input)
  , Options(options)
  , Requested(info)
{
  // The writer's own loops only use the threads; progress is the builder's to report.
  Options.progress = nullptr;
  std::error_code ec;
  const fs::path folder = fs::absolute(path, ec).parent_path();
  if (!fs::is_directory(folder, ec))
  {
    throw StoreError(path + ": cannot write there: the folder " + folder.string() + " does not exist");
  }
  if (::access(folder.c_str(), W_OK) != 0)
  {
    throw StoreError(path + ": cannot write there: the folder " + folder.string() + " is not writable (" +
      std::strerror(errno) + ")");
  }
  if (fs::is_directory(path, ec))
  {
    throw StoreError(path + " is a folder, not a store; not overwriting it");
  }
  if (fs::exists(path, ec) && fs::file_size(path, ec) > 0 && !looksLikeSqlite(path))
  {
    throw StoreError(path + " exists and is not a split-voxel store; not overwriting it");
  }
  Lock = std::make_unique<WriteLock>(path);
  if (fs::file_size(path, ec) > 0)
  {
    openExisting(store::buildSettings(info, kind, brickSize, baselines, input));
  }
}

StoreWriter::~StoreWriter() = default;

void StoreWriter::openExisting(const std::string& settings)
{
  auto db = std::make_unique<SqliteDatabase>(Path, SqliteDatabase::Mode::Create);
  if (db->isEmpty())
  {
    return; // a build that stopped before its first commit: nothing to lose, create() starts over
  }
  if (!db->hasTable("meta"))
  {
    throw StoreError(Path + " exists and is not a split-voxel store; not overwriting it");
  }
  std::string format;
  try
  {
    format = store::metaValue(*db, "format");
  }
  catch (const StoreError&)
  {
  }
  if (format != "splitvoxel")
  {
    throw StoreError(Path + " exists and is not a split-voxel store; not overwriting it");
  }
  try
  {
    const StoreInfo existing = store::readInfo(*db);
    const std::string found = store::buildSettings(
      existing.volume, existing.volume.kind(), existing.brickSize, existing.baselines, existing.input);
    if (found == settings)
    {
      Resumed = existing.volume;
      Status = existing.complete ? State::UpToDate : State::Resumable;
      Info = existing;
      Progress = existing.progress;
      ZeroCode = existing.volume.codec.zeroCode();
      db->execute("PRAGMA journal_mode = WAL");
      db->execute("PRAGMA synchronous = NORMAL");
      Db = std::move(db);
      return;
    }
  }
  catch (const StoreError&)
  {
    // A store of another version, or damaged: it is replaced by the new build.
  }
}

void StoreWriter::emptyStore()
{
  Db.reset();
  // The file itself stays, emptied: its lock is this writer's.
  removeStoreFiles(Path, true);
  Lock->truncate();
}

void StoreWriter::create(const VolumeInfo& info, const std::vector<LevelShape>& shapes)
{
  emptyStore();
  Db = std::make_unique<SqliteDatabase>(Path, SqliteDatabase::Mode::Create);
  Db->execute("PRAGMA journal_mode = WAL");
  Db->execute("PRAGMA synchronous = NORMAL");
  SqliteTransaction transaction(*Db);
  store::createSchema(*Db);
  store::setMeta(*Db, "format", "splitvoxel");
  store::setMeta(*Db, "schema_version", std::to_string(StoreSchemaVersion));
  store::setMeta(*Db, "complete", "0");
  store::setMeta(*Db, "brick_size", std::to_string(BrickSize));
  store::setMeta(*Db, "baselines", Baselines ? "1" : "0");
  store::setMeta(*Db, "volume", volumeInfoToJson(info));
  store::setMeta(*Db, "input", Input);
  Progress = BuildProgress{};
  store::setMeta(*Db, "progress", store::progressToJson(Progress));
  SqliteStatement level = Db->prepare("INSERT INTO levels VALUES (?, ?, ?, ?, ?)");
  for (const LevelShape& shape : shapes)
  {
    level.bind(1, std::string(representationName(shape.representation))).bind(2, shape.level);
    level.bind(3, shape.dims.x).bind(4, shape.dims.y).bind(5, shape.dims.z).run();
  }
  store::sealMeta(*Db);
  transaction.commit();
  Info = store::readInfo(*Db);
  Resumed = info;
  ZeroCode = info.codec.zeroCode();
  Status = State::New;
}

void StoreWriter::commit(
  const std::vector<LevelRows>& rows, const std::vector<PackedLabelRow>& statistics, const BuildProgress& progress)
{
  const int valueBytes = Info.volume.codec.valueBytes();
  std::vector<BrickRecord> bricks;
  for (const LevelRows& r : rows)
  {
    std::vector<BrickRecord> more = encodeRowBricks(r, BrickSize, valueBytes, ZeroCode, Options);
    bricks.insert(bricks.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
  }
  SqliteTransaction transaction(*Db);
  SqliteStatement insert = Db->prepare("INSERT OR REPLACE INTO bricks VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  for (const BrickRecord& b : bricks)
  {
    const std::optional<int64_t> uniform =
      b.uniformCode ? std::optional<int64_t>(*b.uniformCode) : std::optional<int64_t>();
    insert.bind(12,
      store::brickChecksum(b.representation, b.level, b.coord, b.minCode, b.maxCode, b.empty ? 1 : 0, uniform,
        static_cast<int64_t>(b.splitVoxels), b.uniformCode ? -1 : static_cast<int64_t>(b.data.size())));
    insert.bind(1, std::string(representationName(b.representation))).bind(2, b.level);
    insert.bind(3, b.coord.x).bind(4, b.coord.y).bind(5, b.coord.z);
    insert.bind(6, b.minCode).bind(7, b.maxCode).bind(8, b.empty ? 1 : 0);
    if (b.uniformCode)
    {
      insert.bind(9, *b.uniformCode).bindNull(11);
    }
    else
    {
      insert.bindNull(9).bind(11, b.data);
    }
    insert.bind(10, static_cast<int64_t>(b.splitVoxels)).run();
  }
  if (!statistics.empty())
  {
    createStatisticsTable(*Db);
    SqliteStatement put = Db->prepare("INSERT OR REPLACE INTO " + std::string(StatisticsTable) + " VALUES (?, ?, ?)");
    for (const PackedLabelRow& r : statistics)
    {
      put.bind(1, r.level).bind(2, r.z).bind(3, r.bytes).run();
    }
  }
  store::setMeta(*Db, "progress", store::progressToJson(progress));
  store::sealMeta(*Db);
  transaction.commit();
  Progress = progress;
}

void StoreWriter::takePiece(const std::string& piece, const BuildProgress& progress)
{
  Db->prepare("ATTACH DATABASE ? AS piece").bind(1, piece).run();
  try
  {
    SqliteTransaction transaction(*Db);
    Db->execute("INSERT OR REPLACE INTO bricks SELECT * FROM piece.bricks");
    SqliteStatement statistics =
      Db->prepare("SELECT 1 FROM piece.sqlite_master WHERE type = 'table' AND name = ?");
    statistics.bind(1, std::string(StatisticsTable));
    if (statistics.step())
    {
      createStatisticsTable(*Db);
      Db->execute("INSERT OR REPLACE INTO " + std::string(StatisticsTable) + " SELECT * FROM piece." +
        std::string(StatisticsTable));
    }
    statistics.reset();
    store::setMeta(*Db, "progress", store::progressToJson(progress));
    store::sealMeta(*Db);
    transaction.commit();
  }
  catch (...)
  {
    Db->tryExecute("DETACH DATABASE piece");
    throw;
  }
  Db->execute("DETACH DATABASE piece");
  Progress = progress;
}

std::vector<PackedLabelRow> StoreWriter::readStatistics(int level, int zBegin, int zEnd)
{
  return store::readLabelStatistics(*Db, level, zBegin, zEnd);
}

void StoreWriter::dropStatistics(int level)
{
  if (Db->hasTable(StatisticsTable))
  {
    SqliteTransaction transaction(*Db);
    Db->prepare("DELETE FROM " + std::string(StatisticsTable) + " WHERE level = ?").bind(1, level).run();
    transaction.commit();
  }
}

std::vector<SplitVoxel> StoreWriter::readSplit(int level, int zBegin, int zEnd)
{
  return store::readSplitCells(*Db, Info, level, zBegin, zEnd);
}

std::vector<uint16_t> StoreWriter::readValues(Representation representation, int level, int zBegin, int zEnd)
{
  return store::readValueCells(*Db, Info, representation, level, zBegin, zEnd);
}

void StoreWriter::finish()
{
  SqliteTransaction transaction(*Db);
  store::setMeta(*Db, "complete", "1");
  store::sealMeta(*Db);
  const bool hadStatistics = Db->hasTable(StatisticsTable);
  if (hadStatistics)
  {
    Db->execute("DROP TABLE " + std::string(StatisticsTable));
  }
  transaction.commit();
  if (hadStatistics)
  {
    // The dropped table's pages would stay in the file as free pages.
    Db->tryExecute("VACUUM");
  }
  // Everything into the main file, so that it alone is the whole store; then back to a
  // rollback journal, which fails harmlessly while a reader is still attached.
  for (int attempt = 0; attempt < 100 && !Db->tryExecute("PRAGMA wal_checkpoint(TRUNCATE)"); ++attempt)
  {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  Db->tryExecute("PRAGMA journal_mode = DELETE");
  Progress.complete = true;
  Status = State::UpToDate;
}

} // namespace svx
