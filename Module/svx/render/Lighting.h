/**
 * @file Lighting.h
 * @brief Blinn-Phong under a headlight (light and eye along the ray) or directional lights (the
 * renderer's, as VTK's mappers take them: a direction and a half vector each), weighted by how strong
 * the gradient is: a sample whose field barely changes (a homogeneous interior, noise) keeps
 * its colour unshaded, one on a surface is fully shaded. Shared by every reconstruction.
 */
#pragma once

#include "../HostDevice.h"
#include "RenderScene.h"

#include <glm/glm.hpp>

namespace svx
{
namespace raycast
{

/// cosine^power: integer powers (VTK's default is 10) by squaring, others through pow.
SVX_HOSTDEV inline float specularTerm(float cosine, float power)
{
  const int n = static_cast<int>(power);
  if (static_cast<float>(n) == power && n >= 0 && n <= 1024)
  {
    float result = 1.0f;
    float base = cosine;
    for (int e = n; e != 0; e >>= 1)
    {
      if (e & 1)
      {
        result *= base;
      }
      base *= base;
    }
    return result;
  }
  return glm::pow(cosine, power);
}

/// What the light makes of a colour: colour * diffuse + specular. The default leaves the
/// colour unshaded, as VTK shows a volume with shading off.
struct Light
{
  float diffuse = 1.0f;
  float specular = 0.0f;
  float opacity = 1.0f; ///< the gradient opacity's factor of the opacity (scaledExtinction)

  SVX_HOSTDEV glm::vec3 on(const glm::vec3& rgb) const { return rgb * diffuse + glm::vec3(specular); }
};

/// The weight of shading for a gradient of `strength` codes per input voxel.
SVX_HOSTDEV inline float shadingWeight(float strength, const Shading& s)
{
  return s.fullShadingGradient > 0.0f ? glm::min(strength / s.fullShadingGradient, 1.0f) : 1.0f;
}

/// The light at a point whose field has `voxelNormal` (a gradient or a plane normal in voxel
/// space, any length; zero: no direction) and a gradient of `strength` codes per input voxel;
/// inverseSpacing is 1 / the volume's spacing. A gradient (`oriented`) lights the side it
/// points away from, as VTK's mappers light a volume: the surface's normal is the negative
/// gradient, and a light behind it leaves it dark; a plane's normal has no such side, and is
/// lit from either. A headlight lights either side.
SVX_HOSTDEV inline Light lightAt(const glm::vec3& voxelNormal, float strength, const glm::vec3& inverseSpacing,
  const glm::vec3& towardsEye, const Shading& s, bool oriented = true)
{
  // A voxel-space normal is covariant: to world space it divides by the spacing.
  const glm::vec3 normal = voxelNormal * inverseSpacing;
  const float length2 = glm::dot(normal, normal);
  if (!s.enabled || !(length2 > 0.0f))
  {
    return {};
  }
  const float w = shadingWeight(strength, s);
  // Two-sided: a split voxel's normal points to its front value, not necessarily outwards.
  if (s.lightCount < 0)
  {
    const float cosine = glm::abs(glm::dot(normal, towardsEye)) / glm::sqrt(length2);
    return { 1.0f - w + w * (s.ambient + s.diffuse * cosine), w * s.specular * specularTerm(cosine, s.specularPower) };
  }
  const float inverseLength = 1.0f / glm::sqrt(length2);
  float diffuse = 0.0f, specular = 0.0f;
  for (int i = 0; i < s.lightCount; ++i)
  {
    const DirectionalLight& l = s.lights[i];
    const float facing = glm::dot(normal, l.alongRay ? towardsEye : l.towardsLight) * inverseLength;
    const float cosine = l.alongRay || !oriented ? glm::abs(facing) : glm::max(-facing, 0.0f);
    diffuse += l.intensity * cosine;
    const float halfway = glm::dot(normal, l.halfway) * inverseLength;
    specular += cosine > 0.0f
      ? l.intensity *
        specularTerm(l.alongRay ? cosine : (oriented ? glm::max(-halfway, 0.0f) : glm::abs(halfway)), s.specularPower)
      : 0.0f;
  }
  return { 1.0f - w + w * (s.ambient + s.diffuse * diffuse), w * s.specular * specular };
}

} // namespace raycast
} // namespace svx
