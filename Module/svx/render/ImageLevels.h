/**
 * @file ImageLevels.h
 * @brief Image-space level of detail, level by level, for the CPU threads and the CUDA kernel
 * alike: rays on a grid every `step` pixels; then, at half the spacing each time down to every
 * pixel, each new point of the grid gets its own ray where a block of the level before that it
 * lies in (or on the edge of) has corners that differ by more than a threshold, and otherwise
 * the mean of the block's corners it lies between (which, level after level, is the bilinear
 * blend of the first grid's rays). Every new point of a level depends on the level before
 * only, so a level's points can be computed in any order, on any number of threads.
 *
 * The grid is the image padded to a multiple of the step (plus one): its point (x, y) stands
 * for the image's pixel (min(x, width - 1), min(y, height - 1)).
 */
#pragma once

#include "../HostDevice.h"

#include <glm/glm.hpp>

#include <cstdint>

namespace svx
{

/// The largest first-grid spacing, in pixels.
constexpr int MaxImageStep = 16;

struct ImageSample
{
  glm::vec4 rgba{ 0.0f }; ///< premultiplied
  float hitDepth = -1.0f;
  uint16_t hitCode = 0;
};

struct ImageGrid
{
  int width = 1; ///< the image's
  int height = 1;
  int step = 1; ///< the first level's spacing, a power of two
  int columns = 1;
  int rows = 1;
  float threshold = 0.25f;
  ImageSample* samples = nullptr; ///< columns x rows, x fastest

  SVX_HOSTDEV ImageSample& at(int x, int y) const { return samples[static_cast<size_t>(y) * columns + x]; }
  SVX_HOSTDEV int pixelX(int x) const { return x < width ? x : width - 1; }
  SVX_HOSTDEV int pixelY(int y) const { return y < height ? y : height - 1; }
};

/// The grid of an image sampled from `step` pixels on (the samples are the caller's).
SVX_HOSTDEV inline ImageGrid imageGrid(int width, int height, int step, float threshold)
{
  ImageGrid g;
  g.width = width;
  g.height = height;
  g.step = step;
  g.columns = (width - 1 + step - 1) / step * step + 1;
  g.rows = (height - 1 + step - 1) / step * step + 1;
  g.threshold = threshold;
  return g;
}

/// Whether the corners of the block [x0, x0 + size] x [y0, y0 + size] differ by more than the
/// threshold in some channel.
SVX_HOSTDEV inline bool cornersDisagree(const ImageGrid& g, int x0, int y0, int size)
{
  const glm::vec4 a = g.at(x0, y0).rgba, b = g.at(x0 + size, y0).rgba;
  const glm::vec4 c = g.at(x0, y0 + size).rgba, d = g.at(x0 + size, y0 + size).rgba;
  const glm::vec4 spread = glm::max(glm::max(a, b), glm::max(c, d)) - glm::min(glm::min(a, b), glm::min(c, d));
  return glm::max(glm::max(spread.x, spread.y), glm::max(spread.z, spread.w)) > g.threshold;
}

/// Whether two samples differ by more than the threshold (an edge no block holds: a grid one
/// point wide or high).
SVX_HOSTDEV inline bool samplesDisagree(const ImageGrid& g, const ImageSample& a, const ImageSample& b)
{
  const glm::vec4 spread = glm::abs(a.rgba - b.rgba);
  return glm::max(glm::max(spread.x, spread.y), glm::max(spread.z, spread.w)) > g.threshold;
}

/// Grid point (x, y) at the level of spacing `half` (the level before it: 2 half): nothing if it
/// is not new at this level; else cast(pixelX, pixelY) gives its ray where a block of the level
/// before, that it lies in or on, disagrees, and the mean of the corners it lies between
/// otherwise (the hit of the first of them).
template<class Cast>
SVX_HOSTDEV inline void sampleLevelPoint(const ImageGrid& g, int half, int x, int y, Cast&& cast)
{
  const int size = 2 * half;
  const bool midX = x % size != 0, midY = y % size != 0;
  if (x % half != 0 || y % half != 0 || (!midX && !midY))
  {
    return;
  }
  bool refine = false;
  ImageSample ends[4];
  int count = 0;
  if (midX && midY)
  {
    refine = cornersDisagree(g, x - half, y - half, size);
    ends[0] = g.at(x - half, y - half);
    ends[1] = g.at(x + half, y - half);
    ends[2] = g.at(x - half, y + half);
    ends[3] = g.at(x + half, y + half);
    count = 4;
  }
  else
  {
    // On an edge of the level before: the blocks on either side of it that the grid has.
    const int ax = midX ? half : 0, ay = midY ? half : 0; // from the point to the edge's ends
    ends[0] = g.at(x - ax, y - ay);
    ends[1] = g.at(x + ax, y + ay);
    count = 2;
    bool blocks = false;
    for (int side = -1; side <= 1; side += 2)
    {
      const int bx = midX ? x - half : (side < 0 ? x - size : x);
      const int by = midY ? y - half : (side < 0 ? y - size : y);
      if (bx >= 0 && by >= 0 && bx + size < g.columns && by + size < g.rows)
      {
        blocks = true;
        refine = refine || cornersDisagree(g, bx, by, size);
      }
    }
    refine = refine || (!blocks && samplesDisagree(g, ends[0], ends[1]));
  }
  ImageSample& s = g.at(x, y);
  if (refine)
  {
    s = cast(g.pixelX(x), g.pixelY(y));
    return;
  }
  glm::vec4 sum(0.0f);
  for (int i = 0; i < count; ++i)
  {
    sum += ends[i].rgba;
  }
  s.rgba = sum / static_cast<float>(count);
  s.hitDepth = ends[0].hitDepth;
  s.hitCode = ends[0].hitCode;
}

} // namespace svx
