/**
 * @file OctreeBuilder.h
 * @brief Builds the multiresolution octree bottom-up (DESIGN section 2) from input slabs, so
 * that memory is bounded by a slab rather than the volume.
 *
 * Phase 1 takes the input in slabs, one brick row of the first split level each (B N input
 * slices, plus the fit's M overlap slices on either side): it fits that split-voxel row and,
 * with baselines, makes the pyramid rows of levels 0 to log2 N (or only the input level). Phase 2 makes every coarser
 * level row by row from the level below, read back from the sink; the pyramids halve. Split
 * voxels (FitParameters::coarseFit):
 * * Direct (labels): phase 1 also keeps the label statistics of the first level's cells
 *   (LabelStatistics.h); each coarser level merges those of the level below, fits its cells to
 *   them (DirectLabelFit.h) and keeps its own for the level above, until the level above is
 *   done. So every level is fitted to the input's voxels under its cells.
 * * Hierarchy (the paper's; intensities always): each cell is fitted as a block of 4^3 octant
 *   values of the finer split voxels, with the overlap M in octants.
 * Each row is committed with the progress it completes, so a build can resume where it
 * stopped, and gives the same result as one that never stopped.
 */
#pragma once

#include "../Parallel.h"
#include "../fit/FitParameters.h"
#include "../fit/SurfacePlanes.h"
#include "LevelSink.h"
#include "SplitVoxelVolume.h"

#include <memory>
#include <utility>
#include <vector>

namespace svx
{

class OctreeBuilder
{
public:
  /// info: dims, codec and fit parameters (N must be a power of two). Throws
  /// std::invalid_argument for parameters an octree cannot have.
  /// inputLevel: without baselines, keep the input level alone (octreeLevels).
  OctreeBuilder(const VolumeInfo& info, int brickSize, bool baselines, LevelSink& sink, const TaskOptions& options,
    bool inputLevel = false);

  int slabCount() const { return SlabCount; }
  /// Piece `piece` of `pieces` of a parallel build (StorePieces.h): phase 1 of its run of
  /// slabs alone (pieceSlabs), and then, with buildPieceLevel, its run of the rows of each
  /// level up to lastPieceLevel. Another build merges the pieces and makes the rest.
  void setPiece(int piece, int pieces);
  int slabEnd() const { return SlabEnd; }
  /// The coarsest level the pieces of a parallel build make, each its run of rows: the last
  /// that has a brick row for every piece (the first split level at least).
  int lastPieceLevel() const;
  /// This piece's rows of a level above the first (up to lastPieceLevel), resuming; the rows
  /// of the level below come from `finer`, which reads every piece's (each piece must have
  /// finished that level).
  void buildPieceLevel(int level, LevelSink& finer);
  /// The first slab an earlier build did not finish (the first slab for a new build).
  int firstPendingSlab() const;
  /// Input slices [first, second) that slab k needs: its own plus the fit's overlap.
  std::pair<int, int> slabInput(int slab) const;
  /// Processes slab k; `codes` must cover slabInput(k).
  void addSlab(int slab, const SlabView<uint16_t>& codes);
  /// Phase 2: every level above the first, resuming where an earlier build stopped; then
  /// marks the sink complete. Needs every slab of the first level.
  void buildCoarserLevels();
  /// Brick rows of a level (brick z).
  int rowCount(int level) const;
  int firstLevel() const { return FirstLevel; }

  const std::vector<LevelShape>& levels() const { return Levels; }

  /// Labels: each split voxel takes its plane from `planes` where it gives one (SurfacePlanes.h)
  /// instead of the fit's. Null (the default): the fit's planes.
  void setSurfacePlanes(std::shared_ptr<const SurfacePlanes> planes) { Planes = std::move(planes); }

private:
  LevelRows splitRows(int level, int rowBegin, int rowEnd, std::vector<SplitVoxel> voxels) const;
  /// The split voxels of rows [rowBegin, rowEnd) of a coarse level, fitted to the level below
  /// (CoarseFit::Hierarchy), or to the label statistics merged from the level below, which
  /// are appended to `statistics` for the level above (CoarseFit::Direct). begin and end: the
  /// progress fractions the rows span.
  std::vector<SplitVoxel> hierarchyRows(
    LevelSink& finer, int level, int rowBegin, int rowEnd, double begin, double end);
  std::vector<SplitVoxel> directRows(LevelSink& finer, int level, int rowBegin, int rowEnd, double begin, double end,
    std::vector<PackedLabelRow>& statistics);
  /// The nearest and linear pyramids' rows, halved from the level below.
  std::vector<LevelRows> halvedPyramidRows(
    LevelSink& finer, int level, int rowBegin, int rowEnd, const TaskOptions& options);
  /// Makes and commits brick row `row` of a coarse level from `finer`'s level below.
  void buildRow(LevelSink& finer, int level, int row, double begin, double end);
  void commit(
    const std::vector<LevelRows>& rows, const std::vector<PackedLabelRow>& statistics, int level, int rowsDone);
  TaskOptions stage(double begin, double end) const;

  VolumeInfo Info;
  int BrickSize;
  bool Baselines;
  bool InputLevel; ///< the input level alone, without the pyramids
  LevelSink& Sink;
  TaskOptions Options;
  int FirstLevel;
  int RootLevel;
  int SlabCount;
  int Piece = 0;
  int Pieces = 1;
  int SlabBegin = 0;
  int SlabEnd = 0;
  bool DirectFit;
  std::vector<LevelShape> Levels;
  BuildProgress Progress;
  std::shared_ptr<const SurfacePlanes> Planes;
};

} // namespace svx
