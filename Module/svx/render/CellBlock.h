/**
 * @file CellBlock.h
 * @brief The 3^3 cells around a home cell, as a slot stores them, and the trilinear blend of
 * cell-centred values over them with its gradient: what the linear pyramid and the smooth field
 * of split levels sample.
 *
 * A point q (cell units) of the home cell h blends the 8 cells whose centres surround it, all
 * among the 27 around h. Its gradient is the central difference half a cell either way of that
 * blend; along x the two blends lie exactly one cell apart, so their difference is a trilinear
 * blend of forward differences (x between cells h - 1, h, h + 1 at q's fraction in h; y and z
 * as the value's). Cost per sample: no read (the 27 values are read once per visit of h),
 * about 60 multiply-adds for the value and the gradient together.
 */
#pragma once

#include "../HostDevice.h"
#include "RenderScene.h"

#include <glm/glm.hpp>

#include <cstddef>

namespace svx
{
namespace raycast
{

/// Index of block cell (i, j, k), each 0..2, x fastest.
SVX_HOSTDEV constexpr int blockIndex(int i, int j, int k)
{
  return (k * 3 + j) * 3 + i;
}

/// The block around a home cell: per axis, for each of its three cells (clamped at the level's
/// faces, as the slot's apron is), its part of the slot index and its offset from the home cell
/// (0 for a clamped one that is the home cell itself, so that rules comparing cells see the
/// cell that is really read).
struct CellBlock
{
  Dims home;
  size_t stored[3][3]; ///< per axis: the index part (x, y times the row, z times the slice)
  float offset[3][3];  ///< per axis: the cell's offset from the home cell

  CellBlock() = default;
  SVX_HOSTDEV CellBlock(const CellGridView& g, const Dims& h)
    : home(h)
  {
    const size_t stride[3] = { 1, static_cast<size_t>(g.stored.x),
      static_cast<size_t>(g.stored.x) * static_cast<size_t>(g.stored.y) };
    for (int a = 0; a < 3; ++a)
    {
      const int first = h[a] - g.origin[a] - 1; // the slot's apron holds a brick cell's neighbours
      if (h[a] > 0 && h[a] < g.dims[a] - 1)
      {
        for (int i = 0; i < 3; ++i)
        {
          offset[a][i] = static_cast<float>(i - 1);
          stored[a][i] = static_cast<size_t>(first + i) * stride[a];
        }
        continue;
      }
      for (int i = 0; i < 3; ++i)
      {
        // At the level's face: the cell beyond it is the face's own.
        const int c = glm::clamp(h[a] + i - 1, 0, g.dims[a] - 1);
        offset[a][i] = static_cast<float>(c - h[a]);
        stored[a][i] = static_cast<size_t>(glm::clamp(c - g.origin[a], 0, g.stored[a] - 1)) * stride[a];
      }
    }
  }

  /// The 27 values of a per-cell array of the slot, x fastest.
  template<class T>
  SVX_HOSTDEV void read(const T* values, float* out) const
  {
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
      {
        const T* row = values + stored[1][j] + stored[2][k];
        for (int i = 0; i < 3; ++i)
        {
          out[blockIndex(i, j, k)] = static_cast<float>(row[stored[0][i]]);
        }
      }
  }
};

/// Where a point falls in the block of its home cell: per axis the first of the two cells
/// (block index 0 or 1) whose centres surround it, the fraction between their centres, and the
/// fraction of the point within the home cell.
struct BlockPoint
{
  int lo[3];
  float t[3];
  float f[3];

  /// The octant of the home cell the point lies in: bit a set towards +a.
  SVX_HOSTDEV int octant() const { return lo[0] | (lo[1] << 1) | (lo[2] << 2); }
};

SVX_HOSTDEV inline BlockPoint blockPoint(const glm::vec3& q, const Dims& home)
{
  BlockPoint p;
  for (int a = 0; a < 3; ++a)
  {
    // Exact: q and the cell's corner are floats of the same magnitude.
    const float f = glm::clamp(q[a] - static_cast<float>(home[a]), 0.0f, 1.0f);
    p.lo[a] = f >= 0.5f ? 1 : 0;
    p.t[a] = f >= 0.5f ? f - 0.5f : f + 0.5f;
    p.f[a] = f;
  }
  return p;
}

/// Trilinear blend of 8 corner values (x fastest) at t in [0, 1]^3.
SVX_HOSTDEV inline float trilinear(const float* v, const float* t)
{
  const float x00 = v[0] + t[0] * (v[1] - v[0]), x10 = v[2] + t[0] * (v[3] - v[2]);
  const float x01 = v[4] + t[0] * (v[5] - v[4]), x11 = v[6] + t[0] * (v[7] - v[6]);
  const float y0 = x00 + t[1] * (x10 - x00), y1 = x01 + t[1] * (x11 - x01);
  return y0 + t[2] * (y1 - y0);
}

/// The block index of the first of the 8 cells whose centres surround p.
SVX_HOSTDEV inline int blockBase(const BlockPoint& p)
{
  return blockIndex(p.lo[0], p.lo[1], p.lo[2]);
}

/// The blend at p of the block's values (x fastest, 27).
SVX_HOSTDEV inline float blockValue(const float* v, const BlockPoint& p)
{
  const float* c = v + blockBase(p);
  const float corners[8] = { c[0], c[1], c[3], c[4], c[9], c[10], c[12], c[13] };
  return trilinear(corners, p.t);
}

/// The difference of the blends half a cell either way along one axis, of three cells along it
/// (a, b, c: the cell before the point's, its own, the one after) at the point's fraction f.
SVX_HOSTDEV inline float centralDifference(float a, float b, float c, float f)
{
  const float below = b - a;
  return below + f * (c - b - below);
}

/// The gradient at p of the blend of the block's values, in values per cell: per axis the
/// difference of the blends half a cell either way, over the 2 x 2 rows along that axis that
/// the value blends.
SVX_HOSTDEV inline glm::vec3 blockGradient(const float* v, const BlockPoint& p)
{
  const float wx[2] = { 1.0f - p.t[0], p.t[0] };
  const float wy[2] = { 1.0f - p.t[1], p.t[1] };
  const float wz[2] = { 1.0f - p.t[2], p.t[2] };
  const int bx = p.lo[0], by = 3 * p.lo[1], bz = 9 * p.lo[2];
  glm::vec3 gradient(0.0f);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
    {
      const float* row = v + by + 3 * j + bz + 9 * k; // along x, from x = 0
      gradient.x += wy[j] * wz[k] * centralDifference(row[0], row[1], row[2], p.f[0]);
    }
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < 2; ++i)
    {
      const float* column = v + bx + i + bz + 9 * k; // along y, from y = 0
      gradient.y += wx[i] * wz[k] * centralDifference(column[0], column[3], column[6], p.f[1]);
    }
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i)
    {
      const float* pillar = v + bx + i + by + 3 * j; // along z, from z = 0
      gradient.z += wx[i] * wy[j] * centralDifference(pillar[0], pillar[9], pillar[18], p.f[2]);
    }
  return gradient;
}

} // namespace raycast
} // namespace svx
