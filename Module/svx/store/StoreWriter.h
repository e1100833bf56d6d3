/**
 * @file StoreWriter.h
 * @brief The LevelSink that builds a store on disk, resumably.
 *
 * Opening a path for a build: a file that is not a split-voxel store is never touched (an
 * error says so); a store left by an unfinished build with the same settings and input is
 * resumed; a complete one with the same settings is up to date; any other store is replaced.
 * Each commit is one transaction holding the rows' bricks and the progress they complete, so
 * a build killed at any moment leaves either the state before a commit or after it. Label
 * statistics live in a table of their own, one zstd blob per cell row, which the finished
 * store no longer has. A writer holds the store's WriteLock from construction to destruction:
 * a second writer of the same path throws.
 */
#pragma once

#include "../octree/LevelSink.h"
#include "../Parallel.h"
#include "../octree/SplitVoxelVolume.h"
#include "Sqlite.h"
#include "Store.h"
#include "WriteLock.h"

#include <memory>
#include <optional>
#include <string>

namespace svx
{

class StoreWriter : public LevelSink
{
public:
  enum class State
  {
    New,       ///< nothing usable was there: call create()
    Resumable, ///< an unfinished build with these settings: resumedInfo() holds its codec
    UpToDate   ///< a complete store with these settings: nothing to do
  };

  /// `info` needs everything but the codec, which a new build derives from its input; `kind`
  /// says what the codec will be. `input` names what the build reads (file, size, time), so
  /// that a build from another input starts over. Throws StoreError.
  StoreWriter(const std::string& path, const VolumeInfo& info, VolumeKind kind, int brickSize, bool baselines,
    const std::string& input, const TaskOptions& options = {});
  ~StoreWriter() override;

  State state() const { return Status; }
  /// The stored info of a resumable or up-to-date build (with its codec).
  const VolumeInfo& resumedInfo() const { return Resumed; }
  /// Starts a new build of these levels (octreeLevels for a build): the schema, metadata and
  /// level table, complete = 0.
  void create(const VolumeInfo& info, const std::vector<LevelShape>& shapes);

  void commit(const std::vector<LevelRows>& rows, const std::vector<PackedLabelRow>& statistics,
    const BuildProgress& progress) override;
  std::vector<SplitVoxel> readSplit(int level, int zBegin, int zEnd) override;
  std::vector<uint16_t> readValues(Representation representation, int level, int zBegin, int zEnd) override;
  std::vector<PackedLabelRow> readStatistics(int level, int zBegin, int zEnd) override;
  void dropStatistics(int level) override;
  BuildProgress progress() override { return Progress; }
  /// Copies every brick and label-statistics row of the store at `piece` (a piece of a parallel
  /// build of this store: StorePieces.h) into this one, with the progress it completes, in
  /// one transaction.
  void takePiece(const std::string& piece, const BuildProgress& progress);
  /// Marks the store complete, drops the label statistics and turns it back into a single,
  /// compact file (no WAL).
  void finish() override;

private:
  void openExisting(const std::string& settings);
  /// Closes the database, removes its journals and empties the file (keeping the lock).
  void emptyStore();

  std::string Path;
  /// Before Db, so that it is released after the database is closed.
  std::unique_ptr<WriteLock> Lock;
  int BrickSize;
  bool Baselines;
  std::string Input;
  TaskOptions Options;
  VolumeInfo Requested;
  VolumeInfo Resumed;
  State Status = State::New;
  std::unique_ptr<SqliteDatabase> Db;
  StoreInfo Info;
  BuildProgress Progress;
  int ZeroCode = -1;
};

} // namespace svx
