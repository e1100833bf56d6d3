/**
 * @file ValueSampling.h
 * @brief Reconstruction from a pyramid level (one code per cell), shared by the CPU and CUDA
 * code: nearest (the cell's code) and trilinear (between cell centres).
 */
#pragma once

#include "../HostDevice.h"
#include "../Volume.h"

#include <glm/glm.hpp>

#include <cstdint>

namespace svx
{

/// A level's codes, dense, or the part of it a slot of the brick pool stores (origin, stored).
struct ValueLevelView
{
  const uint16_t* codes = nullptr;
  Dims dims{ 0 }; ///< the level's cells per axis
  int edge = 1;   ///< input voxels per cell edge
  Dims origin{ 0 }; ///< the level cell of codes[0]
  Dims stored{ 0 }; ///< cells per axis held in codes (dims for a whole level)

  SVX_HOSTDEV uint16_t at(const Dims& c) const
  {
    const Dims s = glm::clamp(c - origin, Dims(0), stored - 1);
    return codes[linearIndex(stored, s.x, s.y, s.z)];
  }

  /// The code of the cell holding a point given in input-voxel units.
  SVX_HOSTDEV uint16_t sampleNearest(const glm::vec3& point) const
  {
    return at(glm::clamp(Dims(glm::floor(point / static_cast<float>(edge))), Dims(0), dims - 1));
  }

  /// Trilinear interpolation between cell centres (clamped at the grid's faces), rounded.
  SVX_HOSTDEV uint16_t sampleLinear(const glm::vec3& point) const
  {
    return static_cast<uint16_t>(sampleLinearValue(point) + 0.5f);
  }

  /// The interpolated value itself.
  SVX_HOSTDEV float sampleLinearValue(const glm::vec3& point) const
  {
    const glm::vec3 q = point / static_cast<float>(edge) - 0.5f;
    const glm::vec3 base = glm::floor(q);
    const glm::vec3 t = q - base;
    const Dims c0 = Dims(base);
    float value = 0.0f;
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i)
        {
          const Dims c = glm::clamp(c0 + Dims(i, j, k), Dims(0), dims - 1);
          const float w = (i ? t.x : 1.0f - t.x) * (j ? t.y : 1.0f - t.y) * (k ? t.z : 1.0f - t.z);
          value += w * static_cast<float>(at(c));
        }
    return value;
  }
};

} // namespace svx
