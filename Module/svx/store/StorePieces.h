/**
 * @file StorePieces.h
 * @brief A store converted in pieces, one per process (ranks of `mpirun`, or separate runs of
 * `svx convert --piece I --pieces N`), then merged into one store.
 *
 * Piece i of n is an unfinished store of its own beside the output (storePiecePath), holding
 * the first split level's slabs pieceSlabs(i, n) (and the pyramid rows under them): the rows a
 * serial build makes there from the same input, given the same codec. Ranks that run together
 * also make each coarser level up to OctreeBuilder::lastPieceLevel, each its run of rows, from
 * the level below read across the pieces (StorePiecesReader), once every piece has made it.
 * The merge takes the pieces' rows in slab order, one piece per transaction with the progress
 * it completes, then makes the levels that every piece has not, as a serial build does; so it
 * resumes after a kill, and the store is the serial build's brick for brick. A piece's input description says which piece it is,
 * so that the pieces of another split, or another input, are refused instead of mixed.
 */
#pragma once

#include "../Parallel.h"
#include "../octree/LevelSink.h"
#include "../octree/Pieces.h"
#include "../octree/SplitVoxelVolume.h"
#include "Store.h"

#include <memory>
#include <vector>

#include <string>

namespace svx
{

/// Where piece `piece` (from 0) of `pieces` of the store at `store` is built: beside it.
std::string storePiecePath(const std::string& store, int piece, int pieces);
/// The input description a piece records: the whole build's, and which piece it is.
std::string pieceInput(const std::string& input, int piece, int pieces);

/// True when the store at `store` is complete and was built with these settings from this
/// input (what StoreWriter calls up to date), without taking its write lock: what every rank of
/// a parallel conversion asks before it begins its piece. False when there is no such store.
bool isStoreUpToDate(const std::string& store, const VolumeInfo& info, VolumeKind kind, int brickSize,
  bool baselines, const std::string& input);

/// The rows of every piece of a parallel conversion, each read from the piece that made it
/// (read-only, beside the pieces' own writers): what a piece's coarser level is made from.
class StorePiecesReader : public LevelSink
{
public:
  /// Opens pieces 0 to pieces - 1 of `store`; throws StoreError when one is missing.
  StorePiecesReader(const std::string& store, int pieces);
  ~StorePiecesReader() override;

  std::vector<SplitVoxel> readSplit(int level, int zBegin, int zEnd) override;
  std::vector<uint16_t> readValues(Representation representation, int level, int zBegin, int zEnd) override;
  std::vector<PackedLabelRow> readStatistics(int level, int zBegin, int zEnd) override;
  /// Read-only: these throw std::logic_error.
  void commit(const std::vector<LevelRows>&, const std::vector<PackedLabelRow>&, const BuildProgress&) override;
  void dropStatistics(int level) override;
  void finish() override;
  BuildProgress progress() override { return {}; }

private:
  /// The pieces that hold cell rows [zBegin, zEnd) of a level, and the part each holds.
  struct Part
  {
    size_t piece;
    int zBegin;
    int zEnd;
  };
  std::vector<Part> parts(int level, int zBegin, int zEnd) const;

  std::vector<std::unique_ptr<SqliteDatabase>> Pieces;
  StoreInfo Info;
};

/// Merges the complete pieces 0 to pieces - 1 of `store` into it and builds its coarser levels,
/// resuming a merge that stopped; then removes the pieces. Returns "merged", "resumed" or "up
/// to date". Throws StoreError naming a missing, unfinished or mismatched piece (and leaves
/// every piece as it was).
std::string mergeStorePieces(const std::string& store, int pieces, const TaskOptions& options = {});

} // namespace svx
