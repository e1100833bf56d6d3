#include "OctreeBuilder.h"

#include "../fit/DirectLabelFit.h"
#include "Conversion.h"
#include "Pyramid.h"
#include "Pieces.h"

#include <algorithm>
#include <stdexcept>
#include <tuple>

namespace svx
{

namespace
{
/// Phase 1 is the bulk of the work: each coarser level has an eighth of the cells of the one below.
constexpr double Phase1Share = 0.875;
/// Coarse rows fitted at a time: what they are fitted from stays a small multiple of their size.
constexpr int ChunkRows = 4;
} // namespace

OctreeBuilder::OctreeBuilder(
  const VolumeInfo& info, int brickSize, bool baselines, LevelSink& sink, const TaskOptions& options, bool inputLevel)
  : Info(info)
  , BrickSize(brickSize)
  , Baselines(baselines)
  , InputLevel(inputLevel && !baselines)
  , Sink(sink)
  , Options(options)
{
  const std::string problem = info.fit.validate();
  if (!problem.empty())
  {
    throw std::invalid_argument(problem);
  }
  if (brickSize < 2 || brickSize > MaxBrickSize)
  {
    throw std::invalid_argument(
      "the brick size must be between 2 and " + std::to_string(MaxBrickSize) + ", got " + std::to_string(brickSize));
  }
  if (glm::any(glm::lessThan(info.dims, Dims(1))))
  {
    throw std::invalid_argument("the volume has no voxels");
  }
  Levels = octreeLevels(info.dims, info.fit.blockSize, brickSize, baselines, inputLevel);
  FirstLevel = levelOfBlockSize(info.fit.blockSize);
  RootLevel = Levels.front().level;
  for (const LevelShape& shape : Levels)
  {
    RootLevel = std::max(RootLevel, shape.level);
  }
  SlabCount = rowCount(FirstLevel);
  SlabEnd = SlabCount;
  DirectFit = info.codec.kind() == VolumeKind::Labels && info.fit.coarseFit == CoarseFit::Direct;
  Progress = Sink.progress();
  Progress.rowsDone.resize(static_cast<size_t>(RootLevel + 1), 0);
}

int OctreeBuilder::rowCount(int level) const
{
  return (levelDims(Info.dims, level).z + BrickSize - 1) / BrickSize;
}

void OctreeBuilder::setPiece(int piece, int pieces)
{
  if (pieces < 1 || piece < 0 || piece >= pieces)
  {
    throw std::invalid_argument("piece " + std::to_string(piece) + " of " + std::to_string(pieces) + " is not a piece");
  }
  Piece = piece;
  Pieces = pieces;
  std::tie(SlabBegin, SlabEnd) = pieceSlabs(SlabCount, piece, pieces);
}

int OctreeBuilder::lastPieceLevel() const
{
  int level = FirstLevel;
  while (level < RootLevel && rowCount(level + 1) >= Pieces)
  {
    ++level;
  }
  return level;
}

void OctreeBuilder::buildPieceLevel(int level, LevelSink& finer)
{
  if (level <= FirstLevel || level > lastPieceLevel())
  {
    throw std::invalid_argument("level " + std::to_string(level) + " is not one that pieces make");
  }
  const auto [rowBegin, rowEnd] = pieceSlabs(rowCount(level), Piece, Pieces);
  for (int row = std::max(rowBegin, Progress.rows(level)); row < rowEnd; ++row)
  {
    buildRow(finer, level, row, 1.0, 1.0);
  }
  if (Options.progress && !Options.progress(1.0))
  {
    throw Cancelled();
  }
}

int OctreeBuilder::firstPendingSlab() const
{
  return std::max(SlabBegin, Progress.rows(FirstLevel));
}

std::pair<int, int> OctreeBuilder::slabInput(int slab) const
{
  const int slices = BrickSize * Info.fit.blockSize;
  return { std::max(0, slab * slices - Info.fit.overlap),
    std::min(Info.dims.z, (slab + 1) * slices + Info.fit.overlap) };
}

TaskOptions OctreeBuilder::stage(double begin, double end) const
{
  TaskOptions inner = Options;
  if (Options.progress)
  {
    const auto& outer = Options.progress;
    inner.progress = [outer, begin, end](double f) { return outer(begin + f * (end - begin)); };
  }
  return inner;
}

LevelRows OctreeBuilder::splitRows(int level, int rowBegin, int rowEnd, std::vector<SplitVoxel> voxels) const
{
  LevelRows rows;
  rows.representation = Representation::Split;
  rows.level = level;
  rows.zBegin = rowBegin;
  const Dims d = levelDims(Info.dims, level);
  rows.dims = Dims(d.x, d.y, rowEnd - rowBegin);
  rows.split = std::move(voxels);
  if (Planes && Info.codec.kind() == VolumeKind::Labels)
  {
    // Cells of 2^level input voxels; the fit's labels stay, the surface's plane between them
    // replaces the fit's where the surface gives one.
    const double size = static_cast<double>(1 << level);
    const size_t sx = static_cast<size_t>(d.x), sy = static_cast<size_t>(d.y);
    TaskOptions quiet = Options;
    quiet.progress = nullptr;
    parallelFor(rows.split.size(), quiet,
      [&](size_t begin, size_t end)
      {
        for (size_t i = begin; i < end; ++i)
        {
          SplitVoxel& v = rows.split[i];
          if (!v.isSplit())
          {
            continue;
          }
          const glm::dvec3 cell(double(i % sx), double((i / sx) % sy), double(rowBegin) + double(i / (sx * sy)));
          if (const std::optional<Plane> p =
                Planes->plane(cell * size, size, Info.codec.decode(v.back), Info.codec.decode(v.front)))
          {
            v.plane = encodePlane(*p);
          }
        }
      });
  }
  return rows;
}

void OctreeBuilder::commit(
  const std::vector<LevelRows>& rows, const std::vector<PackedLabelRow>& statistics, int level, int rowsDone)
{
  BuildProgress next = Progress;
  next.rowsDone[static_cast<size_t>(level)] = rowsDone;
  // Phase 1 also completes the pyramid rows below the first split level.
  for (const LevelRows& r : rows)
  {
    const int done = std::min(rowCount(r.level), (r.zBegin + r.dims.z + BrickSize - 1) / BrickSize);
    int& entry = next.rowsDone[static_cast<size_t>(r.level)];
    entry = std::max(entry, done);
  }
  Sink.commit(rows, statistics, next);
  Progress = next;
}

void OctreeBuilder::addSlab(int slab, const SlabView<uint16_t>& codes)
{
  if (slab < SlabBegin || slab >= SlabEnd)
  {
    throw std::invalid_argument("slab " + std::to_string(slab) + " is not one of this build's");
  }
  // A piece's progress is its own slabs'; a whole build leaves a share to the coarser levels.
  const double share = Pieces > 1 ? 1.0 : Phase1Share;
  const double begin = share * (slab - SlabBegin) / (SlabEnd - SlabBegin);
  const double end = share * (slab - SlabBegin + 1) / (SlabEnd - SlabBegin);
  const TaskOptions options = stage(begin, end);
  const int rowBegin = slab * BrickSize;
  const int rowEnd = std::min((slab + 1) * BrickSize, levelDims(Info.dims, FirstLevel).z);
  std::vector<LevelRows> rows;
  rows.push_back(
    splitRows(FirstLevel, rowBegin, rowEnd, fitRows(codes, Info.codec, Info.fit, rowBegin, rowEnd, options)));
  if (Baselines || InputLevel)
  {
    // Level 0 is the input itself, without the overlap; each next level halves the one below.
    const int z0 = slab * BrickSize * Info.fit.blockSize;
    const int z1 = std::min(Info.dims.z, (slab + 1) * BrickSize * Info.fit.blockSize);
    std::vector<uint16_t> input;
    input.reserve(static_cast<size_t>(Info.dims.x) * Info.dims.y * (z1 - z0));
    for (int z = z0; z < z1; ++z)
    {
      const uint16_t* slice = &codes.at(0, 0, z);
      input.insert(input.end(), slice, slice + static_cast<size_t>(Info.dims.x) * Info.dims.y);
    }
    for (Representation r : { Representation::Nearest, Representation::Linear })
    {
      if (InputLevel && r != Representation::Linear)
      {
        continue;
      }
      LevelRows fine;
      fine.representation = r;
      fine.level = 0;
      fine.zBegin = z0;
      fine.dims = Dims(Info.dims.x, Info.dims.y, z1 - z0);
      fine.values = input;
      for (int level = 1; level <= FirstLevel && Baselines; ++level)
      {
        LevelRows coarse;
        coarse.representation = r;
        coarse.level = level;
        coarse.zBegin = fine.zBegin / 2;
        coarse.values = halveSlab({ fine.values.data(), fine.dims }, r, Info.codec, options);
        coarse.dims = blockGridDims(fine.dims, 2);
        rows.push_back(std::move(fine));
        fine = std::move(coarse);
      }
      rows.push_back(std::move(fine));
    }
  }
  std::vector<PackedLabelRow> statistics;
  if (DirectFit && RootLevel > FirstLevel)
  {
    // A row at a time: unpacked, statistics outweigh the codes they come from. A short pass
    // beside the fit, which reports the progress.
    TaskOptions quiet = options;
    quiet.progress = nullptr;
    for (int z = rowBegin; z < rowEnd; ++z)
    {
      packLabelStatistics(blockLabelStatistics(codes, Info.fit.blockSize, z, z + 1, quiet), z, z + 1, statistics);
    }
  }
  commit(rows, statistics, FirstLevel, slab + 1);
  if (Options.progress && !Options.progress(end))
  {
    throw Cancelled();
  }
}

std::vector<SplitVoxel> OctreeBuilder::hierarchyRows(
  LevelSink& finerSink, int level, int rowBegin, int rowEnd, double begin, double end)
{
  // Fitted, as blocks of 4^3, to the octant values of the finer level's split voxels, with the
  // overlap in octants; the octants (8 codes per finer cell) are made a few rows at a time, so
  // that they never outweigh the finer rows they come from.
  FitParameters coarse = Info.fit;
  coarse.blockSize = 4;
  const Dims fineDims = levelDims(Info.dims, level - 1);
  const int reach = (coarse.overlap + 1) / 2;
  const int z0 = std::max(0, 2 * rowBegin - reach);
  const int z1 = std::min(fineDims.z, 2 * rowEnd + reach);
  const std::vector<SplitVoxel> finer = finerSink.readSplit(level - 1, z0, z1);
  const size_t finePlane = static_cast<size_t>(fineDims.x) * static_cast<size_t>(fineDims.y);
  std::vector<SplitVoxel> voxels;
  for (int c0 = rowBegin; c0 < rowEnd; c0 += ChunkRows)
  {
    const int c1 = std::min(c0 + ChunkRows, rowEnd);
    const int f0 = std::max(z0, 2 * c0 - reach);
    const int f1 = std::min(z1, 2 * c1 + reach);
    const TaskOptions chunk = stage(begin + (end - begin) * (c0 - rowBegin) / (rowEnd - rowBegin),
      begin + (end - begin) * (c1 - rowBegin) / (rowEnd - rowBegin));
    const std::vector<uint16_t> octants =
      octantCodes(finer.data() + (f0 - z0) * finePlane, Dims(fineDims.x, fineDims.y, f1 - f0), chunk);
    const std::vector<SplitVoxel> fitted =
      fitRows({ octants.data(), fineDims * 2, 2 * f0, 2 * f1 }, Info.codec, coarse, c0, c1, chunk);
    voxels.insert(voxels.end(), fitted.begin(), fitted.end());
  }
  return voxels;
}

std::vector<SplitVoxel> OctreeBuilder::directRows(LevelSink& finerSink, int level, int rowBegin, int rowEnd,
  double begin, double end, std::vector<PackedLabelRow>& statistics)
{
  // The label statistics of a few rows at a time, with a row of neighbours on either side for
  // the shading planes; each row is merged once, from two rows of the level below, and kept
  // for the level above.
  const Dims dims = levelDims(Info.dims, level);
  const Dims fineDims = levelDims(Info.dims, level - 1);
  TaskOptions quiet = Options; // short passes: the fit reports the progress
  quiet.progress = nullptr;
  const auto mergedRow = [&](int z)
  {
    const std::vector<PackedLabelRow> finer =
      finerSink.readStatistics(level - 1, 2 * z, std::min(fineDims.z, 2 * z + 2));
    return mergeLabelStatistics(unpackLabelStatistics(finer, fineDims), dims, z, z + 1, quiet);
  };
  LabelStatisticsRows window;
  window.level = level;
  window.zBegin = std::max(0, rowBegin - 1);
  window.dims = Dims(dims.x, dims.y, 0);
  std::vector<SplitVoxel> voxels;
  for (int c0 = rowBegin; c0 < rowEnd; c0 += ChunkRows)
  {
    const int c1 = std::min(c0 + ChunkRows, rowEnd);
    const int s0 = std::max(0, c0 - 1);
    const int s1 = std::min(dims.z, c1 + 1);
    window = window.rows(s0, std::max(s0, window.zBegin + window.dims.z));
    while (window.zBegin + window.dims.z < s1)
    {
      window.append(mergedRow(window.zBegin + window.dims.z));
    }
    const TaskOptions chunk = stage(begin + (end - begin) * (c0 - rowBegin) / (rowEnd - rowBegin),
      begin + (end - begin) * (c1 - rowBegin) / (rowEnd - rowBegin));
    const std::vector<SplitVoxel> fitted = fitLabelRows(window, c0, c1, Info.fit, chunk);
    voxels.insert(voxels.end(), fitted.begin(), fitted.end());
    if (level < RootLevel)
    {
      packLabelStatistics(window, c0, c1, statistics);
    }
  }
  return voxels;
}

std::vector<LevelRows> OctreeBuilder::halvedPyramidRows(
  LevelSink& finer, int level, int rowBegin, int rowEnd, const TaskOptions& options)
{
  const Dims fineDims = levelDims(Info.dims, level - 1);
  const Dims dims = levelDims(Info.dims, level);
  std::vector<LevelRows> rows;
  for (Representation r : { Representation::Nearest, Representation::Linear })
  {
    const int f0 = 2 * rowBegin;
    const int f1 = std::min(fineDims.z, 2 * rowEnd);
    const std::vector<uint16_t> fine = finer.readValues(r, level - 1, f0, f1);
    LevelRows halved;
    halved.representation = r;
    halved.level = level;
    halved.zBegin = rowBegin;
    halved.dims = Dims(dims.x, dims.y, rowEnd - rowBegin);
    halved.values = halveSlab({ fine.data(), Dims(fineDims.x, fineDims.y, f1 - f0) }, r, Info.codec, options);
    rows.push_back(std::move(halved));
  }
  return rows;
}

void OctreeBuilder::buildRow(LevelSink& finer, int level, int row, double begin, double end)
{
  const int rowBegin = row * BrickSize;
  const int rowEnd = std::min(rowBegin + BrickSize, levelDims(Info.dims, level).z);
  std::vector<LevelRows> rows;
  std::vector<PackedLabelRow> statistics;
  rows.push_back(splitRows(level, rowBegin, rowEnd,
    DirectFit ? directRows(finer, level, rowBegin, rowEnd, begin, end, statistics)
              : hierarchyRows(finer, level, rowBegin, rowEnd, begin, end)));
  if (Baselines)
  {
    std::vector<LevelRows> halved = halvedPyramidRows(finer, level, rowBegin, rowEnd, stage(begin, end));
    rows.insert(rows.end(), std::make_move_iterator(halved.begin()), std::make_move_iterator(halved.end()));
  }
  commit(rows, statistics, level, row + 1);
  if (Options.progress && !Options.progress(begin))
  {
    throw Cancelled();
  }
}

void OctreeBuilder::buildCoarserLevels()
{
  if (Progress.rows(FirstLevel) < SlabCount)
  {
    throw std::logic_error("the coarser levels need every slab of the first level; " +
      std::to_string(Progress.rows(FirstLevel)) + " of " + std::to_string(SlabCount) + " are done");
  }
  int totalRows = 0;
  for (int level = FirstLevel + 1; level <= RootLevel; ++level)
  {
    totalRows += rowCount(level);
  }
  int rowsSoFar = 0;
  for (int level = FirstLevel + 1; level <= RootLevel; ++level)
  {
      for (int row = 0; row < rowCount(level); ++row, ++rowsSoFar)
    {
      if (row < Progress.rows(level))
      {
        continue;
      }
      const double begin = Phase1Share + (1.0 - Phase1Share) * rowsSoFar / totalRows;
      const double end = Phase1Share + (1.0 - Phase1Share) * (rowsSoFar + 1) / totalRows;
      buildRow(Sink, level, row, begin, end);
    }
    if (DirectFit)
    {
      Sink.dropStatistics(level - 1);
    }
  }
  Sink.finish();
  if (Options.progress)
  {
    Options.progress(1.0);
  }
}

} // namespace svx
