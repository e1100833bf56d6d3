/**
 * @file SmoothSpan.h
 * @brief The smooth field of a split level of intensities (SplitField.h) along a ray, sampled at
 * fixed places: the ray is cut at multiples of a step from t = 0, and each part takes the field
 * at its middle, wherever the cells' faces fall. A ray takes as many samples as its length asks
 * (samplesPerCell per cell edge; one per input voxel inside a split cell's edge ramp, across
 * which the field changes fastest), as VTK's ray casters do, not one or more for every cell it
 * crosses: at level 1 a ray crosses a cell in 1.3 voxels on average, and at least one sample
 * per cell took 1.8 where this takes 1.3. The parts are also cut where the ray enters and
 * leaves a ramp, so that a narrow ramp is never stepped over and a sharp step (edge width 0)
 * falls between two parts.
 *
 * A cell is worked out when a sample first falls in it: a cell whose field the transfer
 * function cannot show is skipped to its far face, and a uniform cell of one value, unshaded,
 * is added in one segment.
 */
#pragma once

#include "../HostDevice.h"
#include "../SplitVoxel.h"
#include "CellBlock.h"
#include "RaySegments.h"
#include "RenderScene.h"
#include "SplitCells.h"
#include "SplitField.h"

#include <glm/glm.hpp>

namespace svx
{
namespace raycast
{

/// What the samples in one cell share: the cell, its field's reach and the block around it.
struct SmoothCell
{
  Dims cell;
  SplitVoxel v;
  RayPlane plane; ///< as rays test it: a split cell's, a kept one, or none
  bool visible;   ///< the transfer function shows some value its field takes (maximum and
                  ///< minimum blending: one beyond the ray's extreme so far)
  bool oneValue;  ///< its field is its own value throughout
  uint8_t planeFree;
  Light light;  ///< without gradient shading: a split cell's or kept plane's, or none
  float rampIn; ///< where the ray enters and leaves a split cell's edge ramp (infinite: never)
  float rampOut;
  float rampFrom; ///< the ramp's crossing within the cell, once rampRead
  float rampTo;
  bool rampRead;          ///< rampFrom, rampTo, rampSides and rampLight hold the ramp's
  glm::vec2 rampSides[2]; ///< both sides' values where the crossing begins and ends
  Light rampLight;
  Neighbourhood nb;

  SVX_HOSTDEV SmoothCell(const CellGridView& g)
    : cell(-1)
    , nb(g, Dims(-1))
  {
  }

  /// Moves to cell c.
  SVX_HOSTDEV void enter(
    const RenderScene& scene, const CellGridView& g, const Dims& c, const VoxelRay& r, const Accumulator& acc)
  {
    cell = c;
    nb.enter(c);
    const size_t s = g.index(c);
    v = g.split[s];
    plane = g.planes[s];
    uint16_t low, high;
    fieldRange(g, s, low, high);
    visible = scene.visible.any(low, high) && canChangeExtreme(scene, acc, low, high);
    oneValue = low == high && !v.isSplit();
    planeFree = g.planeFree[s];
    light = Light{};
    if (visible && !gradientShading(scene) && (v.isSplit() || v.hasPlane()))
    {
      const Plane p{ plane.n, plane.offset };
      light = planeLight(scene, r.towardsEye, &p, v.isSplit());
    }
    rampIn = rampOut = Infinity;
    if (v.isSplit())
    {
      // The distance from the plane (input voxels) is s0 + ds t along the ray.
      const float edge = static_cast<float>(g.edge());
      const float s0 = rayPlaneDistance(plane, r.o / edge - glm::vec3(c)) * edge;
      const float ds = glm::dot(plane.n, r.d);
      const float half = 0.5f * edgeWidthAt(scene, g);
      if (ds != 0.0f)
      {
        const float ta = (-half - s0) / ds, tb = (half - s0) / ds;
        rampIn = glm::min(ta, tb);
        rampOut = glm::max(ta, tb);
      }
      else if (glm::abs(s0) < half)
      {
        rampIn = -Infinity;
      }
      rampRead = false;
    }
  }

