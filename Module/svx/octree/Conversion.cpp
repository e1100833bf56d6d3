#include "Conversion.h"

#include "../fit/BlockFit.h"
#include "../fit/BlockRanges.h"
#include "../fit/FitWindow.h"
#include "../fit/VoxelSplits.h"
#include "MemoryLevels.h"
#include "OctreeBuilder.h"

#include <tbb/enumerable_thread_specific.h>

namespace svx
{

std::vector<SplitVoxel> fitRows(const SlabView<uint16_t>& codes, const ValueCodec& codec, const FitParameters& params,
  int rowBegin, int rowEnd, const TaskOptions& options)
{
  const Dims g = blockGridDims(codes.dims, params.blockSize);
  const Dims rows(g.x, g.y, rowEnd - rowBegin);
  std::vector<SplitVoxel> voxels(voxelCount(rows));
  const double threshold = codec.toCodeUnits(params.intensityThreshold);
  struct Scratch
  {
    FitWindow window;
    BlockFitter fitter;
  };
  tbb::enumerable_thread_specific<Scratch> scratch(
    [&] {
      return Scratch{ FitWindow{}, BlockFitter(codec.kind(), params, threshold) };
    });
  // Blocks within `reach` blocks cover the window: when they hold one value, or intensities
  // closer than the threshold, the full fit would give a uniform voxel, and so does this.
  const int reach = (params.overlap + params.blockSize - 1) / params.blockSize;
  TaskOptions quiet = options; // a short pass: the fit below reports the progress
  quiet.progress = nullptr;
  const BlockRanges ranges(codes, params.blockSize, rowBegin - reach, rowEnd + reach, quiet);
  const bool labels = codec.kind() == VolumeKind::Labels;
  const bool blockStatistics = params.statistics == FitStatistics::Block;
  const bool voxelSplits = labels && params.blockSize == 2;
  parallelForRows(rows.y, rows.z, options,
    [&](int by, int row)
    {
      Scratch& s = scratch.local();
      for (int bx = 0; bx < rows.x; ++bx)
      {
        const Dims block(bx, by, rowBegin + row);
        SplitVoxel& out = voxels[linearIndex(rows, bx, by, row)];
        const auto [low, high] = ranges.around(block, reach);
        if (low == high)
        {
          out = makeUniformVoxel(low);
          continue;
        }
        if (!labels && static_cast<double>(high - low) < threshold)
        {
          out = s.fitter.uniformBlock(codes, block, params.blockSize);
          continue;
        }
        s.window.gather(codes, block, params);
        out = blockStatistics ? s.fitter.fitBlockInWindow(s.window) : s.fitter.fit(s.window);
        if (voxelSplits)
        {
          out = asVoxelSplit(out, s.window);
        }
      }
    });
  return voxels;
}

SplitVoxelLevel fitLevel(
  const VolumeView<uint16_t>& codes, const ValueCodec& codec, const FitParameters& params, const TaskOptions& options)
{
  SplitVoxelLevel level;
  level.blockSize = params.blockSize;
  level.dims = blockGridDims(codes.dims, params.blockSize);
  level.voxels = fitRows(codes, codec, params, 0, level.dims.z, options);
  return level;
}

SplitVoxelVolume buildOctree(
  const VolumeInfo& info, const uint16_t* codes, const OctreeOptions& octree, const TaskOptions& options)
{
  MemoryLevels sink(info, octree.brickSize,
    octreeLevels(info.dims, info.fit.blockSize, octree.brickSize, octree.baselines, octree.inputLevel));
  OctreeBuilder builder(info, octree.brickSize, octree.baselines, sink, options, octree.inputLevel);
  builder.setSurfacePlanes(octree.surfacePlanes);
  const SlabView<uint16_t> whole(VolumeView<uint16_t>{ codes, info.dims });
  for (int slab = 0; slab < builder.slabCount(); ++slab)
  {
    builder.addSlab(slab, whole);
  }
  builder.buildCoarserLevels();
  return sink.release();
}

} // namespace svx
