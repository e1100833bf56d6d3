/**
 * @file Store.h
 * @brief The on-disk store: one SQLite file per dataset (DESIGN section 5), and what it holds.
 *
 * Schema version 4 (docs/FORMAT.md):
 *  - meta(key, value): format = "splitvoxel", schema_version, complete (0/1), brick_size,
 *    baselines (0/1), volume (JSON: dims, spacing, origin, scalar type, kind, value codec,
 *    fit parameters), input (what the build was made from), progress (JSON: brick rows done
 *    per level, for resuming), checksum (of the other entries and the level table);
 *  - levels(representation, level, dim_x, dim_y, dim_z): every level of the octree;
 *  - bricks(representation, level, bx, by, bz, min_code, max_code, empty, uniform_code,
 *    split_voxels, data, checksum): a brick is a cube of brick_size^3 cells of a level, clipped
 *    at its end; its data is a zstd blob (BrickCoding.h), absent when uniform_code says that
 *    every cell holds one value; checksum is a hash of the row's other columns, and the zstd
 *    frame carries its own checksum, so that a damaged brick is an error, never a wrong picture.
 * A build writes rows of bricks in transactions (WAL journal, so readers can read meanwhile)
 * and can be killed at any moment: the file then says it is incomplete, and the same build
 * resumes it (StoreWriter.h).
 */
#pragma once

#include "../octree/LevelLayout.h"
#include "../octree/LevelSink.h"
#include "../Parallel.h"
#include "../octree/SplitVoxelVolume.h"
#include "Sqlite.h"

#include <cstddef>
#include <string>
#include <vector>

namespace svx
{

class VolumeSource;

constexpr int StoreSchemaVersion = 4;

struct LevelSummary
{
  Representation representation = Representation::Split;
  int level = 0;
  Dims dims{ 0 };
  size_t bricks = 0;
  size_t uniformBricks = 0;
  size_t emptyBricks = 0;
  size_t splitVoxels = 0;
  /// Bytes of the blobs as stored (compressed).
  size_t storedBytes = 0;

  size_t cells() const { return voxelCount(dims); }
  double splitFraction() const
  {
    return cells() ? static_cast<double>(splitVoxels) / static_cast<double>(cells()) : 0.0;
  }
};

struct StoreInfo
{
  int schemaVersion = 0;
  bool complete = false;
  int brickSize = 0;
  bool baselines = false;
  VolumeInfo volume;
  std::string input;
  BuildProgress progress;
  /// Split levels finest first, then the nearest and linear pyramids.
  std::vector<LevelSummary> levels;
  size_t fileBytes = 0;

  const LevelSummary* find(Representation representation, int level) const;
};

/// True when the file exists and starts with SQLite's header (it may still not be a store).
bool looksLikeSqlite(const std::string& path);
/// What the tools open as a store, to report on it as one: an SQLite file, or a name ending
/// in .svx (whatever the file is, or whether it exists).
bool isStorePath(const std::string& path);

/// Removes the store file and the journal files SQLite keeps beside it (-wal, -shm, -journal);
/// with keepMain, the journals only.
void removeStoreFiles(const std::string& path, bool keepMain = false);

/// Reads the metadata and per-level statistics without decoding bricks. Throws StoreError.
StoreInfo readStoreInfo(const std::string& path);

/// Writes every level of a volume to a new store at path, replacing a store there (never
/// another kind of file). Throws StoreError.
void writeStore(const std::string& path, const VolumeSource& volume, const TaskOptions& options = {});
void writeStore(const std::string& path, const SplitVoxelVolume& volume, const TaskOptions& options = {});

/// Reads a complete store wholly into memory. Throws StoreError naming what is wrong.
SplitVoxelVolume readStore(const std::string& path, const TaskOptions& options = {});

} // namespace svx
