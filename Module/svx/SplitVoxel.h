/**
 * @file SplitVoxel.h
 * @brief The split-voxel primitive: two value codes and a plane, and its sharp lookup.
 *
 * In memory a split voxel is 8 bytes (plane word + two 16-bit value codes). On disk and in the
 * byte counts it takes 4 + 2 * valueBytes bytes: 6 for data whose codes fit one byte (8-bit
 * intensities, label volumes of up to 256 labels), 8 otherwise (see ValueCodec.h).
 * A uniform voxel has front == back. Its plane word is zero, or, where the fitting window saw a
 * boundary that misses the block (one lying on a block face, say), that boundary's plane: the
 * value is the same everywhere in the block, and the plane gives the renderer its normal.
 */
#pragma once

#include "HostDevice.h"
#include "encoding/PlaneCode.h"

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
  /// A split voxel's plane, or a uniform voxel's nearby boundary.
  SVX_HOSTDEV bool hasPlane() const { return plane != 0u; }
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

/// A uniform voxel that keeps the plane of a boundary just outside it, for shading.
SVX_HOSTDEV inline SplitVoxel makeUniformVoxel(uint16_t code, const Plane& nearby)
{
  SplitVoxel v = makeUniformVoxel(code);
  // Word 0 means "no plane"; it encodes an offset at the end of the range, so the next one up
  // stands for it with the same normal.
  const uint32_t word = encodePlane(nearby);
  v.plane = word != 0u ? word : 1u;
  return v;
}

/// A split voxel from a fitted plane; a plane that misses the block gives a uniform voxel
/// holding the value of the side the block lies on, which keeps the plane for shading.
SVX_HOSTDEV inline SplitVoxel makeSplitVoxel(const Plane& plane, uint16_t front, uint16_t back)
{
  if (front == back || glm::abs(plane.offset) >= cubeSupport(plane.normal))
  {
    return makeUniformVoxel(plane.offset > 0.0f ? front : back, plane);
  }
  SplitVoxel v;
  v.plane = encodePlane(plane);
  v.front = front;
  v.back = back;
  // Quantisation can push a plane that barely touched the block out of it.
  const Plane q = decodePlane(v.plane);
  if (glm::abs(q.offset) >= cubeSupport(q.normal))
  {
    return makeUniformVoxel(q.offset > 0.0f ? front : back, plane);
  }
  return v;
}

} // namespace svx
