#include "Conversion.h"

#include "BlockFit.h"
#include "FitWindow.h"

#include <tbb/enumerable_thread_specific.h>

namespace svx
{

SplitVoxelLevel fitLevel(
  const VolumeView<uint16_t>& codes, const ValueCodec& codec, const FitParameters& params, const TaskOptions& options)
{
  SplitVoxelLevel level;
  level.blockSize = params.blockSize;
  level.dims = blockGridDims(codes.dims, params.blockSize);
  level.voxels.resize(voxelCount(level.dims));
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

  const Dims g = level.dims;
  parallelForRows(g.y, g.z, options,
    [&](int by, int bz)
    {
      Scratch& s = scratch.local();
      for (int bx = 0; bx < g.x; ++bx)
      {
        s.window.gather(codes, Dims(bx, by, bz), params);
        level.voxels[linearIndex(g, bx, by, bz)] = s.fitter.fit(s.window);
      }
    });
  return level;
}

} // namespace svx
