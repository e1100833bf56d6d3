/**
 * @file RayCaster.h
 * @brief The per-ray code (DESIGN section 2): front to back over the cut's leaves, a 3-D DDA
 * over the cells of each, emission-absorption with alpha = 1 - exp(-tau dt). A uniform cell
 * adds its colour unshaded, or shaded with the plane of a boundary next to it when the fitting
 * kept one (SplitVoxel.h); a split cell orders its two
 * values by the sign of n . d, splits the segment at the plane, and shades both parts with the
 * plane's normal. Nearest and linear cells shade with the gradient of their level's values.
 * Flat regions of the pyramids add their colour unshaded.
 */
#pragma once

#include "../HostDevice.h"
#include "../ValueSampling.h"
#include "Camera.h"
#include "RenderScene.h"

#include <glm/glm.hpp>

namespace svx
{

struct RayResult
{
  glm::vec3 color{ 0.0f }; ///< premultiplied by alpha
  float alpha = 0.0f;
  float hitT = -1.0f;   ///< world distance where alpha reached the hit opacity, or -1
  uint16_t hitCode = 0; ///< the value code being crossed there
};

namespace raycast
{

constexpr float Infinity = 3.0e38f;

/// A ray in voxel space, p(t) = o + t d (t stays the world distance), with what the
/// traversal needs of it computed once.
struct VoxelRay
{
  glm::vec3 o;
  glm::vec3 d;
  glm::vec3 inv;        ///< 1 / d per axis; unused where d is 0
  float nudge;          ///< a step in t of 1e-4 voxel, to land inside the next cell
  glm::vec3 towardsEye; ///< the world direction back to the eye

  SVX_HOSTDEV VoxelRay(const glm::vec3& origin, const glm::vec3& direction, const glm::vec3& eye)
    : o(origin)
    , d(direction)
    , nudge(1e-4f / glm::max(glm::length(direction), 1e-12f))
    , towardsEye(eye)
  {
    for (int a = 0; a < 3; ++a)
    {
      inv[a] = d[a] != 0.0f ? 1.0f / d[a] : 0.0f;
    }
  }
};

/// Entry and exit of the ray through the box [lo, hi]; empty when t0 >= t1.
SVX_HOSTDEV inline void boxSpan(const VoxelRay& r, const glm::vec3& lo, const glm::vec3& hi, float& t0, float& t1)
{
  t0 = -Infinity;
  t1 = Infinity;
  for (int a = 0; a < 3; ++a)
  {
    if (r.d[a] == 0.0f)
    {
      if (r.o[a] < lo[a] || r.o[a] > hi[a])
      {
        t0 = Infinity;
        t1 = -Infinity;
        return;
      }
      continue;
    }
    float n = (lo[a] - r.o[a]) * r.inv[a];
    float f = (hi[a] - r.o[a]) * r.inv[a];
    if (n > f)
    {
      const float s = n;
      n = f;
      f = s;
    }
    t0 = glm::max(t0, n);
    t1 = glm::min(t1, f);
  }
}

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

/// What Blinn-Phong under a headlight (light and eye along -d) makes of a colour at a normal:
/// colour * diffuse + specular. A zero normal (a uniform cell, a flat region of a pyramid)
/// leaves the colour unshaded, as VTK shows a volume with shading off.
struct Light
{
  float diffuse = 1.0f;
  float specular = 0.0f;

  SVX_HOSTDEV glm::vec3 on(const glm::vec3& rgb) const { return rgb * diffuse + glm::vec3(specular); }
};

SVX_HOSTDEV inline Light lightAt(const glm::vec3& normal, const glm::vec3& towardsEye, const Shading& s)
{
  const float length = glm::length(normal);
  if (!s.enabled || !(length > 0.0f))
  {
    return {};
  }
  // Two-sided: a split voxel's normal points to its front value, not necessarily outwards.
  const float cosine = glm::abs(glm::dot(normal / length, towardsEye));
  return { s.ambient + s.diffuse * cosine, s.specular * specularTerm(cosine, s.specularPower) };
}

SVX_HOSTDEV inline glm::vec3 shade(
  const glm::vec3& rgb, const glm::vec3& normal, const glm::vec3& towardsEye, const Shading& s)
{
  return lightAt(normal, towardsEye, s).on(rgb);
}

/// What a ray gathers, front to back.
struct Accumulator
{
  RayResult result;

