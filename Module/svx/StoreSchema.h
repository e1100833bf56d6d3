/**
 * @file StoreSchema.h
 * @brief What the store's reader and writer share: the schema, the metadata entries, and
 * decoding bricks into dense cells (internal to the core).
 */
#pragma once

#include "Store.h"

#include <string>

namespace svx::store
{

/// Creates the tables of schema version StoreSchemaVersion.
void createSchema(SqliteDatabase& db);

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
/// brick is missing or corrupted.
std::vector<SplitVoxel> readSplitCells(SqliteDatabase& db, const StoreInfo& info, int level, int zBegin, int zEnd);
std::vector<uint16_t> readValueCells(
  SqliteDatabase& db, const StoreInfo& info, Representation representation, int level, int zBegin, int zEnd);

} // namespace svx::store
