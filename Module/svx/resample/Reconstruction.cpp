#include "Reconstruction.h"

#include "ResampleKernel.h"

#include <tbb/enumerable_thread_specific.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>

namespace svx
{

ReconstructionStats measureReconstruction(
  const SplitVoxelLevel& level, const VolumeView<uint16_t>& codes, const ValueCodec& codec, const TaskOptions& options)
{
  struct Sums
  {
    uint64_t equal = 0;
    uint64_t absError = 0;
    uint64_t squaredError = 0;
  };
  // Integer sums: the result does not depend on how the work was split among threads.
  tbb::enumerable_thread_specific<Sums> sums;
  const LevelView view = level.view();
  const Dims d = codes.dims;
  parallelForRows(d.y, d.z, options,
    [&](int y, int z)
    {
      Sums& s = sums.local();
      for (int x = 0; x < d.x; ++x)
      {
        const int got = resampleAt(view, 1, x, y, z);
        const int want = codes.at(x, y, z);
        const uint64_t e = static_cast<uint64_t>(std::abs(got - want));
        s.equal += e == 0;
        s.absError += e;
        s.squaredError += e * e;
      }
    });
  Sums total;
  for (const Sums& s : sums)
  {
    total.equal += s.equal;
    total.absError += s.absError;
    total.squaredError += s.squaredError;
  }
  ReconstructionStats stats;
  stats.voxels = voxelCount(d);
  stats.equal = total.equal;
  if (codec.kind() == VolumeKind::Intensity && stats.voxels > 0)
  {
    const double n = static_cast<double>(stats.voxels);
    stats.meanAbsError = codec.scale() * static_cast<double>(total.absError) / n;
    stats.rmsError = codec.scale() * std::sqrt(static_cast<double>(total.squaredError) / n);
  }
  return stats;
}

} // namespace svx
