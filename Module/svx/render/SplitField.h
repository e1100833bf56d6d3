/**
 * @file SplitField.h
 * @brief The value field of a split level between its planes ("smooth where smooth, sharp
 * where split"): inside a uniform cell, values are interpolated trilinearly between the
 * centres of the neighbouring cells, but never across a plane. A split neighbour contributes
 * the value of its side that holds the point (its plane extended), and a uniform cell's kept
 * plane (a boundary on its face) makes a neighbour beyond it contribute the home cell's value
 * instead of its own. Inside a split cell the field stays sharp: its plane and two values.
 *
 * Shading takes its direction from the gradient of the cells' mean values, with no plane
 * stopping it: next to a boundary it points across the boundary, as the gradient of the input
 * does, where the plane-aware blend is flat.
 */
#pragma once

#include "../HostDevice.h"
#include "../SplitVoxel.h"
#include "RenderScene.h"

#include <glm/glm.hpp>

namespace svx
{
namespace raycast
{

/// True when a plane (in the frame of the cell at `cell`) has a and b on opposite sides, both
/// points given in cell units of the level.
SVX_HOSTDEV inline bool planeSeparates(const Plane& plane, const Dims& cell, const glm::vec3& a, const glm::vec3& b)
{
  const glm::vec3 origin(cell);
  return (planeDistance(plane, a - origin) > 0.0f) != (planeDistance(plane, b - origin) > 0.0f);
}

/// The material whose field is blended: a uniform cell's, or one side of a split cell's.
struct HomeCell
{
  Dims cell;
  float value;
  bool hasPlane;  ///< a plane bounds the material: nothing beyond it blends in
  Plane plane;    ///< in the home cell's frame
  bool frontSide; ///< the material lies on the plane's front side
};

/// The value that cell c contributes at point q (cell units) to the blend of `home`.
SVX_HOSTDEV inline float contribution(const CellGridView& g, const Dims& c, const glm::vec3& q, const HomeCell& home)
{
  if (c == home.cell)
  {
    return home.value;
  }
  const glm::vec3 centre = glm::vec3(c) + 0.5f;
  // The home material's plane puts this neighbour on the other side.
  if (home.hasPlane && (planeDistance(home.plane, centre - glm::vec3(home.cell)) > 0.0f) != home.frontSide)
  {
    return home.value;
  }
  const SplitVoxel& v = g.split[g.index(c)];
  if (v.isSplit())
  {
    return static_cast<float>(sampleSplitVoxel(v, q - glm::vec3(c)));
  }
  // The neighbour's own kept boundary lies between its centre and the point.
  if (v.hasPlane() && planeSeparates(decodePlane(v.plane), c, centre, q))
  {
    return home.value;
  }
  return static_cast<float>(v.front);
}

/// A cell's mean value: for a split cell its two values weighted by the share of the cell on
/// each side of the plane (taken linear in the plane's offset, exact for axis-aligned planes).
SVX_HOSTDEV inline float cellMean(const SplitVoxel& v)
{
  if (!v.isSplit())
  {
    return static_cast<float>(v.front);
  }
  const Plane p = decodePlane(v.plane);
  const float front = glm::clamp(0.5f + 0.5f * p.offset / cubeSupport(p.normal), 0.0f, 1.0f);
  return static_cast<float>(v.back) + front * (static_cast<float>(v.front) - static_cast<float>(v.back));
}

/// Trilinear blend of 8 corner values (x fastest) at t in [0, 1]^3.
SVX_HOSTDEV inline float trilinear(const float* v, const glm::vec3& t)
{
  const float x00 = v[0] + t.x * (v[1] - v[0]), x10 = v[2] + t.x * (v[3] - v[2]);
  const float x01 = v[4] + t.x * (v[5] - v[4]), x11 = v[6] + t.x * (v[7] - v[6]);
  const float y0 = x00 + t.y * (x10 - x00), y1 = x01 + t.y * (x11 - x01);
  return y0 + t.z * (y1 - y0);
}

/// The plane-aware blend at q of the 8 cells whose centres surround it (clamped at the level's
/// faces).
SVX_HOSTDEV inline float blendedValue(const CellGridView& g, const glm::vec3& q, const HomeCell& home)
{
  const glm::vec3 shifted = q - 0.5f;
  const glm::vec3 base = glm::floor(shifted);
  const Dims c0 = Dims(base);
  float v[8];
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
      {
        const Dims c = glm::clamp(c0 + Dims(i, j, k), Dims(0), g.dims - 1);
        v[(k * 2 + j) * 2 + i] = contribution(g, c, q, home);
      }
  return trilinear(v, shifted - base);
}

/// The gradient of the cells' mean values (g.means) at q, in codes per cell: central
/// differences half a cell either way of their trilinear blend, as the linear mode takes them.
/// The six blends share the 3^3 cells around q, read once.
SVX_HOSTDEV inline glm::vec3 centreGradient(const CellGridView& g, const glm::vec3& q)
{
  const Dims c0 = Dims(glm::floor(q - 1.0f)); // the lowest cell any of the six blends reads
  float m[27];
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
      {
        const Dims c = glm::clamp(c0 + Dims(i, j, k), Dims(0), g.dims - 1);
        m[(k * 3 + j) * 3 + i] = g.means[g.index(c)];
      }
  const auto blend = [&](const glm::vec3& p)
  {
    const glm::vec3 shifted = p - 0.5f;
    const glm::vec3 base = glm::floor(shifted);
    const Dims o = Dims(base) - c0; // 0 or 1 per axis
    float v[8];
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i)
        {
          v[(k * 2 + j) * 2 + i] = m[((o.z + k) * 3 + (o.y + j)) * 3 + (o.x + i)];
        }
    return trilinear(v, shifted - base);
  };
  glm::vec3 gradient;
  for (int a = 0; a < 3; ++a)
  {
    glm::vec3 d(0.0f);
    d[a] = 0.5f;
    gradient[a] = blend(q + d) - blend(q - d);
  }
  return gradient;
}

SVX_HOSTDEV inline HomeCell homeCell(const CellGridView& g, const Dims& cell)
{
  const SplitVoxel& v = g.split[g.index(cell)];
  HomeCell h;
  h.cell = cell;
  h.value = static_cast<float>(v.front);
  h.hasPlane = v.hasPlane();
  h.plane = h.hasPlane ? decodePlane(v.plane) : Plane{};
  h.frontSide = h.plane.offset > 0.0f; // a kept plane misses the cell: its centre's side
  return h;
}

/// One side of a split cell, as the material of a blend.
SVX_HOSTDEV inline HomeCell splitSide(const SplitVoxel& v, const Plane& plane, const Dims& cell, bool front)
{
  return { cell, static_cast<float>(front ? v.front : v.back), true, plane, front };
}

} // namespace raycast
} // namespace svx
