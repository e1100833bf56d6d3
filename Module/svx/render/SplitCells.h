/**
 * @file SplitCells.h
 * @brief One cell of a split level crossed by a ray, by the scene's reconstruction and shading
 * (RenderScene.h).
 *
 * Constant (the paper): a uniform cell holds its value throughout; a split cell orders its
 * two values by the sign of n . d and cuts the segment where the ray crosses the plane.
 * Smooth (intensities): values are sampled from the field of SplitField.h, blended between
 * neighbouring cells but never across a plane. In both, an intensity split cell may join its
 * two values by a ramp EdgeWidth input voxels wide (or half a cell, if wider) across its plane,
 * as a scan shows a sharp boundary. Labels are always constant and sharp.
 *
 * Shading: Paper, split cells with their plane and uniform cells unshaded; Planes, uniform
 * cells too with the plane of a boundary next to them that the fit kept; Gradient
 * (intensities), every sample with the gradient of the cells' mean values, its strength no less
 * than a split cell's jump (labels fall back to Planes).
 */
#pragma once

#include "../HostDevice.h"
#include "../SplitVoxel.h"
#include "Lighting.h"
#include "RaySegments.h"
#include "RenderScene.h"
#include "SplitField.h"

#include <glm/glm.hpp>

namespace svx
{
namespace raycast
{

SVX_HOSTDEV inline bool gradientShading(const RenderScene& scene)
{
  return scene.reconstruction.shading == SplitShading::Gradient && !scene.labels;
}

SVX_HOSTDEV inline bool smoothField(const RenderScene& scene)
{
  return scene.reconstruction.split == SplitReconstruction::Smooth && !scene.labels;
}

/// A split cell's jump between its two values as a gradient, in codes per input voxel: spread
/// over the edge ramp or over the cell, whichever is wider (a coarse cell cannot tell how sharp
/// the boundary it stands for is).
SVX_HOSTDEV inline float splitJump(const RenderScene& scene, const CellGridView& g, const SplitVoxel& v)
{
  return glm::abs(static_cast<float>(v.front) - static_cast<float>(v.back)) /
    glm::max(scene.reconstruction.edgeWidth, static_cast<float>(g.edge()));
}

/// The light of a sample whose gradient of the cells' means is `gradient` (codes per cell), of
/// a split cell whose jump is `jump` (else 0).
SVX_HOSTDEV inline Light gradientLight(const RenderScene& scene, const CellGridView& g, const glm::vec3& gradient,
  const glm::vec3& towardsEye, float jump)
{
  const float strength = glm::max(glm::length(gradient) / static_cast<float>(g.edge()), jump);
  return lightAt(gradient, strength, scene.inverseSpacing, towardsEye, scene.shading);
}

/// The gradient opacity's factor for a gradient of the cells' means of `gradient` (codes per
/// cell): its magnitude in codes per world unit.
SVX_HOSTDEV inline float gradientOpacityOf(const RenderScene& scene, const CellGridView& g, const glm::vec3& gradient)
{
  return scene.transfer.gradientFactor(glm::length(gradient * scene.inverseSpacing) / static_cast<float>(g.edge()));
}

/// The light of a cell shaded by a plane: a split cell's, or the plane a uniform cell kept (or
/// null), as the scene's shading says.
SVX_HOSTDEV inline Light planeLight(const RenderScene& scene, const glm::vec3& towardsEye, const Plane* plane, bool split)
{
  if (scene.shading.enabled && plane && (split || scene.reconstruction.shading != SplitShading::Paper))
  {
    return lightAt(plane->normal, BoundaryStrength, scene.inverseSpacing, towardsEye, scene.shading, false);
  }
  return {};
}

/// The light at q (cell units) of a cell of a split level with constant cells. `plane`: the
/// split cell's plane, or the plane a uniform cell kept, or null; `jump`: splitJump for a split
/// cell, else 0.
SVX_HOSTDEV inline Light splitLevelLight(const RenderScene& scene, const CellGridView& g, const Dims& cell,
  const glm::vec3& q, const glm::vec3& towardsEye, const Plane* plane, bool split, float jump)
{
  const bool byGradient = scene.shading.enabled && gradientShading(scene);
  const bool gradientOpacity = scene.transfer.gradientOpacity(); // never for labels (vtkSplitVoxelTransferFunction)
  const glm::vec3 gradient = byGradient || gradientOpacity ? meanGradient(g, cell, q) : glm::vec3(0.0f);
  Light light = !scene.shading.enabled ? Light{}
    : byGradient                        ? gradientLight(scene, g, gradient, towardsEye, jump)
                                        : planeLight(scene, towardsEye, plane, split);
  if (gradientOpacity)
  {
    light.opacity = gradientOpacityOf(scene, g, gradient);
  }
  return light;
}

/// A uniform cell crossed on [t0, t1], its value constant throughout (the paper's cells).
SVX_HOSTDEV inline void addUniformCell(const RenderScene& scene, const CellGridView& g, const Dims& cell,
  const SplitVoxel& v, const VoxelRay& r, float t0, float t1, Accumulator& acc)
{
  if (visibleCode(scene, v.front))
  {
    const glm::vec3 middle = (r.o + 0.5f * (t0 + t1) * r.d) / static_cast<float>(g.edge());
    const Plane kept = v.hasPlane() ? decodePlane(v.plane) : Plane{};
    const Light light =
      splitLevelLight(scene, g, cell, middle, r.towardsEye, v.hasPlane() ? &kept : nullptr, false, 0.0f);
    addLitCode(scene, v.front, light, t0, t1, acc);
  }
}

/// Where a split cell's ramp lies along [t0, t1]: the signed distance from the plane is s0
/// (input voxels) at t0 and changes by ds per unit t; the ramp is |distance| < half.
SVX_HOSTDEV inline void rampSpan(float s0, float ds, float half, float t0, float t1, float& r0, float& r1)
{
  if (ds != 0.0f)
  {
    const float ta = t0 + (-half - s0) / ds, tb = t0 + (half - s0) / ds;
    r0 = glm::clamp(glm::min(ta, tb), t0, t1);
    r1 = glm::clamp(glm::max(ta, tb), t0, t1);
  }
  else
  {
    r0 = glm::abs(s0) < half ? t0 : t1;
    r1 = t1;
  }
}

/// The share of the front value at signed distance d from the plane: a step, or a ramp of the
/// given width.
SVX_HOSTDEV inline float frontShare(float width, float d)
{
  return width > 0.0f ? glm::clamp(d / width + 0.5f, 0.0f, 1.0f) : (d > 0.0f ? 1.0f : 0.0f);
}

/// The edge ramp's width at a level, in input voxels: the scene's, or half a cell where that is
/// wider (a coarse cell's plane stands for a boundary somewhere within a fraction of the cell;
/// measured on the micro-CT and the angiography at level 4, +0.7 and +0.8 dB).
SVX_HOSTDEV inline float edgeWidthAt(const RenderScene& scene, const CellGridView& g)
{
  return scene.reconstruction.edgeWidth > 0.0f
    ? glm::max(scene.reconstruction.edgeWidth, 0.5f * static_cast<float>(g.edge()))
    : 0.0f;
}

/// A split intensity cell crossed on [t0, t1], sampled: the parts beside the ramp as the cell's
/// level is, the ramp as level 0 is. sidesAt(q) gives the values of both sides at q (cell
/// units; x the back's, y the front's), gradientAt(q) the gradient of the means there (gradient
/// shading); across the ramp, a few voxels long, both sides are taken at its ends and
/// interpolated, and its light at its middle.
template<class SidesAt, class GradientAt>
SVX_HOSTDEV inline void addSampledSplitCell(const RenderScene& scene, const CellGridView& g, const SplitVoxel& v,
  const Plane& plane, const VoxelRay& r, float s0, float ds, float t0, float t1, Accumulator& acc, SidesAt&& sidesAt,
  GradientAt&& gradientAt)
{
  const float edge = static_cast<float>(g.edge());
  const float jump = splitJump(scene, g, v);
  const auto at = [&](float t) { return (r.o + t * r.d) / edge; };
  const bool gradient = scene.shading.enabled && gradientShading(scene);
  const auto lightAtT = [&](float t)
  { return gradient ? gradientLight(scene, g, gradientAt(at(t)), r.towardsEye, jump) : Light{}; };
  const Light byPlane = gradientShading(scene) ? Light{} : planeLight(scene, r.towardsEye, &plane, true);
  // A segment of a value, lit by light() only when the transfer function shows it.
  const auto add = [&](float value, float a, float b, auto&& light)
  {
    const uint16_t code = roundedCode(value);
    if (takenByBlend(scene, code, a, b, acc, light))
    {
      return;
    }
    const glm::vec4 entry = scene.transfer.lookup(code);
    if (entry.a > 0.0f)
    {
      addLitEntry(scene, entry, code, light(), a, b, acc);
    }
  };
  const auto outside = [&](float a, float b, float t)
  {
    const glm::vec2 sides = sidesAt(at(t));
    add(s0 + ds * (t - t0) > 0.0f ? sides.y : sides.x, a, b,
      [&] { return gradientShading(scene) ? lightAtT(t) : byPlane; });
  };
  float r0, r1;
  const float width = edgeWidthAt(scene, g);
  rampSpan(s0, ds, 0.5f * width, t0, t1, r0, r1);
  sampleSpan(scene, acc, t0, r0, t1 - t0, outside);
  if (r1 > r0 && !acc.saturated(scene.earlyTermination))
  {
    const glm::vec2 first = sidesAt(at(r0));
    const glm::vec2 last = sidesAt(at(r1));
    bool lit = false;
    Light rampLight = byPlane;
    const auto ramp = [&]
    {
      if (!lit && gradientShading(scene))
      {
        rampLight = lightAtT(0.5f * (r0 + r1));
      }
      lit = true;
      return rampLight;
    };
    sampleSpan(scene, acc, r0, r1, scene.minSpacing,
      [&](float a, float b, float t)
      {
        const glm::vec2 sides = glm::mix(first, last, (t - r0) / (r1 - r0));
        add(sides.x + frontShare(width, s0 + ds * (t - t0)) * (sides.y - sides.x), a, b, ramp);
      });
  }
  sampleSpan(scene, acc, r1, t1, t1 - t0, outside);
}

/// A split label cell (or a sharp, constant intensity one) crossed on [t0, t1]: the first
/// value up to the plane, the second after it. a: the signed distance (cell units) at t0,
/// changing by b per unit t.
SVX_HOSTDEV inline void addSharpSplitCell(const RenderScene& scene, const SplitVoxel& v, const Light& light, float a,
  float b, float t0, float t1, Accumulator& acc)
{
  if (b == 0.0f)
  {
    // Parallel to the plane: one side all along.
    addLitCode(scene, a > 0.0f ? v.front : v.back, light, t0, t1, acc);
    return;
  }
  const bool frontFirst = b < 0.0f;
  const uint16_t first = frontFirst ? v.front : v.back;
  const uint16_t second = frontFirst ? v.back : v.front;
  const float tPlane = t0 - a / b;
  if (tPlane <= t0)
  {
    addLitCode(scene, second, light, t0, t1, acc);
  }
  else if (tPlane >= t1)
  {
    addLitCode(scene, first, light, t0, t1, acc);
  }
  else
  {
    addLitCode(scene, first, light, t0, tPlane, acc);
    if (!acc.saturated(scene.earlyTermination))
    {
      addLitCode(scene, second, light, tPlane, t1, acc);
    }
  }
}

/// One cell of a split level crossed on [t0, t1].
SVX_HOSTDEV inline void addSplitLevelCell(const RenderScene& scene, const CellGridView& g, const Dims& cell,
  const VoxelRay& r, float t0, float t1, Accumulator& acc)
{
  const SplitVoxel& v = g.split[g.index(cell)];
  if (!v.isSplit())
  {
    addUniformCell(scene, g, cell, v, r, t0, t1, acc);
    return;
  }
  const Plane plane = decodePlane(v.plane);
  const float edge = static_cast<float>(g.edge());
  // Signed distance from the plane along the ray, in cell units: a at t0, changing by b per unit t.
  const float a = planeDistance(plane, (r.o + t0 * r.d) / edge - glm::vec3(cell));
  const float b = glm::dot(plane.normal, r.d) / edge;
  if (!visibleCode(scene, v.front) && !visibleCode(scene, v.back))
  {
    return;
  }
  if (!scene.labels && scene.reconstruction.edgeWidth > 0.0f)
  {
    const float f = static_cast<float>(v.front), k = static_cast<float>(v.back);
    addSampledSplitCell(
      scene, g, v, plane, r, a * edge, b * edge, t0, t1, acc, [&](const glm::vec3&) { return glm::vec2(k, f); },
      [&](const glm::vec3& q) { return meanGradient(g, cell, q); });
    return;
  }
  const glm::vec3 middle = (r.o + 0.5f * (t0 + t1) * r.d) / edge;
  addSharpSplitCell(scene, v,
    splitLevelLight(scene, g, cell, middle, r.towardsEye, &plane, true, splitJump(scene, g, v)), a, b, t0, t1, acc);
}

} // namespace raycast
} // namespace svx
