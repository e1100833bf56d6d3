#include "Resample.h"

#include "ResampleKernel.h"

#include <stdexcept>

namespace svx
{

void resampleRegion(const SplitVoxelLevel& level, int rate, const Dims& first, const Dims& count, uint16_t* out,
  const TaskOptions& options)
{
  if (rate < 1)
  {
    throw std::invalid_argument("the sampling rate must be at least 1, got " + std::to_string(rate));
  }
  const LevelView view = level.view();
  parallelForRows(count.y, count.z, options,
    [&](int y, int z)
    {
      uint16_t* line = out + linearIndex(count, 0, y, z);
      for (int x = 0; x < count.x; ++x)
      {
        line[x] = resampleAt(view, rate, first.x + x, first.y + y, first.z + z);
      }
    });
}

void resampleLevel(
  const SplitVoxelLevel& level, const Dims& volumeDims, int rate, uint16_t* out, const TaskOptions& options)
{
  resampleRegion(level, rate, Dims(0), resampledDims(volumeDims, rate), out, options);
}

} // namespace svx
