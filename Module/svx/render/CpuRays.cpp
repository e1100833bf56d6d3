#include "CpuRays.h"

#include "ImageLevels.h"
#include "RayCaster.h"

#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <vector>

namespace svx
{

namespace
{
// The per-ray code compiled twice, for x86-64 and for x86-64-v3 (AVX2, FMA: floor in one
// instruction, fused multiply-adds), the second taken where the CPU has it. flatten inlines
// everything these call into each clone, so that all of it is compiled for its target.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(SVX_NO_CPU_CLONES)
#define SVX_CPU_CLONES __attribute__((target_clones("arch=x86-64-v3", "default"), flatten))
#else
#define SVX_CPU_CLONES
#endif

/// One pixel's ray.
SVX_CPU_CLONES RayResult castPixel(
  const RenderScene& scene, const PixelRays& rays, const float* rayLimits, int x, int y, uint8_t* marks)
{
  const size_t p = static_cast<size_t>(y) * static_cast<size_t>(rays.camera.width) + static_cast<size_t>(x);
  return castRay(scene, rays(x, y), rayLimits ? rayLimits[p] : raycast::Infinity, marks);
}

/// The rays of one row of pixels.
SVX_CPU_CLONES void castRow(
  const RenderScene& scene, const PixelRays& rays, const float* rayLimits, int y, uint8_t* marks, const RayOutputs& out)
{
  const int width = rays.camera.width;
  for (int x = 0; x < width; ++x)
  {
    const size_t p = static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x);
    const RayResult r = castRay(scene, rays(x, y), rayLimits ? rayLimits[p] : raycast::Infinity, marks);
    out.rgba[p] = glm::vec4(r.color, r.alpha);
    out.hitDepth[p] = r.hitT;
    out.hitCode[p] = r.hitCode;
  }
}

/// Each thread's marks of the leaves its rays entered, merged into the outputs after the frame.
class TouchedLeaves
{
public:
  explicit TouchedLeaves(size_t leaves)
    : Marks(std::vector<uint8_t>(leaves, 0))
  {
  }
  uint8_t* local() { return Marks.local().data(); }
  /// out[i] = 1 where some thread's ray entered leaf i, else 0.
  void merge(uint8_t* out, size_t leaves)
  {
    if (!out)
    {
      return;
    }
    std::fill(out, out + leaves, uint8_t(0));
    for (const std::vector<uint8_t>& marks : Marks)
    {
      std::transform(marks.begin(), marks.end(), out, out, [](uint8_t a, uint8_t b) { return a | b; });
    }
  }

private:
  tbb::enumerable_thread_specific<std::vector<uint8_t>> Marks;
};

} // namespace

int imageStepForTolerance(float pixelTolerance)
{
  int step = 1;
  while (step * 2 <= pixelTolerance && step * 2 <= MaxImageStep)
  {
    step *= 2;
  }
  return step;
}

void castRaysOnCpu(const RenderScene& scene, const Camera& camera, const float* rayLimits, const TaskOptions& task,
  const RayOutputs& out)
{
  const size_t leaves = static_cast<size_t>(scene.leafCount);
  if (!leaves)
  {
    return;
  }
  TouchedLeaves touched(leaves);
  const PixelRays rays(camera);
  parallelForRows(camera.height, 1, task, [&](int y, int) { castRow(scene, rays, rayLimits, y, touched.local(), out); });
  touched.merge(out.touched, leaves);
}

void castImageOnCpu(const RenderScene& scene, const Camera& camera, const float* rayLimits, const TaskOptions& task,
  const ImageSampling& sampling, const RayOutputs& out)
{
  const int step = std::clamp(sampling.step, 1, MaxImageStep);
  if (step == 1)
  {
    castRaysOnCpu(scene, camera, rayLimits, task, out);
    return;
  }
  const size_t leaves = static_cast<size_t>(scene.leafCount);
  if (!leaves)
  {
    return;
  }
  TouchedLeaves touched(leaves);
  const PixelRays rays(camera);
  ImageGrid grid = imageGrid(camera.width, camera.height, step, sampling.threshold);
  thread_local std::vector<ImageSample> samples; // kept from frame to frame
  samples.resize(static_cast<size_t>(grid.columns) * static_cast<size_t>(grid.rows));
  grid.samples = samples.data();
  const auto cast = [&](int x, int y)
  {
    const RayResult r = castPixel(scene, rays, rayLimits, x, y, touched.local());
    return ImageSample{ glm::vec4(r.color, r.alpha), r.hitT, r.hitCode };
  };
  // The first grid's rays, then each level's points, a row at a time.
  parallelForRows((grid.rows - 1) / step + 1, 1, task,
    [&](int r, int)
    {
      for (int x = 0; x < grid.columns; x += step)
      {
        grid.at(x, r * step) = cast(grid.pixelX(x), grid.pixelY(r * step));
      }
    });
  for (int half = step / 2; half >= 1; half /= 2)
  {
    parallelForRows((grid.rows - 1) / half + 1, 1, task,
      [&](int r, int)
      {
        for (int x = 0; x < grid.columns; x += half)
        {
          sampleLevelPoint(grid, half, x, r * half, cast);
        }
      });
  }
  parallelForRows(camera.height, 1, task,
    [&](int y, int)
    {
      for (int x = 0; x < camera.width; ++x)
      {
        const size_t p = static_cast<size_t>(y) * static_cast<size_t>(camera.width) + static_cast<size_t>(x);
        const ImageSample& s = grid.at(x, y);
        out.rgba[p] = s.rgba;
        out.hitDepth[p] = s.hitDepth;
        out.hitCode[p] = s.hitCode;
      }
    });
  touched.merge(out.touched, leaves);
}

} // namespace svx
