#include "DeviceBackend.h"

#include "RayCaster.h"

#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <string>

namespace svx
{

namespace
{
// The per-ray code compiled twice, for x86-64 and for x86-64-v3 (AVX2, FMA: floor in one
// instruction, fused multiply-adds), the second taken where the CPU has it. flatten inlines
// everything the row calls into each clone, so that all of it is compiled for its target.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(SVX_NO_CPU_CLONES)
#define SVX_CPU_CLONES __attribute__((target_clones("arch=x86-64-v3", "default"), flatten))
#else
#define SVX_CPU_CLONES
#endif

/// The rays of one row of pixels.
SVX_CPU_CLONES void castRow(const RenderScene& scene, const PixelRays& rays, const float* rayLimits, int y, int width,
  uint8_t* marks, const RayOutputs& out)
{
  for (int x = 0; x < width; ++x)
  {
    const size_t p = static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x);
    const float limit = rayLimits ? rayLimits[p] : raycast::Infinity;
    const RayResult r = castRay(scene, rays(x, y), limit, marks);
    out.rgba[p] = glm::vec4(r.color, r.alpha);
    out.hitDepth[p] = r.hitT;
    out.hitCode[p] = r.hitCode;
  }
}
} // namespace

void castRaysOnCpu(const RenderScene& scene, const Camera& camera, const float* rayLimits, const TaskOptions& task,
  const RayOutputs& out)
{
  const size_t leaves = static_cast<size_t>(scene.leafCount);
  if (!leaves)
  {
    return;
  }
  // Each thread marks the leaves its rays enter; the marks are merged after the frame.
  tbb::enumerable_thread_specific<std::vector<uint8_t>> touched(std::vector<uint8_t>(leaves, 0));
  const PixelRays rays(camera);
  parallelForRows(camera.height, 1, task,
    [&](int y, int)
    {
      castRow(scene, rays, rayLimits, y, camera.width, touched.local().data(), out);
    });
  if (out.touched)
  {
    std::fill(out.touched, out.touched + leaves, uint8_t(0));
    for (const std::vector<uint8_t>& marks : touched)
    {
      std::transform(marks.begin(), marks.end(), out.touched, out.touched, [](uint8_t a, uint8_t b) { return a | b; });
    }
  }
}

HostBackend::HostBackend(size_t memoryBytes, TaskOptions task)
  : MemoryBytes(memoryBytes)
  , Task(task)
{
}

void HostBackend::allocatePool(size_t bytes)
{
  if (bytes > MemoryBytes)
  {
    throw std::invalid_argument("a device pool of " + std::to_string(bytes) + " bytes does not fit the device's " +
      std::to_string(MemoryBytes));
  }
  Pool.clear();
  Pool.shrink_to_fit();
  Pool.assign(bytes, 0);
  Pending.clear();
}

uint8_t* HostBackend::staging(size_t bytes)
{
  if (!Pending.empty())
  {
    throw std::logic_error("HostBackend::staging: the frame's copies are still queued");
  }
  // A fresh buffer each frame, so that a copy made from a stale staging pointer shows.
  Staging.assign(bytes, 0xEE);
  return Staging.data();
}

void HostBackend::copyToPool(size_t stagingOffset, size_t poolOffset, size_t bytes)
{
  if (stagingOffset + bytes > Staging.size() || poolOffset + bytes > Pool.size())
  {
    throw std::out_of_range("HostBackend::copyToPool: a copy outside the staging buffer or the pool");
  }
  Pending.push_back({ stagingOffset, poolOffset, bytes });
}

const void* HostBackend::setTable(Table table, const void* data, size_t bytes)
{
  std::vector<uint8_t>& t = Tables[static_cast<size_t>(table)];
  t.assign(static_cast<const uint8_t*>(data), static_cast<const uint8_t*>(data) + bytes);
  return t.data();
}

DeviceTimings HostBackend::castRays(const RenderScene& scene, const Camera& camera, const RayOutputs& out)
{
  DeviceTimings timings;
  auto start = std::chrono::steady_clock::now();
  // The queued copies land before the rays, as on a stream.
  for (const Copy& c : Pending)
  {
    std::memcpy(Pool.data() + c.poolOffset, Staging.data() + c.stagingOffset, c.bytes);
  }
  Copies.swap(Pending);
  Pending.clear();
  auto now = std::chrono::steady_clock::now();
  timings.uploadMilliseconds = std::chrono::duration<double, std::milli>(now - start).count();
  start = now;
  const Table limits = Table::RayLimits;
  const std::vector<uint8_t>& rayLimits = Tables[static_cast<size_t>(limits)];
  castRaysOnCpu(
    scene, camera, rayLimits.empty() ? nullptr : reinterpret_cast<const float*>(rayLimits.data()), Task, out);
  timings.kernelMilliseconds =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return timings;
}

} // namespace svx