  SVX_HOSTDEV bool saturated(float limit) const { return result.alpha >= limit; }

  /// A segment [t0, t1] of constant extinction and colour.
  SVX_HOSTDEV void add(const glm::vec3& rgb, float tau, float t0, float t1, uint16_t code, float hitOpacity)
  {
    const float dt = t1 - t0;
    if (!(dt > 0.0f) || !(tau > 0.0f))
    {
      return;
    }
    const float transmitted = 1.0f - result.alpha;
    const float a = 1.0f - glm::exp(-tau * dt);
    if (result.hitT < 0.0f && result.alpha + transmitted * a >= hitOpacity)
    {
      // Where in the segment 1 - (1 - A) exp(-tau s) reaches the hit opacity.
      const float s = -glm::log((1.0f - hitOpacity) / transmitted) / tau;
      result.hitT = t0 + glm::clamp(s, 0.0f, dt);
      result.hitCode = code;
    }
    result.color += transmitted * a * rgb;
    result.alpha += transmitted * a;
  }
};

/// The world normal of a plane given in a cell's frame (cells are cubes in voxel space).
SVX_HOSTDEV inline glm::vec3 worldNormal(const glm::vec3& voxelNormal, const glm::vec3& spacing)
{
  return voxelNormal / spacing;
}

SVX_HOSTDEV inline void addCode(const RenderScene& scene, uint16_t code, const glm::vec3& normal,
  const glm::vec3& towardsEye, float t0, float t1, Accumulator& acc)
{
  const glm::vec4 entry = scene.transfer.lookup(code);
  if (entry.a > 0.0f)
  {
    acc.add(shade(glm::vec3(entry), normal, towardsEye, scene.shading), entry.a, t0, t1, code, scene.hitOpacity);
  }
}

/// addCode with the light already worked out (both parts of a split cell share it).
SVX_HOSTDEV inline void addLitCode(
  const RenderScene& scene, uint16_t code, const Light& light, float t0, float t1, Accumulator& acc)
{
  const glm::vec4 entry = scene.transfer.lookup(code);
  if (entry.a > 0.0f)
  {
    acc.add(light.on(glm::vec3(entry)), entry.a, t0, t1, code, scene.hitOpacity);
  }
}

/// One split cell crossed on [t0, t1].
SVX_HOSTDEV inline void addSplitCell(const RenderScene& scene, const SplitVoxel& v, const glm::vec3& cellLo, float edge,
  const VoxelRay& r, float t0, float t1, Accumulator& acc)
{
  const glm::vec3& towardsEye = r.towardsEye;
  if (scene.transfer.lookup(v.front).a <= 0.0f && scene.transfer.lookup(v.back).a <= 0.0f)
  {
    return;
  }
  if (!v.isSplit())
  {
    // A uniform cell next to a boundary shades with that boundary's plane.
    const glm::vec3 normal = v.hasPlane() ? worldNormal(decodePlane(v.plane).normal, scene.spacing) : glm::vec3(0.0f);
    addCode(scene, v.front, normal, towardsEye, t0, t1, acc);
    return;
  }
  const Plane plane = decodePlane(v.plane);
  const Light light = lightAt(worldNormal(plane.normal, scene.spacing), towardsEye, scene.shading);
  // Signed distance along the ray: a at t0, changing by b per unit t.
  const float a = planeDistance(plane, (r.o + t0 * r.d - cellLo) / edge);
  const float b = glm::dot(plane.normal, r.d) / edge;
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

/// Central differences of a value grid at a cell (clamped at its faces), in world units.
SVX_HOSTDEV inline glm::vec3 cellGradient(const CellGridView& g, const Dims& c, const glm::vec3& spacing)
{
  glm::vec3 gradient;
  for (int a = 0; a < 3; ++a)
  {
    Dims lo = c;
    Dims hi = c;
    lo[a] = glm::max(c[a] - 1, 0);
    hi[a] = glm::min(c[a] + 1, g.dims[a] - 1);
    const float span = static_cast<float>(hi[a] - lo[a]) * static_cast<float>(g.edge()) * spacing[a];
    gradient[a] = span > 0.0f
      ? (static_cast<float>(g.values[g.index(hi)]) - static_cast<float>(g.values[g.index(lo)])) / span
      : 0.0f;
  }
  return gradient;
}

/// Linear mode: samples half a cell apart over [t0, t1], values and gradients interpolated.
SVX_HOSTDEV inline void addLinearSpan(
  const RenderScene& scene, const CellGridView& g, const VoxelRay& r, float t0, float t1, Accumulator& acc)
{
  const ValueLevelView view{ g.values, g.dims, g.edge() };
  const float edge = static_cast<float>(g.edge());
  const glm::vec3 step = 0.5f * edge * scene.spacing;
  const float h = 0.5f * edge * glm::min(scene.spacing.x, glm::min(scene.spacing.y, scene.spacing.z));
  for (float t = t0; t < t1 && !acc.saturated(scene.earlyTermination); t += h)
  {
    const float tEnd = glm::min(t + h, t1);
    const glm::vec3 p = r.o + 0.5f * (t + tEnd) * r.d;
    glm::vec3 gradient;
    for (int a = 0; a < 3; ++a)
    {
      glm::vec3 offset(0.0f);
      offset[a] = 0.5f * edge;
      gradient[a] = (view.sampleLinearValue(p + offset) - view.sampleLinearValue(p - offset)) / (2.0f * step[a]);
    }
    addCode(scene, view.sampleLinear(p), gradient, r.towardsEye, t, tEnd, acc);
  }
}

/// A 3-D DDA over the cells [lo, hi) of a grid of `edge`-voxel cells crossed on [t0, t1]:
/// visit(cell, tIn, tOut) for each, front to back, until it returns false.
template<class Visit>
SVX_HOSTDEV inline void walkCells(
  const VoxelRay& r, float edge, const Dims& lo, const Dims& hi, float t0, float t1, Visit&& visit)
{
  const glm::vec3 entry = r.o + (t0 + r.nudge * edge) * r.d;
  Dims cell = glm::clamp(Dims(glm::floor(entry / edge)), lo, hi - 1);
  Dims step;
  glm::vec3 tNext;
  glm::vec3 tDelta;
  for (int a = 0; a < 3; ++a)
  {
    step[a] = r.d[a] > 0.0f ? 1 : (r.d[a] < 0.0f ? -1 : 0);
    if (step[a] == 0)
    {
      tNext[a] = Infinity;
      tDelta[a] = Infinity;
      continue;
    }
    const float boundary = static_cast<float>(cell[a] + (step[a] > 0 ? 1 : 0)) * edge;
    tNext[a] = (boundary - r.o[a]) * r.inv[a];
    tDelta[a] = edge * glm::abs(r.inv[a]);
  }
  float t = t0;
  while (t < t1)
  {
    const int axis = tNext.x < tNext.y ? (tNext.x < tNext.z ? 0 : 2) : (tNext.y < tNext.z ? 1 : 2);
    const float tExit = glm::min(tNext[axis], t1);
    if (!visit(cell, t, tExit))
    {
      return;
    }
    t = tExit;
    cell[axis] += step[axis];
    tNext[axis] += tDelta[axis];
    if (cell[axis] < lo[axis] || cell[axis] >= hi[axis])
    {
      return;
    }
  }
}

/// The cells [lo, hi) of a grid crossed on [t0, t1].
SVX_HOSTDEV inline void traverseCells(const RenderScene& scene, const CellGridView& g, const Dims& lo, const Dims& hi,
  const VoxelRay& r, float t0, float t1, Accumulator& acc)
{
  if (scene.mode == RenderMode::Linear)
  {
    addLinearSpan(scene, g, r, t0, t1, acc);
    return;
  }
  const float edge = static_cast<float>(g.edge());
  walkCells(r, edge, lo, hi, t0, t1,
    [&](const Dims& cell, float tIn, float tOut)
    {
      if (scene.mode == RenderMode::Split)
      {
        addSplitCell(scene, g.split[g.index(cell)], glm::vec3(cell) * edge, edge, r, tIn, tOut, acc);
      }
      else
      {
        addCode(scene, g.values[g.index(cell)], cellGradient(g, cell, scene.spacing), r.towardsEye, tIn, tOut, acc);
      }
      return !acc.saturated(scene.earlyTermination);
    });
}

/// The cells of one leaf crossed on [t0, t1]: a DDA over its macro cells that skips the
/// invisible ones, and one over the cells of each visible one.
SVX_HOSTDEV inline void traverseLeaf(
  const RenderScene& scene, const Leaf& leaf, const VoxelRay& r, float t0, float t1, Accumulator& acc)
{
  const CellGridView& g = scene.grids[leaf.grid];
  if (!g.macroVisible)
  {
    traverseCells(scene, g, leaf.lo, leaf.hi, r, t0, t1, acc);
    return;
  }
  const Dims macroLo = leaf.lo / MacroCellEdge;
  const Dims macroHi = (leaf.hi + (MacroCellEdge - 1)) / MacroCellEdge;
  walkCells(r, static_cast<float>(g.edge() * MacroCellEdge), macroLo, macroHi, t0, t1,
    [&](const Dims& macro, float tIn, float tOut)
    {
      if (g.macroVisible[linearIndex(g.macroDims, macro.x, macro.y, macro.z)])
      {
        const Dims lo = glm::max(macro * MacroCellEdge, leaf.lo);
        const Dims hi = glm::min(macro * MacroCellEdge + MacroCellEdge, leaf.hi);
        traverseCells(scene, g, lo, hi, r, tIn, tOut, acc);
      }
      return !acc.saturated(scene.earlyTermination);
    });
}

} // namespace raycast

/// Casts one world ray, no further than tMax (opaque geometry in front, say). When `touched`
/// is given, touched[leaf] is set for every leaf the ray enters.
SVX_HOSTDEV inline RayResult castRay(
  const RenderScene& scene, const Ray& ray, float tMax = raycast::Infinity, uint8_t* touched = nullptr)
{
  using namespace raycast;
  Accumulator acc;
  // Voxel space: p_voxel = (p_world - origin) / spacing + 0.5; t stays the world distance.
  const VoxelRay r((ray.origin - scene.origin) / scene.spacing + 0.5f, ray.direction / scene.spacing, -ray.direction);
  float tEnter, tExit;
  boxSpan(r, glm::vec3(0.0f), glm::vec3(scene.volumeDims), tEnter, tExit);
  tEnter = glm::max(tEnter, 0.0f);
  tExit = glm::min(tExit, tMax);
  const float edge = static_cast<float>(scene.indexEdge);
  float t = tEnter;
  while (t < tExit && !acc.saturated(scene.earlyTermination))
  {
    const glm::vec3 p = r.o + (t + r.nudge) * r.d;
    const Dims cell = glm::clamp(Dims(glm::floor(p / edge)), Dims(0), scene.indexDims - 1);
    const int32_t id = scene.index[linearIndex(scene.indexDims, cell.x, cell.y, cell.z)];
    float b0, b1;
    if (id < 0)
    {
      // Nothing visible in this index cell: on to the next.
      const glm::vec3 lo = glm::vec3(cell) * edge;
      boxSpan(r, lo, lo + edge, b0, b1);
      t = glm::min(glm::max(b1, t + r.nudge), tExit);
      continue;
    }
    const Leaf& leaf = scene.leaves[id];
    const float leafEdge = static_cast<float>(scene.grids[leaf.grid].edge());
    boxSpan(r, glm::vec3(leaf.lo) * leafEdge, glm::vec3(leaf.hi) * leafEdge, b0, b1);
    const float tOut = glm::min(glm::max(b1, t + r.nudge), tExit);
    if (touched)
    {
      touched[id] = 1;
    }
    // Only the part of the leaf that holds something visible.
    float v0, v1;
    boxSpan(r, glm::vec3(leaf.visibleLo) * leafEdge, glm::vec3(leaf.visibleHi) * leafEdge, v0, v1);
    v0 = glm::max(v0, t);
    v1 = glm::min(v1, tOut);
    if (v0 < v1)
    {
      traverseLeaf(scene, leaf, r, v0, v1, acc);
    }
    t = tOut;
  }
  return acc.result;
}

} // namespace svx
