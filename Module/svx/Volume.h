/**
 * @file Volume.h
 * @brief Plain views of regular grids (x fastest), shared by the CPU and CUDA code.
 */
#pragma once

#include "HostDevice.h"

#include <glm/glm.hpp>

#include <cstddef>

namespace svx
{

using Dims = glm::ivec3;

SVX_HOSTDEV inline size_t voxelCount(const Dims& d)
{
  return static_cast<size_t>(d.x) * static_cast<size_t>(d.y) * static_cast<size_t>(d.z);
}

SVX_HOSTDEV inline size_t linearIndex(const Dims& d, int x, int y, int z)
{
  return (static_cast<size_t>(z) * static_cast<size_t>(d.y) + static_cast<size_t>(y)) * static_cast<size_t>(d.x) +
    static_cast<size_t>(x);
}

/// Number of blocks of edge n needed to cover d (the last one may stick out).
SVX_HOSTDEV inline Dims blockGridDims(const Dims& d, int n)
{
  return Dims((d.x + n - 1) / n, (d.y + n - 1) / n, (d.z + n - 1) / n);
}

template<class T>
struct VolumeView
{
  const T* data = nullptr;
  Dims dims{ 0 };

  SVX_HOSTDEV const T& at(int x, int y, int z) const { return data[linearIndex(dims, x, y, z)]; }
};

/// The cells z in [zBegin, zEnd) of a grid of `dims`, stored contiguously (x fastest): what a
/// streamed build holds of a volume at a time.
template<class T>
struct SlabView
{
  const T* data = nullptr;
  Dims dims{ 0 };
  int zBegin = 0;
  int zEnd = 0;

  SlabView() = default;
  SlabView(const T* d, const Dims& full, int z0, int z1)
    : data(d)
    , dims(full)
    , zBegin(z0)
    , zEnd(z1)
  {
  }
  /// The whole grid of a volume view.
  SlabView(const VolumeView<T>& v)
    : SlabView(v.data, v.dims, 0, v.dims.z)
  {
  }

  const T& at(int x, int y, int z) const
  {
    return data[linearIndex(Dims(dims.x, dims.y, zEnd - zBegin), x, y, z - zBegin)];
  }
};

} // namespace svx
