#include "Resample.h"

#include "ResampleKernel.h"

#include <stdexcept>

namespace svx
{

void resampleLevel(const SplitVoxelLevel& level, const Dims& volumeDims, int rate, uint16_t* out,
  const TaskOptions& options)
{
  if (rate < 1)
  {
    throw std::invalid_argument("the sampling rate must be at least 1, got " + std::to_string(rate));
  }
  const Dims outDims = resampledDims(volumeDims, rate);
  const LevelView view = level.view();
  const size_t rows = static_cast<size_t>(outDims.y) * static_cast<size_t>(outDims.z);
  parallelFor(rows, options, [&](size_t begin, size_t end) {
    for (size_t row = begin; row < end; ++row)
    {
      const int y = static_cast<int>(row % static_cast<size_t>(outDims.y));
      const int z = static_cast<int>(row / static_cast<size_t>(outDims.y));
      for (int x = 0; x < outDims.x; ++x)
      {
        out[linearIndex(outDims, x, y, z)] = resampleAt(view, rate, x, y, z);
      }
    }
  });
}

} // namespace svx
