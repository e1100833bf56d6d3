/**
 * @file SplitVoxel.h
 * @brief The split-voxel primitive: two value codes and a plane, and its sharp lookup.
 *
 * In memory a split voxel is 8 bytes (plane word + two 16-bit value codes). On disk and in the
 * byte counts it takes 4 + 2 * valueBytes bytes: 6 for data whose codes fit one byte (8-bit
 * intensities, label volumes of up to 256 labels), 8 otherwise (see ValueCodec.h).
 * A uniform voxel has front == back and a zero plane word.
 */
#pragma once

#include "HostDevice.h"
#include "PlaneCode.h"

#include <glm/glm.hpp>

#include <cstdint>

namespace svx
{

struct SplitVoxel
{
  uint32_t plane = 0;
  uint16_t front = 0; ///< value code where n . (x - c) + d > 0
  uint16_t back = 0;  ///< value code elsewhere

  SVX_HOSTDEV bool isSplit() const { return front != back; }
};

SVX_HOSTDEV inline SplitVoxel makeUniformVoxel(uint16_t code)
{
  SplitVoxel v;
  v.front = code;
  v.back = code;
  return v;
}

/// Signed distance of a local point (block = [0,1]^3) from a decoded plane.
SVX_HOSTDEV inline float planeDistance(const Plane& plane, const glm::vec3& local)
{
  return glm::dot(plane.normal, local - glm::vec3(0.5f)) + plane.offset;
}

/// The sharp value code at a local point of the block.
SVX_HOSTDEV inline uint16_t sampleSplitVoxel(const SplitVoxel& voxel, const glm::vec3& local)
{
  if (!voxel.isSplit())
  {
    return voxel.front;
  }
  return planeDistance(decodePlane(voxel.plane), local) > 0.0f ? voxel.front : voxel.back;
}

/// A split voxel from a fitted plane; a plane that misses the block gives a uniform voxel
/// holding the value of the side the block lies on.
SVX_HOSTDEV inline SplitVoxel makeSplitVoxel(const Plane& plane, uint16_t front, uint16_t back)
{
  if (front == back || glm::abs(plane.offset) >= cubeSupport(plane.normal))
  {
    return makeUniformVoxel(plane.offset > 0.0f ? front : back);
  }
  SplitVoxel v;
  v.plane = encodePlane(plane);
  v.front = front;
  v.back = back;
  // Quantisation can push a plane that barely touched the block out of it.
  const Plane q = decodePlane(v.plane);
  if (glm::abs(q.offset) >= cubeSupport(q.normal))
  {
    return makeUniformVoxel(q.offset > 0.0f ? front : back);
  }
  return v;
}

} // namespace svx
