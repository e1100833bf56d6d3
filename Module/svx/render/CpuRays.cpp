#include "CpuRays.h"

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
  void merge(uint8_t* out)
  {
    if (!out)
    {
      return;
    }
    for (const std::vector<uint8_t>& marks : Marks)
    {
      std::transform(marks.begin(), marks.end(), out, out, [](uint8_t a, uint8_t b) { return a | b; });
    }
  }

private:
  tbb::enumerable_thread_specific<std::vector<uint8_t>> Marks;
};

struct Sample
{
  glm::vec4 rgba{ 0.0f };
  float hitDepth = -1.0f;
  uint16_t hitCode = 0;
};

Sample sampleOf(const RayResult& r)
{
  return { glm::vec4(r.color, r.alpha), r.hitT, r.hitCode };
}

/// The grid positions along one image axis: every `step` pixels from 0, and the last pixel.
std::vector<int> gridPositions(int pixels, int step)
{
  std::vector<int> positions;
  for (int p = 0;; p += step)
  {
    positions.push_back(std::min(p, pixels - 1));
    if (p >= pixels - 1)
    {
      break;
    }
  }
  if (positions.size() == 1)
  {
    positions.push_back(0); // one pixel: a block of no width
  }
  return positions;
}

/// One block of the first grid, [x0, x0 + w] x [y0, y0 + h] (corners included), refined where
/// its corners disagree; it writes the pixels it owns: its own less its top and right edges,
/// which belong to the next blocks, unless it is the last.
class Block
{
public:
  static constexpr int MaxEdge = 16;

  Block(const RenderScene& scene, const PixelRays& rays, const float* rayLimits, uint8_t* marks, float threshold)
    : Scene(scene)
    , Rays(rays)
    , RayLimits(rayLimits)
    , Marks(marks)
    , Threshold(threshold)
  {
  }

  void sample(int x0, int y0, int w, int h, const Sample corners[4], bool lastX, bool lastY, const RayOutputs& out)
  {
    X0 = x0;
    Y0 = y0;
    W = w;
    H = h;
    std::fill(Cast, Cast + (W + 1) * (H + 1), false);
    const int cx[4] = { 0, W, 0, W }, cy[4] = { 0, 0, H, H };
    for (int c = 0; c < 4; ++c)
    {
      at(cx[c], cy[c]) = corners[c];
      Cast[index(cx[c], cy[c])] = true;
    }
    refine(0, W, 0, H);
    const int xEnd = lastX ? W : std::max(W - 1, 0), yEnd = lastY ? H : std::max(H - 1, 0);
    for (int y = 0; y <= yEnd; ++y)
      for (int x = 0; x <= xEnd; ++x)
      {
        const size_t p = static_cast<size_t>(Y0 + y) * static_cast<size_t>(Rays.camera.width) + static_cast<size_t>(X0 + x);
        const Sample& s = at(x, y);
        out.rgba[p] = s.rgba;
        out.hitDepth[p] = s.hitDepth;
        out.hitCode[p] = s.hitCode;
      }
  }

private:
  int index(int x, int y) const { return y * (W + 1) + x; }
  Sample& at(int x, int y) { return Samples[index(x, y)]; }

  void cast(int x, int y)
  {
    if (!Cast[index(x, y)])
    {
      at(x, y) = sampleOf(castPixel(Scene, Rays, RayLimits, X0 + x, Y0 + y, Marks));
      Cast[index(x, y)] = true;
    }
  }

  bool agree(int x0, int x1, int y0, int y1)
  {
    glm::vec4 low = at(x0, y0).rgba, high = low;
    for (const Sample* s : { &at(x1, y0), &at(x0, y1), &at(x1, y1) })
    {
      low = glm::min(low, s->rgba);
      high = glm::max(high, s->rgba);
    }
    const glm::vec4 spread = high - low;
    return glm::max(glm::max(spread.x, spread.y), glm::max(spread.z, spread.w)) <= Threshold;
  }

