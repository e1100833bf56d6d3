/**
 * @file Store.h
 * @brief The on-disk store: one SQLite file per dataset (DESIGN section 5).
 *
 * Tables (schema version 1):
 *  - meta(key, value): format = "splitvoxel", schema_version, complete (0/1), brick_size,
 *    volume (JSON: dims, spacing, origin, scalar type, kind, value codec, fit parameters);
 *  - levels(level_index, block_size, dim_x, dim_y, dim_z, voxels, split_voxels): finest first;
 *  - bricks(level_index, bx, by, bz, uniform_code, split_voxels, data): a brick is a cube of
 *    brick_size^3 split voxels (clipped at the grid's end) stored as a zstd blob
 *    (BrickCoding.h); a brick whose voxels are all uniform with one value has only
 *    uniform_code and no blob.
 * A store is written into a temporary file beside the target and renamed into place when
 * complete, so a killed conversion never leaves a half-written store under the target's name.
 */
#pragma once

#include "Parallel.h"
#include "SplitVoxelVolume.h"
#include "Sqlite.h"

#include <cstddef>
#include <string>
#include <vector>

namespace svx
{

constexpr int StoreSchemaVersion = 1;
constexpr int DefaultBrickSize = 32;

struct StoreLevelInfo
{
  int blockSize = 0;
  Dims dims{ 0 };
  size_t voxels = 0;
  size_t splitVoxels = 0;
  size_t bricks = 0;
  size_t uniformBricks = 0;
  /// Bytes of the blobs as stored (compressed).
  size_t storedBytes = 0;

  double splitFraction() const { return voxels ? static_cast<double>(splitVoxels) / static_cast<double>(voxels) : 0.0; }
};

struct StoreInfo
{
  int schemaVersion = 0;
  bool complete = false;
  int brickSize = 0;
  VolumeInfo volume;
  std::vector<StoreLevelInfo> levels;
  size_t fileBytes = 0;
};

/// True when the file exists and starts with SQLite's header (it may still not be a store).
bool looksLikeSqlite(const std::string& path);

/// Writes the volume to path (replacing an existing store there). Throws StoreError.
void writeStore(const std::string& path, const SplitVoxelVolume& volume, int brickSize = DefaultBrickSize,
  const TaskOptions& options = {});

/// Reads the metadata and per-level statistics without decoding bricks. Throws StoreError.
StoreInfo readStoreInfo(const std::string& path);

/// Reads the whole volume. Throws StoreError naming what is wrong with the file.
SplitVoxelVolume readStore(const std::string& path, const TaskOptions& options = {});

} // namespace svx
