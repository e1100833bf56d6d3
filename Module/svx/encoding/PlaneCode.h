/**
 * @file PlaneCode.h
 * @brief The 32-bit encoding of a split voxel's plane.
 *
 * A plane is stored in the block's local frame, where the block is the unit cube [0,1]^3 and
 * the plane is n . (x - c) + d = 0 with c the block centre and n a unit normal pointing
 * towards the front value. The word holds the normal in octahedral form (11 + 11 bits) and the
 * offset d (10 bits, over [-sqrt(3)/2, sqrt(3)/2], the range of planes that can cross the
 * block). Testing/Core/TestPlaneCode measures the worst errors over 10^5 random planes.
 */
#pragma once

#include "../HostDevice.h"

#include <glm/glm.hpp>

#include <cstdint>

namespace svx
{

/// A plane in a block's local frame: n . (x - 0.5) + d = 0, n of unit length.
struct Plane
{
  glm::vec3 normal{ 0.0f, 0.0f, 1.0f };
  float offset = 0.0f;
};

namespace plane_code
{
constexpr int NormalBits = 11;
constexpr int OffsetBits = 10;
constexpr uint32_t NormalMax = (1u << NormalBits) - 1u;
constexpr uint32_t OffsetMax = (1u << OffsetBits) - 1u;
/// Largest |d| of a plane that still touches the unit cube: half its diagonal.
constexpr float OffsetRange = 0.8660254037844386f;

SVX_HOSTDEV inline float signNotZero(float v)
{
  return v >= 0.0f ? 1.0f : -1.0f;
}

SVX_HOSTDEV inline uint32_t quantize(float v01, uint32_t maxCode)
{
  float q = v01 * static_cast<float>(maxCode) + 0.5f;
  q = q < 0.0f ? 0.0f : (q > static_cast<float>(maxCode) ? static_cast<float>(maxCode) : q);
  return static_cast<uint32_t>(q);
}
} // namespace plane_code

/// Packs a plane into 32 bits. The normal need not be normalised.
SVX_HOSTDEV inline uint32_t encodePlane(const Plane& plane)
{
  using namespace plane_code;
  const glm::vec3 n = plane.normal;
  const float l1 = glm::abs(n.x) + glm::abs(n.y) + glm::abs(n.z);
  float u = n.x / l1;
  float v = n.y / l1;
  if (n.z < 0.0f)
  {
    const float fu = (1.0f - glm::abs(v)) * signNotZero(u);
    const float fv = (1.0f - glm::abs(u)) * signNotZero(v);
    u = fu;
    v = fv;
  }
  const uint32_t cu = quantize(u * 0.5f + 0.5f, NormalMax);
  const uint32_t cv = quantize(v * 0.5f + 0.5f, NormalMax);
  const uint32_t cd = quantize(plane.offset / (2.0f * OffsetRange) + 0.5f, OffsetMax);
  return (cu << (NormalBits + OffsetBits)) | (cv << OffsetBits) | cd;
}

/// Unpacks a plane written by encodePlane; the normal comes back normalised.
SVX_HOSTDEV inline Plane decodePlane(uint32_t word)
{
  using namespace plane_code;
  const uint32_t cu = (word >> (NormalBits + OffsetBits)) & NormalMax;
  const uint32_t cv = (word >> OffsetBits) & NormalMax;
  const uint32_t cd = word & OffsetMax;
  float u = static_cast<float>(cu) / static_cast<float>(NormalMax) * 2.0f - 1.0f;
  float v = static_cast<float>(cv) / static_cast<float>(NormalMax) * 2.0f - 1.0f;
  const float z = 1.0f - glm::abs(u) - glm::abs(v);
  if (z < 0.0f)
  {
    const float fu = (1.0f - glm::abs(v)) * signNotZero(u);
    const float fv = (1.0f - glm::abs(u)) * signNotZero(v);
    u = fu;
    v = fv;
  }
  Plane plane;
  plane.normal = glm::normalize(glm::vec3(u, v, z));
  plane.offset = (static_cast<float>(cd) / static_cast<float>(OffsetMax) - 0.5f) * 2.0f * OffsetRange;
  return plane;
}

/// Half the extent of the unit cube along n: the plane crosses the cube iff |d| < this.
SVX_HOSTDEV inline float cubeSupport(const glm::vec3& n)
{
  return 0.5f * (glm::abs(n.x) + glm::abs(n.y) + glm::abs(n.z));
}

} // namespace svx
