#include "Resample.h"

#include "ResampleKernel.h"
#include "ValueSampling.h"

#include <stdexcept>

namespace svx
{

namespace
{
/// Fills out[(i, j, k)] = sample(point of sample first + (i, j, k)), in parallel.
template<class Sample>
void sampleRegion(
  int rate, const Dims& first, const Dims& count, uint16_t* out, const TaskOptions& options, const Sample& sample)
{
  if (rate < 1)
  {
    throw std::invalid_argument("the sampling rate must be at least 1, got " + std::to_string(rate));
  }
  parallelForRows(count.y, count.z, options,
    [&](int y, int z)
    {
      uint16_t* line = out + linearIndex(count, 0, y, z);
      for (int x = 0; x < count.x; ++x)
      {
        line[x] = sample(samplePoint(rate, first.x + x, first.y + y, first.z + z));
      }
    });
}
} // namespace

void resampleRegion(const SplitVoxelLevel& level, int rate, const Dims& first, const Dims& count, uint16_t* out,
  const TaskOptions& options)
{
  const LevelView view = level.view();
  sampleRegion(rate, first, count, out, options, [&](const glm::vec3& p) { return view.sample(p); });
}

void resampleRegion(const ValueLevel& level, Representation representation, int rate, const Dims& first,
  const Dims& count, uint16_t* out, const TaskOptions& options)
{
  const ValueLevelView view{ level.codes.data(), level.dims, 1 << level.level, Dims(0), level.dims };
  if (representation == Representation::Linear)
  {
    sampleRegion(rate, first, count, out, options, [&](const glm::vec3& p) { return view.sampleLinear(p); });
  }
  else
  {
    sampleRegion(rate, first, count, out, options, [&](const glm::vec3& p) { return view.sampleNearest(p); });
  }
}

void resampleLevel(
  const SplitVoxelLevel& level, const Dims& volumeDims, int rate, uint16_t* out, const TaskOptions& options)
{
  resampleRegion(level, rate, Dims(0), resampledDims(volumeDims, rate), out, options);
}

} // namespace svx
