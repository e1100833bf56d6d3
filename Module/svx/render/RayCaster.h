/**
 * @file RayCaster.h
 * @brief The per-ray code (DESIGN section 2): front to back over the cut's leaves, a 3-D DDA
 * over the macro cells and then the cells of each, each cell added by its reconstruction:
 * split levels as SplitCells.h says (their smooth field sampled along the ray, SmoothSpan.h),
 * nearest cells constant, linear ones sampled between cell centres (so too the input level
 * beneath split levels); the pyramids shade with the gradient of their level's values
 * (Lighting.h).
 */
#pragma once

#include "../HostDevice.h"
#include "Camera.h"
#include "CellBlock.h"
#include "RaySegments.h"
#include "RenderScene.h"
#include "SmoothSpan.h"
#include "SplitCells.h"

#include <glm/glm.hpp>

namespace svx
{
namespace raycast
{

/// Central differences of a value grid at a cell (clamped at its faces), in codes per voxel.
SVX_HOSTDEV inline glm::vec3 cellGradient(const CellGridView& g, const Dims& c)
{
  glm::vec3 gradient;
  for (int a = 0; a < 3; ++a)
  {
    Dims lo = c;
    Dims hi = c;
    lo[a] = glm::max(c[a] - 1, 0);
    hi[a] = glm::min(c[a] + 1, g.dims[a] - 1);
    const float span = static_cast<float>(hi[a] - lo[a]) * static_cast<float>(g.edge());
    gradient[a] = span > 0.0f
      ? (static_cast<float>(g.values[g.index(hi)]) - static_cast<float>(g.values[g.index(lo)])) / span
      : 0.0f;
  }
  return gradient;
}

/// Linear mode: samples samplesPerCell to a cell over [t0, t1], at fixed places along the ray
/// (multiples of the step from t = 0, whatever leaf or macro cell the span belongs to), values
/// and gradients interpolated from the 27 cells around the cell of the sample (CellBlock.h),
/// read again only when the sample moves to another cell.
SVX_HOSTDEV inline void addLinearSpan(
  const RenderScene& scene, const CellGridView& g, const VoxelRay& r, float t0, float t1, Accumulator& acc)
{
  const float edge = static_cast<float>(g.edge());
  const float h = edge * scene.minSpacing / scene.reconstruction.samplesPerCell;
  Dims home(-1);
  float values[27];
  float t = t0;
  for (float k = glm::floor(t0 / h) + 1.0f; t < t1 && !acc.saturated(scene.earlyTermination); k += 1.0f)
  {
    const float tEnd = glm::min(glm::max(k * h, nudged(r, t)), t1);
    const glm::vec3 q = (r.o + 0.5f * (t + tEnd) * r.d) / edge;
    const Dims cell = glm::clamp(Dims(glm::floor(q)), Dims(0), g.dims - 1);
    if (cell != home)
    {
      CellBlock(g, cell).read(g.values, values);
      home = cell;
    }
    const BlockPoint p = blockPoint(q, cell);
    const glm::vec3 gradient = blockGradient(values, p) / edge;
    addCode(scene, static_cast<uint16_t>(blockValue(values, p) + 0.5f), gradient, glm::length(gradient), r.towardsEye,
      t, tEnd, acc);
    t = tEnd;
  }
}
/// A 3-D DDA over the cells [lo, hi) of a grid of `edge`-voxel cells crossed on [t0, t1]:
/// visit(cell, tIn, tOut) for each, front to back, until it returns false.
template<class Visit>
SVX_HOSTDEV inline void walkCells(
  const VoxelRay& r, float edge, const Dims& lo, const Dims& hi, float t0, float t1, Visit&& visit)
{
  const glm::vec3 entry = r.o + nudged(r, t0, edge) * r.d;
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
  // The input level beneath split levels: its voxels as the trilinear pyramid draws them
  // (labels: as the nearest pyramid does).
  const bool input = scene.mode == RenderMode::Split && g.split == nullptr;
  if (scene.mode == RenderMode::Linear || (input && !scene.labels))
  {
    addLinearSpan(scene, g, r, t0, t1, acc);
    return;
  }
  if (scene.mode == RenderMode::Split && !input && smoothField(scene))
  {
    addSmoothSpan(scene, g, lo, hi, r, t0, t1, acc);
    return;
  }
  const float edge = static_cast<float>(g.edge());
  walkCells(r, edge, lo, hi, t0, t1,
    [&](const Dims& cell, float tIn, float tOut)
    {
      if (scene.mode == RenderMode::Split && !input)
      {
        addSplitLevelCell(scene, g, cell, r, tIn, tOut, acc);
      }
      else
      {
        const glm::vec3 gradient = cellGradient(g, cell);
        addCode(scene, g.values[g.index(cell)], gradient, glm::length(gradient), r.towardsEye, tIn, tOut, acc);
      }
      return !acc.saturated(scene.earlyTermination);
    });
}

/// The cells of one leaf crossed on [t0, t1]: a DDA over its macro cells that skips the
/// invisible ones, and one over the cells of each visible one.
SVX_HOSTDEV inline void traverseLeaf(
  const RenderScene& scene, const Leaf& leaf, const VoxelRay& r, float t0, float t1, Accumulator& acc)
{
  const CellGridView g = leafCells(scene, leaf);
  const Dims macroLo = leaf.lo / MacroCellEdge;
  const Dims macroHi = (leaf.hi + (MacroCellEdge - 1)) / MacroCellEdge;
  walkCells(r, static_cast<float>(g.edge() * MacroCellEdge), macroLo, macroHi, t0, t1,
    [&](const Dims& macro, float tIn, float tOut)
    {
      if (g.macroCellVisible(macro))
      {
        const Dims lo = glm::max(macro * MacroCellEdge, leaf.lo);
        const Dims hi = glm::min(macro * MacroCellEdge + MacroCellEdge, leaf.hi);
        traverseCells(scene, g, lo, hi, r, tIn, tOut, acc);
      }
      return !acc.saturated(scene.earlyTermination);
    });
}

/// The leaves of the cut along [tEnter, tExit] of a ray, front to back.
SVX_HOSTDEV inline void marchLeaves(
  const RenderScene& scene, const VoxelRay& r, float tEnter, float tExit, uint8_t* touched, Accumulator& acc)
{
  const float edge = static_cast<float>(scene.indexEdge);
  float t = tEnter;
  while (t < tExit && !acc.saturated(scene.earlyTermination))
  {
    const glm::vec3 p = r.o + nudged(r, t) * r.d;
    const Dims cell = glm::clamp(Dims(glm::floor(p / edge)), Dims(0), scene.indexDims - 1);
    const int32_t id = scene.index[linearIndex(scene.indexDims, cell.x, cell.y, cell.z)];
    float b0, b1;
    if (id < 0)
    {
      // Nothing visible in this index cell: on to the next.
      const glm::vec3 lo = glm::vec3(cell) * edge;
      boxSpan(r, lo, lo + edge, b0, b1);
      t = glm::min(glm::max(b1, nudged(r, t)), tExit);
      continue;
    }
    const Leaf& leaf = scene.leaves[id];
    const float leafEdge = static_cast<float>(1 << leaf.level);
    boxSpan(r, glm::vec3(leaf.boxLo), glm::vec3(leaf.boxHi), b0, b1);
    const float tOut = glm::min(glm::max(b1, nudged(r, t)), tExit);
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
}

} // namespace raycast

/// Casts one world ray over its clipping range, no further than tMax (opaque geometry in front,
/// say). When `touched` is given, touched[leaf] is set for every leaf the ray enters.
SVX_HOSTDEV inline RayResult castRay(
  const RenderScene& scene, const Ray& ray, float tMax = raycast::Infinity, uint8_t* touched = nullptr)
{
  using namespace raycast;
  Accumulator acc;
  // Voxel space: p_voxel = (p_world - origin) / spacing + 0.5; t stays the world distance.
  const VoxelRay r((ray.origin - scene.origin) / scene.spacing + 0.5f, ray.direction / scene.spacing, -ray.direction);
  // The volume's box: its voxels whole, or VTK's bounds, from the first voxel's centre to the
  // last's (a single slice keeps its voxel's thickness, or nothing would show).
  const glm::vec3 dims(scene.volumeDims);
  const glm::vec3 inset = scene.centreBounds ? glm::vec3(glm::greaterThan(scene.volumeDims, Dims(1))) * 0.5f
                                             : glm::vec3(0.0f);
  float tEnter, tExit;
  boxSpan(r, inset, dims - inset, tEnter, tExit);
  tEnter = glm::max(tEnter, ray.tNear);
  tExit = glm::min(tExit, glm::min(tMax, ray.tFar));
  // Front to back over the parts that clipping planes and cropping keep (RayClip.h).
  float spans[2 * MaxKeptSpans];
  const int kept = keptSpans(scene.clip, ray.origin, ray.direction, tEnter, tExit, spans);
  for (int i = 0; i < kept; ++i)
  {
    marchLeaves(scene, r, spans[2 * i], spans[2 * i + 1], touched, acc);
  }
  if (scene.blend != BlendMode::Composite)
  {
    acc.finishBlend(scene.transfer, scene.blend);
  }
  else if (acc.saturated(scene.earlyTermination))
  {
    acc.fillTail();
  }
  return acc.result;
}

} // namespace svx
