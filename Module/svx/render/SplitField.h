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

/// What the samples in one cell read around it: the block, once a sample first needs it, and
/// its 27 means, once a sample first needs them (a visible one's gradient, a blend of the
/// means). enter() moves it to another cell.
struct Neighbourhood
{
  const CellGridView* grid;
  Dims home;
  bool blockMade = false;
  bool meansRead = false;
  CellBlock cells;
  float values[27];

  SVX_HOSTDEV Neighbourhood(const CellGridView& g, const Dims& h)
    : grid(&g)
    , home(h)
  {
  }
  SVX_HOSTDEV void enter(const Dims& h)
  {
    home = h;
    blockMade = false;
    meansRead = false;
  }
  SVX_HOSTDEV const CellBlock& block()
  {
    if (!blockMade)
    {
      cells = CellBlock(*grid, home);
      blockMade = true;
    }
    return cells;
  }
  SVX_HOSTDEV const float* means()
  {
    if (!meansRead)
    {
      block().read(grid->means, values);
      meansRead = true;
    }
    return values;
  }
};

/// The low and high code the field can take in a cell (SplitFieldCells.h).
SVX_HOSTDEV inline void fieldRange(const CellGridView& g, size_t stored, uint16_t& low, uint16_t& high)
{
  low = g.fieldRanges[2 * stored];
  high = g.fieldRanges[2 * stored + 1];
}

/// The material whose field is blended: a uniform cell's, bounded by the plane it kept or not.
struct HomeCell
{
  float value;
  bool hasPlane; ///< a plane bounds the material: nothing beyond it blends in
  RayPlane plane;
  bool frontSide; ///< the material lies on the plane's front side (a kept plane: the centre's)
};

/// The 2 x 2 x 2 cells of the block that a blend at p reads, per axis: their offsets from the
/// home cell and their parts of the slot index; and which of them is the home cell (bit
/// (k * 2 + j) * 2 + i; more than one at the level's faces, where clamped cells repeat it).
struct BlendCells
{
  float offset[3][2];
  size_t stored[3][2];
  uint32_t home;

  SVX_HOSTDEV BlendCells(const CellBlock& block, const BlockPoint& p)
  {
    // Per axis, the corners (bit c of the mask) whose cell is the home cell's along it.
    constexpr uint32_t Along[3][2] = { { 0x55u, 0xAAu }, { 0x33u, 0xCCu }, { 0x0Fu, 0xF0u } };
    home = 0xFFu;
    for (int a = 0; a < 3; ++a)
    {
      uint32_t homeAlong = 0;
      for (int i = 0; i < 2; ++i)
      {
        offset[a][i] = block.offset[a][p.lo[a] + i];
        stored[a][i] = block.stored[a][p.lo[a] + i];
        homeAlong |= offset[a][i] == 0.0f ? Along[a][i] : 0u;
      }
      home &= homeAlong;
    }
  }
  SVX_HOSTDEV size_t storedOf(int i, int j, int k) const { return stored[0][i] + stored[1][j] + stored[2][k]; }
  /// Per axis and corner, a plane of the home cell's normal times the corner's offset: summed,
  /// with the plane's offset, the distance of the corner's centre from the plane.
  SVX_HOSTDEV void centreTerms(const RayPlane& plane, float terms[3][2]) const
  {
    for (int a = 0; a < 3; ++a)
      for (int i = 0; i < 2; ++i)
      {
        terms[a][i] = plane.n[a] * offset[a][i];
      }
  }
  /// The distance from corner (i, j, k)'s own plane of the point that lies at `centred` from
  /// the home cell's centre.
  SVX_HOSTDEV float pointDistance(const RayPlane& plane, const glm::vec3& centred, int i, int j, int k) const
  {
    return plane.n.x * (centred.x - offset[0][i]) + plane.n.y * (centred.y - offset[1][j]) +
      plane.n.z * (centred.z - offset[2][k]) + plane.offset;
  }
};