  /// Fills the pixels of [x0, x1] x [y0, y1] not cast from its corners, bilinearly (hits from
  /// the nearest corner).
  void fill(int x0, int x1, int y0, int y1)
  {
    const Sample c00 = at(x0, y0), c10 = at(x1, y0), c01 = at(x0, y1), c11 = at(x1, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
      {
        if (Cast[index(x, y)])
        {
          continue;
        }
        const float u = x1 > x0 ? static_cast<float>(x - x0) / static_cast<float>(x1 - x0) : 0.0f;
        const float v = y1 > y0 ? static_cast<float>(y - y0) / static_cast<float>(y1 - y0) : 0.0f;
        Sample& s = at(x, y);
        s.rgba = glm::mix(glm::mix(c00.rgba, c10.rgba, u), glm::mix(c01.rgba, c11.rgba, u), v);
        const Sample& nearest = u < 0.5f ? (v < 0.5f ? c00 : c01) : (v < 0.5f ? c10 : c11);
        s.hitDepth = nearest.hitDepth;
        s.hitCode = nearest.hitCode;
      }
  }

  void refine(int x0, int x1, int y0, int y1)
  {
    if (x1 - x0 <= 1 && y1 - y0 <= 1)
    {
      return; // every pixel a corner
    }
    if (agree(x0, x1, y0, y1))
    {
      fill(x0, x1, y0, y1);
      return;
    }
    const int mx = x1 - x0 > 1 ? (x0 + x1) / 2 : -1;
    const int my = y1 - y0 > 1 ? (y0 + y1) / 2 : -1;
    if (mx >= 0)
    {
      cast(mx, y0);
      cast(mx, y1);
    }
    if (my >= 0)
    {
      cast(x0, my);
      cast(x1, my);
    }
    if (mx >= 0 && my >= 0)
    {
      cast(mx, my);
      refine(x0, mx, y0, my);
      refine(mx, x1, y0, my);
      refine(x0, mx, my, y1);
      refine(mx, x1, my, y1);
    }
    else if (mx >= 0)
    {
      refine(x0, mx, y0, y1);
      refine(mx, x1, y0, y1);
    }
    else
    {
      refine(x0, x1, y0, my);
      refine(x0, x1, my, y1);
    }
  }

  const RenderScene& Scene;
  const PixelRays& Rays;
  const float* RayLimits;
  uint8_t* Marks;
  float Threshold;
  int X0 = 0, Y0 = 0, W = 0, H = 0;
  Sample Samples[(MaxEdge + 1) * (MaxEdge + 1)];
  bool Cast[(MaxEdge + 1) * (MaxEdge + 1)];
};
} // namespace

int imageStepForTolerance(float pixelTolerance)
{
  int step = 1;
  while (step * 2 <= pixelTolerance && step * 2 <= Block::MaxEdge)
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
  if (out.touched)
  {
    std::fill(out.touched, out.touched + leaves, uint8_t(0));
  }
  touched.merge(out.touched);
}

void castImageOnCpu(const RenderScene& scene, const Camera& camera, const float* rayLimits, const TaskOptions& task,
  const ImageSampling& sampling, const RayOutputs& out)
{
  const int step = std::clamp(sampling.step, 1, static_cast<int>(Block::MaxEdge));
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
  const std::vector<int> gx = gridPositions(camera.width, step), gy = gridPositions(camera.height, step);
  const size_t columns = gx.size();
  // The first grid's rays, row by row.
  std::vector<Sample> grid(columns * gy.size());
  parallelForRows(static_cast<int>(gy.size()), 1, task,
    [&](int r, int)
    {
      for (size_t c = 0; c < columns; ++c)
      {
        grid[static_cast<size_t>(r) * columns + c] = sampleOf(castPixel(scene, rays, rayLimits, gx[c], gy[r], touched.local()));
      }
    });
  // Its blocks, refined where their corners disagree, a row of blocks at a time.
  tbb::enumerable_thread_specific<std::unique_ptr<Block>> blocks;
  parallelForRows(static_cast<int>(gy.size()) - 1, 1, task,
    [&](int r, int)
    {
      std::unique_ptr<Block>& block = blocks.local();
      if (!block)
      {
        block = std::make_unique<Block>(scene, rays, rayLimits, touched.local(), sampling.threshold);
      }
      for (size_t c = 0; c + 1 < columns; ++c)
      {
        const size_t i = static_cast<size_t>(r) * columns + c;
        const Sample corners[4] = { grid[i], grid[i + 1], grid[i + columns], grid[i + columns + 1] };
        block->sample(gx[c], gy[r], gx[c + 1] - gx[c], gy[r + 1] - gy[r], corners, c + 2 == columns,
          static_cast<size_t>(r) + 2 == gy.size(), out);
      }
    });
  if (out.touched)
  {
    std::fill(out.touched, out.touched + leaves, uint8_t(0));
  }
  touched.merge(out.touched);
}

} // namespace svx
