/**
 * @file StoreSchema.h
 * @brief What the store's reader and writer share: the schema, the metadata entries, and
 * decoding bricks into dense cells (internal to the core).
 */
#pragma once

#include "Store.h"

#include <functional>
#include <optional>
#include <string>

namespace svx::store
{

/// Where a build keeps label statistics (LevelSink.h) until it finishes: one zstd blob per cell
/// row of a level.
constexpr const char* StatisticsTable = "label_statistics";
void createStatisticsTable(SqliteDatabase& db);
/// The label statistics of cell rows [zBegin, zEnd) of a level; throws StoreError naming the
/// first that is missing.
std::vector<PackedLabelRow> readLabelStatistics(SqliteDatabase& db, int level, int zBegin, int zEnd);

/// Creates the tables of schema version StoreSchemaVersion.
void createSchema(SqliteDatabase& db);

/// The checksum column of a brick row: a hash of every other column, and of its data's length
/// (-1: no data); the data is a zstd frame with its own checksum.
int64_t brickChecksum(Representation representation, int level, const Dims& coord, int64_t minCode, int64_t maxCode,
  int64_t empty, std::optional<int64_t> uniformCode, int64_t splitVoxels, int64_t dataBytes);

/// A brick row as read, its checksum verified.
struct StoredBrick
{
  Dims coord{ 0 };
  int64_t minCode = 0;
  int64_t maxCode = 0;
  int64_t empty = 0;
  std::optional<int64_t> uniformCode;
  int64_t splitVoxels = 0;
  int64_t dataBytes = 0; ///< stored bytes of data (0 for a uniform brick)
  std::vector<uint8_t> data;
};
/// The columns readBrickRow takes, in its order; `data` follows them when it is wanted.
constexpr const char* BrickColumns =
  "bx, by, bz, min_code, max_code, empty, uniform_code, split_voxels, LENGTH(data), checksum";
/// The current row of a query of BrickColumns (withData: then data); throws StoreError naming
/// the brick when the row is damaged or lies outside a level of `grid` bricks.
StoredBrick readBrickRow(const SqliteStatement& row, const std::string& path, Representation representation,
  int level, const Dims& grid, bool withData);

/// Writes the metadata's checksum entry (a hash of the other entries and of the level table);
/// called in every transaction that changes them. readInfo verifies it.
void sealMeta(SqliteDatabase& db);

/// Decodes every brick of every level, checking checksums and value codes; throws StoreError
/// naming the first damaged brick. progress(fraction) returning false cancels (Cancelled).
void checkBricks(SqliteDatabase& db, const StoreInfo& info, const std::function<bool(double)>& progress);

std::string metaValue(SqliteDatabase& db, const std::string& key);
void setMeta(SqliteDatabase& db, const std::string& key, const std::string& value);

/// The identity of a build: every setting but the codec, which a build derives from its input
/// (so the kind is given apart).
std::string buildSettings(
  const VolumeInfo& info, VolumeKind kind, int brickSize, bool baselines, const std::string& input);

std::string progressToJson(const BuildProgress& progress);
BuildProgress progressFromJson(const SqliteDatabase& db, const std::string& text);

/// Checks that the database is a store of this schema and reads its metadata and statistics.
StoreInfo readInfo(SqliteDatabase& db);

/// Cells z in [zBegin, zEnd) of a level, decoded from its bricks; throws StoreError when a
/// brick is corrupted, or missing unless `missing` gives the code that its cells then hold.
std::vector<SplitVoxel> readSplitCells(SqliteDatabase& db, const StoreInfo& info, int level, int zBegin, int zEnd,
  std::optional<uint16_t> missing = std::nullopt);
std::vector<uint16_t> readValueCells(SqliteDatabase& db, const StoreInfo& info, Representation representation,
  int level, int zBegin, int zEnd, std::optional<uint16_t> missing = std::nullopt);
/// One brick's cells, x fastest over its box (brickBox); the same checks and the same rule
/// for a missing brick.
std::vector<SplitVoxel> readSplitBrick(SqliteDatabase& db, const StoreInfo& info, int level, const Dims& coord,
  std::optional<uint16_t> missing = std::nullopt);
std::vector<uint16_t> readValueBrick(SqliteDatabase& db, const StoreInfo& info, Representation representation,
  int level, const Dims& coord, std::optional<uint16_t> missing = std::nullopt);

} // namespace svx::store
