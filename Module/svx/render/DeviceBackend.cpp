#include "DeviceBackend.h"

#include "CpuRays.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <string>

namespace svx
{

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

DeviceTimings HostBackend::castRays(
  const RenderScene& scene, const Camera& camera, const ImageSampling& sampling, const RayOutputs& out)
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
  castImageOnCpu(scene, camera, rayLimits.empty() ? nullptr : reinterpret_cast<const float*>(rayLimits.data()), Task,
    sampling, out);
  timings.kernelMilliseconds =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return timings;
}

} // namespace svx
