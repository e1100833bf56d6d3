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

/// The 3^3 cells around a home cell, read once per visit of the home cell; their planes are
/// decoded when a blend first needs them (a sample's 8 corners always lie among them).
struct Neighbourhood
{
  Dims lo{ 0 }; ///< the home cell - 1
  SplitVoxel cells[27];
  Plane planes[27];
  uint32_t decoded = 0; ///< bit per slot

  SVX_HOSTDEV Neighbourhood(const CellGridView& g, const Dims& home)
    : lo(home - 1)
  {
    const StoredCells3 at(g, lo);
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i)
        {
          cells[(k * 3 + j) * 3 + i] = g.split[at.at(i, j, k)];
        }
  }
  /// The slot of a cell within one of the home cell.
  SVX_HOSTDEV int slot(const Dims& c) const
  {
    const Dims o = c - lo;
    return (o.z * 3 + o.y) * 3 + o.x;
  }
  SVX_HOSTDEV const Plane& plane(int s)
  {
    if (!((decoded >> s) & 1u))
    {
      planes[s] = decodePlane(cells[s].plane);
      decoded |= 1u << s;
    }
    return planes[s];
  }
  /// The smallest and largest value among the cells: what a blend in the home cell can take.
  SVX_HOSTDEV void range(uint16_t& low, uint16_t& high) const
  {
    low = 0xFFFF;
    high = 0;
    for (const SplitVoxel& v : cells)
    {
      low = glm::min(low, glm::min(v.front, v.back));
      high = glm::max(high, glm::max(v.front, v.back));
    }
  }
};

/// The material whose field is blended: a uniform cell's, or one side of a split cell's. It
/// remembers which neighbours its plane puts on the other side, as it meets them.
struct HomeCell
{
  Dims cell;
  float value;
  bool hasPlane;                   ///< a plane bounds the material: nothing beyond it blends in
  Plane plane;                     ///< in the home cell's frame
  bool frontSide;                  ///< the material lies on the plane's front side
  uint32_t tested = 0, beyond = 0; ///< bits per neighbourhood slot

  SVX_HOSTDEV bool isBeyond(int s, const Dims& c)
  {
    if (!hasPlane)
    {
      return false;
    }
    if (!((tested >> s) & 1u))
    {
      const bool far = (planeDistance(plane, glm::vec3(c - cell) + 0.5f) > 0.0f) != frontSide;
      beyond |= static_cast<uint32_t>(far) << s;
      tested |= 1u << s;
    }
    return (beyond >> s) & 1u;
  }
};

/// The value that cell c contributes at point q (cell units) to the blend of `home`.
SVX_HOSTDEV inline float contribution(Neighbourhood& nb, const Dims& c, const glm::vec3& q, HomeCell& home)
{
  if (c == home.cell)
  {
    return home.value;
  }
  const int s = nb.slot(c);
  // The home material's plane puts this neighbour on the other side.
  if (home.isBeyond(s, c))
  {
    return home.value;
  }
  const SplitVoxel& v = nb.cells[s];
  if (v.isSplit())
  {
    return static_cast<float>(planeDistance(nb.plane(s), q - glm::vec3(c)) > 0.0f ? v.front : v.back);
  }
  // The neighbour's own kept boundary lies between its centre and the point: a kept plane
  // misses its cell, whose centre lies on the side of its offset's sign.
  if (v.hasPlane())
  {
    const Plane& p = nb.plane(s);
    if ((planeDistance(p, q - glm::vec3(c)) > 0.0f) != (p.offset > 0.0f))
    {
      return home.value;
    }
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
/// faces), all within the home cell's neighbourhood.
SVX_HOSTDEV inline float blendedValue(const CellGridView& g, Neighbourhood& nb, const glm::vec3& q, HomeCell& home)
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
        v[(k * 2 + j) * 2 + i] = contribution(nb, c, q, home);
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
  const StoredCells3 at(g, c0);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
      {
        m[(k * 3 + j) * 3 + i] = g.means[at.at(i, j, k)];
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

SVX_HOSTDEV inline HomeCell homeCell(Neighbourhood& nb, const Dims& cell)
{
  const int s = nb.slot(cell);
  const SplitVoxel& v = nb.cells[s];
  HomeCell h;
  h.cell = cell;
  h.value = static_cast<float>(v.front);
  h.hasPlane = v.hasPlane();
  h.plane = h.hasPlane ? nb.plane(s) : Plane{};
  h.frontSide = h.plane.offset > 0.0f; // a kept plane misses the cell: its centre's side
  return h;
}

/// One side of a split cell, as the material of a blend.
SVX_HOSTDEV inline HomeCell splitSide(const SplitVoxel& v, const Plane& plane, const Dims& cell, bool front)
{
  HomeCell h;
  h.cell = cell;
  h.value = static_cast<float>(front ? v.front : v.back);
  h.hasPlane = true;
  h.plane = plane;
  h.frontSide = front;
  return h;
}

} // namespace raycast
} // namespace svx
