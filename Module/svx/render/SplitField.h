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
 *
 * Cost. A visit of a cell reads the 27 means around it (CellBlock.h). Where the octant of a
 * sample blends no plane (its bit in the slot's plane-free octants, BrickSlot.h: the home and
 * the octant's 7 other cells hold none), the blend is that of the means, about 60
 * multiply-adds with the gradient and no further read. Elsewhere the visit reads the 27 split
 * voxels once, and each of the sample's 8 corners follows the rules above: a plane test for a
 * neighbour that holds a plane (decoded once per visit), nothing for the others.
 */
#pragma once

#include "../HostDevice.h"
#include "../SplitVoxel.h"
#include "CellBlock.h"
#include "RenderScene.h"

#include <glm/glm.hpp>

namespace svx
{
namespace raycast
{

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

/// What the samples of one visit of a cell read around it: the 27 means at once, the 27 split
/// voxels and their planes when a blend first meets a plane.
struct Neighbourhood
{
  CellBlock block;
  float means[27];
  bool cellsRead = false;
  SplitVoxel cells[27]; ///< by block index (a clamped position holds the cell really read)
  Plane planes[27];
  uint32_t decoded = 0; ///< bit per block index

  SVX_HOSTDEV Neighbourhood(const CellGridView& g, const Dims& home)
    : block(g, home)
  {
    block.read(g.means, means);
  }
  SVX_HOSTDEV void readCells(const CellGridView& g)
  {
    if (cellsRead)
    {
      return;
    }
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i)
        {
          cells[blockIndex(i, j, k)] = g.split[block.at.at(i, j, k)];
        }
    cellsRead = true;
  }
  SVX_HOSTDEV const Plane& plane(int b)
  {
    if (!((decoded >> b) & 1u))
    {
      planes[b] = decodePlane(cells[b].plane);
      decoded |= 1u << b;
    }
    return planes[b];
  }
};

/// The low and high code of the 3^3 cells around a cell: what a blend in it can take.
SVX_HOSTDEV inline void blockRange(const CellGridView& g, size_t stored, uint16_t& low, uint16_t& high)
{
  low = g.blockRanges[2 * stored];
  high = g.blockRanges[2 * stored + 1];
}

/// The material whose field is blended: a uniform cell's, or one side of a split cell's. It
/// remembers which neighbours its plane puts on the other side, as it meets them.
struct HomeCell
{
  float value;
  bool hasPlane;                   ///< a plane bounds the material: nothing beyond it blends in
  Plane plane;                     ///< in the home cell's frame
  bool frontSide;                  ///< the material lies on the plane's front side
  uint32_t tested = 0, beyond = 0; ///< bits per block index

  /// Whether the plane puts the block's cell b, `offset` from the home cell, on the other side.
  SVX_HOSTDEV bool isBeyond(int b, const Dims& offset)
  {
    if (!hasPlane)
    {
      return false;
    }
    if (!((tested >> b) & 1u))
    {
      const bool far = (planeDistance(plane, glm::vec3(offset) + 0.5f) > 0.0f) != frontSide;
      beyond |= static_cast<uint32_t>(far) << b;
      tested |= 1u << b;
    }
    return (beyond >> b) & 1u;
  }
};

/// The value that the block's cell b, `offset` from the home cell, contributes at q (cell
/// units, `local` = q less that cell's corner) to the blend of `home`.
SVX_HOSTDEV inline float contribution(Neighbourhood& nb, int b, const Dims& offset, const glm::vec3& local, HomeCell& home)
{
  if (b == blockIndex(1, 1, 1) || home.isBeyond(b, offset))
  {
    // The home cell itself, or a neighbour that the home material's plane puts beyond.
    return home.value;
  }
  const SplitVoxel& v = nb.cells[b];
  if (v.isSplit())
  {
    return static_cast<float>(planeDistance(nb.plane(b), local) > 0.0f ? v.front : v.back);
  }
  // The neighbour's own kept boundary lies between its centre and the point: a kept plane
  // misses its cell, whose centre lies on the side of its offset's sign.
  if (v.hasPlane())
  {
    const Plane& p = nb.plane(b);
    if ((planeDistance(p, local) > 0.0f) != (p.offset > 0.0f))
    {
      return home.value;
    }
  }
  return static_cast<float>(v.front);
}

/// The plane-aware blend at q (cell units, at p in the block) of the 8 cells whose centres
/// surround it.
SVX_HOSTDEV inline float blendedValue(
  const CellGridView& g, Neighbourhood& nb, const BlockPoint& p, const glm::vec3& q, HomeCell& home)
{
  nb.readCells(g);
  const glm::vec3 homeCorner(nb.block.home);
  float v[8];
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
      {
        const int b = nb.block.realIndex(p.lo[0] + i, p.lo[1] + j, p.lo[2] + k);
        const Dims offset = nb.block.realOffset(p.lo[0] + i, p.lo[1] + j, p.lo[2] + k);
        v[(k * 2 + j) * 2 + i] = contribution(nb, b, offset, q - homeCorner - glm::vec3(offset), home);
      }
  return trilinear(v, p.t);
}

/// The blend of a uniform home cell at q: that of the means where the octant blends no plane.
SVX_HOSTDEV inline float uniformCellValue(const CellGridView& g, Neighbourhood& nb, uint8_t planeFree,
  const BlockPoint& p, const glm::vec3& q, HomeCell& home)
{
  return (planeFree >> p.octant()) & 1u ? blockValue(nb.means, p) : blendedValue(g, nb, p, q, home);
}

/// A uniform cell as the material of a blend.
SVX_HOSTDEV inline HomeCell homeCell(const SplitVoxel& v)
{
  HomeCell h;
  h.value = static_cast<float>(v.front);
  h.hasPlane = v.hasPlane();
  h.plane = h.hasPlane ? decodePlane(v.plane) : Plane{};
  h.frontSide = h.plane.offset > 0.0f; // a kept plane misses the cell: its centre's side
  return h;
}

/// One side of a split cell, as the material of a blend.
SVX_HOSTDEV inline HomeCell splitSide(const SplitVoxel& v, const Plane& plane, bool front)
{
  HomeCell h;
  h.value = static_cast<float>(front ? v.front : v.back);
  h.hasPlane = true;
  h.plane = plane;
  h.frontSide = front;
  return h;
}

/// The gradient of the cells' mean values at q (cell units), in codes per cell, for a point
/// whose visit holds no neighbourhood (the constant reconstruction's gradient shading).
SVX_HOSTDEV inline glm::vec3 meanGradient(const CellGridView& g, const Dims& home, const glm::vec3& q)
{
  const CellBlock block(g, home);
  float means[27];
  block.read(g.means, means);
  return blockGradient(means, blockPoint(q, home));
}

} // namespace raycast
} // namespace svx