/// What a neighbour contributes by its own plane (at distance `distance` from the point) to the
/// blend of a material of value `home`: a split neighbour the value of its side; one whose kept
/// boundary lies between its centre and the point, `home` (a kept plane misses its cell, whose
/// centre lies on the side of its offset's sign); any other its value.
SVX_HOSTDEV inline float ownValue(const SplitVoxel& v, float distance, float planeOffset, float home)
{
  const bool front = distance > 0.0f;
  if (v.isSplit())
  {
    return static_cast<float>(front ? v.front : v.back);
  }
  return front == (planeOffset > 0.0f) ? static_cast<float>(v.front) : home;
}

/// The plane-aware blend at q (cell units, at p in the block) of the 8 cells whose centres
/// surround it, for a uniform home cell.
SVX_HOSTDEV inline float blendedValue(
  const CellGridView& g, const CellBlock& block, const BlockPoint& p, const glm::vec3& q, const HomeCell& home)
{
  const BlendCells cells(block, p);
  const glm::vec3 centred = q - glm::vec3(block.home) - 0.5f;
  float terms[3][2];
  cells.centreTerms(home.plane, terms);
  float v[8];
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
      {
        const int c = (k * 2 + j) * 2 + i;
        if (((cells.home >> c) & 1u) ||
          (home.hasPlane && (terms[0][i] + terms[1][j] + terms[2][k] + home.plane.offset > 0.0f) != home.frontSide))
        {
          // The home cell itself, or a neighbour beyond the plane that bounds it.
          v[c] = home.value;
          continue;
        }
        const size_t s = cells.storedOf(i, j, k);
        const RayPlane& plane = g.planes[s];
        v[c] = ownValue(g.split[s], cells.pointDistance(plane, centred, i, j, k), plane.offset, home.value);
      }
  return trilinear(v, p.t);
}

/// The blends at q of a split home cell's two sides (x: the back's, y: the front's), each of the
/// side's value and the neighbours on its side of the plane: a neighbour blends into one side,
/// the other takes its own value there.
SVX_HOSTDEV inline glm::vec2 blendedSides(const CellGridView& g, const CellBlock& block, const BlockPoint& p,
  const glm::vec3& q, const RayPlane& homePlane, float back, float front)
{
  const BlendCells cells(block, p);
  const glm::vec3 centred = q - glm::vec3(block.home) - 0.5f;
  float terms[3][2];
  cells.centreTerms(homePlane, terms);
  float b[8], f[8];
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
      {
        const int c = (k * 2 + j) * 2 + i;
        if ((cells.home >> c) & 1u)
        {
          b[c] = back;
          f[c] = front;
          continue;
        }
        const bool onFront = terms[0][i] + terms[1][j] + terms[2][k] + homePlane.offset > 0.0f;
        const size_t s = cells.storedOf(i, j, k);
        const RayPlane& plane = g.planes[s];
        const float own =
          ownValue(g.split[s], cells.pointDistance(plane, centred, i, j, k), plane.offset, onFront ? front : back);
        f[c] = onFront ? own : front;
        b[c] = onFront ? back : own;
      }
  return { trilinear(b, p.t), trilinear(f, p.t) };
}

/// The blend of a uniform home cell at q: that of the means where the octant blends no plane.
SVX_HOSTDEV inline float uniformCellValue(const CellGridView& g, Neighbourhood& nb, uint8_t planeFree,
  const BlockPoint& p, const glm::vec3& q, const HomeCell& home)
{
  return (planeFree >> p.octant()) & 1u ? blockValue(nb.means(), p) : blendedValue(g, nb.block(), p, q, home);
}

/// A uniform cell, whose plane rays test is `plane`, as the material of a blend.
SVX_HOSTDEV inline HomeCell homeCell(const SplitVoxel& v, const RayPlane& plane)
{
  HomeCell h;
  h.value = static_cast<float>(v.front);
  h.hasPlane = v.hasPlane();
  h.plane = plane;
  h.frontSide = plane.offset > 0.0f; // a kept plane misses the cell: its centre's side
  return h;
}

/// A cell's plane as rays test it.
inline RayPlane rayPlane(const SplitVoxel& v)
{
  if (!v.isSplit() && !v.hasPlane())
  {
    return { glm::vec3(0.0f), 1.0f };
  }
  const Plane p = decodePlane(v.plane);
  return { p.normal, p.offset };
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