  /// Where a part starting at t must end at the latest: at the ramp's ends, which the parts
  /// keep to either side (a step of edge width 0 falls between two parts).
  SVX_HOSTDEV float rampCut(float t) const { return t < rampIn ? rampIn : (t < rampOut ? rampOut : Infinity); }

  /// Whether t lies in this cell's edge ramp.
  SVX_HOSTDEV bool inRamp(float t) const { return t >= rampIn && t < rampOut; }

  /// The field at q (cell units, in this cell), with p its place in the block.
  SVX_HOSTDEV float value(const RenderScene& scene, const CellGridView& g, const BlockPoint& p, const glm::vec3& q)
  {
    if (oneValue)
    {
      return static_cast<float>(v.front);
    }
    if (!v.isSplit())
    {
      return uniformCellValue(g, nb, planeFree, p, q, homeCell(v, plane));
    }
    // Each side blends with the neighbours on its side; the edge ramp joins the two.
    const glm::vec2 sides =
      blendedSides(g, nb.block(), p, q, plane, static_cast<float>(v.back), static_cast<float>(v.front));
    const float distance = rayPlaneDistance(plane, q - glm::vec3(cell)) * static_cast<float>(g.edge());
    return sides.x + frontShare(edgeWidthAt(scene, g), distance) * (sides.y - sides.x);
  }
};

/// The smooth field over [t0, t1] of a ray inside the cells [lo, hi) of a split level. A cell
/// the transfer function cannot show, or a uniform one of one unshaded value, is one part, from
/// face to face.
SVX_HOSTDEV inline void addSmoothSpan(const RenderScene& scene, const CellGridView& g, const Dims& lo, const Dims& hi,
  const VoxelRay& r, float t0, float t1, Accumulator& acc)
{
  const float edge = static_cast<float>(g.edge());
  const float coarse = edge * scene.minSpacing / scene.reconstruction.samplesPerCell;
  const float fine = glm::min(coarse, scene.minSpacing);
  const bool gradient = scene.shading.enabled && gradientShading(scene);
  // Gradient opacity needs every sample's gradient, even that of a cell of one value (its
  // neighbours' means may differ).
  const bool gradientOpacity = scene.transfer.gradientOpacity();
  const bool blended = scene.blend != BlendMode::Composite;
  SmoothCell c(g);
  const auto partEnd = [&](float t, float step)
  { return glm::min(glm::max((glm::floor(t / step) + 1.0f) * step, nudged(r, t)), t1); };
  const auto cellAt = [&](float a, float b)
  { return glm::clamp(Dims(glm::floor((r.o + 0.5f * (a + b) * r.d) / edge)), lo, hi - 1); };
  // At levels of cells 8 voxels and larger, whose ramp is half a cell wide, both sides are
  // taken at the ramp's ends and interpolated across it, and it is lit once, at its middle (0.2
  // to 0.4 dB on the CTs at levels 3 and 4, where sampling the sides along it lost as much; at
  // levels 1 and 2 sampling them gains up to 0.6 dB).
  const bool rampEnds = g.edge() >= 8;
  float t = t0;
  while (t < t1 && !acc.saturated(scene.earlyTermination))
  {
    // The part: coarse, or fine in a split cell's edge ramp, across which the field changes
    // fastest; cut where the ramp begins and ends.
    float step = c.inRamp(t) ? fine : coarse;
    float tEnd = partEnd(t, step);
    Dims cell = cellAt(t, tEnd);
    if (cell != c.cell)
    {
      c.enter(scene, g, cell, r, acc);
    }
    const float cut = c.rampCut(t);
    if (cut < tEnd || (step != fine && c.inRamp(t)))
    {
      step = c.inRamp(t) ? fine : coarse;
      tEnd = glm::min(partEnd(t, step), glm::max(cut, nudged(r, t)));
      cell = cellAt(t, tEnd);
      if (cell != c.cell)
      {
        c.enter(scene, g, cell, r, acc);
      }
    }
    // A cell that shows nothing, or one value, is taken whole, from its near face: a part that
    // began in the cell before ends there.
    bool skipped = false;
    while (!c.visible || (c.oneValue && !gradient && !gradientOpacity))
    {
      float b0, b1;
      boxSpan(r, glm::vec3(cell) * edge, glm::vec3(cell + 1) * edge, b0, b1);
      const Dims before = b0 > nudged(r, t) ? cellAt(t, b0) : cell;
      if (before == cell)
      {
        tEnd = glm::min(glm::max(b1, nudged(r, t)), t1);
        if (c.visible)
        {
          addLitCode(scene, c.v.front, c.light, t, tEnd, acc);
        }
        skipped = true;
        break;
      }
      tEnd = b0;
      cell = before;
      c.enter(scene, g, cell, r, acc);
    }
    if (skipped)
    {
      t = tEnd;
      continue;
    }
    const float middle = 0.5f * (t + tEnd);
    const glm::vec3 q = (r.o + middle * r.d) / edge;
    const BlockPoint p = blockPoint(q, cell);
    if (rampEnds && c.inRamp(middle))
    {
      // Across the ramp, a few voxels long, both sides are taken at its ends and interpolated,
      // and its light at its middle.
      if (!c.rampRead)
      {
        float cellIn, cellOut;
        boxSpan(r, glm::vec3(cell) * edge, glm::vec3(cell + 1) * edge, cellIn, cellOut);
        c.rampFrom = glm::clamp(c.rampIn, cellIn, cellOut);
        c.rampTo = glm::clamp(c.rampOut, cellIn, cellOut);
        for (int e = 0; e < 2; ++e)
        {
          const glm::vec3 end = (r.o + (e ? c.rampTo : c.rampFrom) * r.d) / edge;
          c.rampSides[e] = blendedSides(g, c.nb.block(), blockPoint(end, cell), end, c.plane,
            static_cast<float>(c.v.back), static_cast<float>(c.v.front));
        }
        c.rampLight = c.light;
        if (gradient || gradientOpacity)
        {
          const glm::vec3 centre = (r.o + 0.5f * (c.rampFrom + c.rampTo) * r.d) / edge;
          const glm::vec3 at = blockGradient(c.nb.means(), blockPoint(centre, cell));
          if (gradient)
          {
            c.rampLight = gradientLight(scene, g, at, r.towardsEye, splitJump(scene, g, c.v));
          }
          if (gradientOpacity)
          {
            c.rampLight.opacity = gradientOpacityOf(scene, g, at);
          }
        }
        c.rampRead = true;
      }
      const glm::vec2 sides = glm::mix(c.rampSides[0], c.rampSides[1], (middle - c.rampFrom) / (c.rampTo - c.rampFrom));
      const float distance = rayPlaneDistance(c.plane, q - glm::vec3(cell)) * edge;
      const uint16_t code = roundedCode(sides.x + frontShare(edgeWidthAt(scene, g), distance) * (sides.y - sides.x));
      if (blended && takenByBlend(scene, code, t, tEnd, acc, [&] { return c.rampLight; }))
      {
        t = tEnd;
        continue;
      }
      const glm::vec4 entry = scene.transfer.lookup(code);
      if (entry.a > 0.0f)
      {
        addLitEntry(scene, entry, code, c.rampLight, t, tEnd, acc);
      }
      t = tEnd;
      continue;
    }
    const uint16_t code = roundedCode(c.value(scene, g, p, q));
    const auto lightHere = [&]
    {
      Light light = c.light;
      if (gradient || gradientOpacity)
      {
        const glm::vec3 at = blockGradient(c.nb.means(), p);
        if (gradient)
        {
          light = gradientLight(scene, g, at, r.towardsEye, c.v.isSplit() ? splitJump(scene, g, c.v) : 0.0f);
        }
        if (gradientOpacity)
        {
          light.opacity = gradientOpacityOf(scene, g, at);
        }
      }
      return light;
    };
    if (blended && takenByBlend(scene, code, t, tEnd, acc, lightHere))
    {
      t = tEnd;
      continue;
    }
    const glm::vec4 entry = scene.transfer.lookup(code);
    if (entry.a > 0.0f)
    {
      addLitEntry(scene, entry, code, lightHere(), t, tEnd, acc);
    }
    t = tEnd;
  }
}

} // namespace raycast
} // namespace svx
