/**
 * @file DeviceBackend.h
 * @brief Where rays can be cast besides the CPU loop: memory for the device brick pool and the
 * frame's tables, and a launch of the per-ray code (RayCaster.h) over every pixel. The CUDA
 * implementation is cuda/CudaBackend.h; HostBackend keeps the same memory in host arrays and
 * casts on the CPU threads, so that everything around the device (DevicePool.h: which bricks to
 * upload, staging, the order of copies, ancestors) runs and is tested on any machine.
 */
#pragma once

#include "../Parallel.h"
#include "Camera.h"
#include "CpuRays.h"
#include "RenderScene.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace svx
{

/// What casting a frame's rays cost on a device.
struct DeviceTimings
{
  double uploadMilliseconds = 0.0; ///< the frame's queued copies
  double kernelMilliseconds = 0.0;
  double downloadMilliseconds = 0.0;
};

class DeviceBackend
{
public:
  /// The frame's tables besides the pool (RenderScene's pointers).
  enum class Table : int
  {
    Leaves,
    Index,
    Transfer,
    Visible,
    GradientOpacity,
    RayLimits,
    Count
  };

  virtual ~DeviceBackend() = default;
  /// "cuda" or "host".
  virtual std::string name() const = 0;
  virtual std::string deviceName() const = 0;
  /// Device memory free now (what a default budget takes a share of).
  virtual size_t freeBytes() const = 0;
  /// Memory for `bytes` of slots; what an earlier pool held is gone.
  virtual void allocatePool(size_t bytes) = 0;
  /// Where rays read the pool.
  virtual const uint8_t* pool() const = 0;
  /// A host buffer of at least `bytes` to stage the frame's copies in (page-locked, for CUDA).
  /// The previous frame's copies are done with it.
  virtual uint8_t* staging(size_t bytes) = 0;
  /// Queues a copy of staging bytes into the pool (asynchronous on CUDA; done before the rays).
  virtual void copyToPool(size_t stagingOffset, size_t poolOffset, size_t bytes) = 0;
  /// Replaces a table with `bytes` bytes of `data`; returns where rays read it.
  virtual const void* setTable(Table table, const void* data, size_t bytes) = 0;
  /// Casts the rays of the image through `scene`, whose pointers are the device's, once the
  /// queued copies are done, sampled as `sampling` says (CpuRays.h, ImageLevels.h); `out` is
  /// host memory, cleared (touched: scene.leafCount entries). With no leaf in the scene nothing
  /// is cast and `out` stays cleared.
  virtual DeviceTimings castRays(
    const RenderScene& scene, const Camera& camera, const ImageSampling& sampling, const RayOutputs& out) = 0;
};

/// Host arrays for the device's memory; rays cast by the CPU loop. For tests of the host side
/// of the device pool, and a reference for the CUDA backend's images.
class HostBackend final : public DeviceBackend
{
public:
  explicit HostBackend(size_t memoryBytes = size_t(1) << 30, TaskOptions task = {});

  std::string name() const override { return "host"; }
  std::string deviceName() const override { return "host memory"; }
  size_t freeBytes() const override { return MemoryBytes - Pool.size(); }
  void allocatePool(size_t bytes) override;
  const uint8_t* pool() const override { return Pool.data(); }
  uint8_t* staging(size_t bytes) override;
  void copyToPool(size_t stagingOffset, size_t poolOffset, size_t bytes) override;
  const void* setTable(Table table, const void* data, size_t bytes) override;
  DeviceTimings castRays(
    const RenderScene& scene, const Camera& camera, const ImageSampling& sampling, const RayOutputs& out) override;

  /// The copies the last frame's rays waited for, in their order (for tests).
  struct Copy
  {
    size_t stagingOffset;
    size_t poolOffset;
    size_t bytes;
  };
  const std::vector<Copy>& copies() const { return Copies; }

private:
  size_t MemoryBytes;
  TaskOptions Task;
  std::vector<uint8_t> Pool;
  std::vector<uint8_t> Staging;
  std::vector<Copy> Pending;
  std::vector<Copy> Copies;
  std::vector<std::vector<uint8_t>> Tables{ static_cast<size_t>(Table::Count) };
};

} // namespace svx
