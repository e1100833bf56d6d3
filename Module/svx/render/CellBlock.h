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

/// The block around a home cell: where each of its cells is stored in a slot (clamped at the
/// level's faces, as the slot's apron is) and, per axis, which block index the clamped cell has
/// (1 for the home cell itself), so that rules comparing cells see the cell that is really read.
struct CellBlock
{
  Dims home;
  StoredCells3 at;
  int real[3][3]; ///< per axis a and block index i, the block index of the clamped cell

  SVX_HOSTDEV CellBlock(const CellGridView& g, const Dims& h)
    : home(h)
    , at(g, h - 1)
  {
    for (int a = 0; a < 3; ++a)
      for (int i = 0; i < 3; ++i)
      {
        real[a][i] = glm::clamp(h[a] + i - 1, 0, g.dims[a] - 1) - h[a] + 1;
      }
  }
  /// The block index of the cell really read at block position (i, j, k).
  SVX_HOSTDEV int realIndex(int i, int j, int k) const { return blockIndex(real[0][i], real[1][j], real[2][k]); }
  /// The offset of that cell from the home cell.
  SVX_HOSTDEV Dims realOffset(int i, int j, int k) const
  {
    return Dims(real[0][i] - 1, real[1][j] - 1, real[2][k] - 1);
  }

  /// The 27 values of a per-cell array of the slot, x fastest.
  template<class T>
  SVX_HOSTDEV void read(const T* values, float* out) const
  {
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i)
        {
          out[blockIndex(i, j, k)] = static_cast<float>(values[at.at(i, j, k)]);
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
    const float shifted = q[a] - 0.5f;
    const float base = glm::floor(shifted);
    p.lo[a] = glm::clamp(static_cast<int>(base) - home[a] + 1, 0, 1);
    p.t[a] = shifted - base;
    p.f[a] = glm::clamp(q[a] - static_cast<float>(home[a]), 0.0f, 1.0f);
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

/// The blend at p of the block's values (x fastest, 27).
SVX_HOSTDEV inline float blockValue(const float* v, const BlockPoint& p)
{
  float corners[8];
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
      {
        corners[(k * 2 + j) * 2 + i] = v[blockIndex(p.lo[0] + i, p.lo[1] + j, p.lo[2] + k)];
      }
  return trilinear(corners, p.t);
}

/// The gradient at p of the blend of the block's values, in values per cell: per axis the
/// difference of the blends half a cell either way.
SVX_HOSTDEV inline glm::vec3 blockGradient(const float* v, const BlockPoint& p)
{
  glm::vec3 gradient;
  for (int a = 0; a < 3; ++a)
  {
    // The other two axes, and the weights along each (as the value's).
    const int b = a == 0 ? 1 : 0;
    const int c = a == 2 ? 1 : 2;
    float sum = 0.0f;
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
      {
        const float w = (j ? p.t[b] : 1.0f - p.t[b]) * (k ? p.t[c] : 1.0f - p.t[c]);
        int index[3];
        index[b] = p.lo[b] + j;
        index[c] = p.lo[c] + k;
        float along[3];
        for (int i = 0; i < 3; ++i)
        {
          index[a] = i;
          along[i] = v[blockIndex(index[0], index[1], index[2])];
        }
        const float below = along[1] - along[0];
        sum += w * (below + p.f[a] * (along[2] - along[1] - below));
      }
    gradient[a] = sum;
  }
  return gradient;
}

} // namespace raycast
} // namespace svx
