#include "SplitFieldCells.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace svx
{

namespace
{
/// A margin on plane tests, so that the sides counted include every side a ray's float test
/// can find.
constexpr float Margin = 1e-4f;

struct Range
{
  uint16_t low = 0xFFFF;
  uint16_t high = 0;
  void add(uint16_t v)
  {
    low = std::min(low, v);
    high = std::max(high, v);
  }
};

/// The sides of a neighbour's plane that reach the home cell, the neighbour `offset` from it:
/// the home cell's centre lies at -offset in the neighbour's frame, and the cell reaches half
/// its extent along the normal either way.
void sidesReached(const RayPlane& plane, const glm::vec3& offset, bool& positive, bool& negative)
{
  const float centre = glm::dot(plane.n, -offset) + plane.offset;
  const float reach = 0.5f * (glm::abs(plane.n.x) + glm::abs(plane.n.y) + glm::abs(plane.n.z)) + Margin;
  positive = centre + reach > 0.0f;
  negative = centre - reach <= 0.0f;
}

/// Adds what a neighbour can contribute to the blend of a material of value `home` in the home
/// cell (SplitField.h, ownValue).
void addNeighbour(const SplitVoxel& v, const RayPlane& plane, const glm::vec3& offset, uint16_t home, Range& range)
{
  if (!v.isSplit() && !v.hasPlane())
  {
    range.add(v.front);
    return;
  }
  bool positive, negative;
  sidesReached(plane, offset, positive, negative);
  if (v.isSplit())
  {
    if (positive)
    {
      range.add(v.front);
    }
    if (negative)
    {
      range.add(v.back);
    }
    return;
  }
  // A kept plane: its cell's own side gives its value, the other side the home value.
  const bool centrePositive = plane.offset > 0.0f;
  if ((positive && centrePositive) || (negative && !centrePositive))
  {
    range.add(v.front);
  }
  if ((positive && !centrePositive) || (negative && centrePositive))
  {
    range.add(home);
  }
}

/// Whether the home cell's plane puts the centre of the neighbour `offset` from it in front.
bool centreInFront(const RayPlane& plane, const glm::vec3& offset)
{
  return glm::dot(plane.n, offset) + plane.offset > 0.0f;
}

/// Per cell of a box (x fastest), what `fold` makes of it and its two neighbours along each
/// axis in turn (those the box has): with min, max or or, over the 3^3 cells around it.
/// `before` is scratch space.
template<class T, class Fold>
void foldAround(std::vector<T>& values, std::vector<T>& before, const Dims& extent, Fold&& fold)
{
  const size_t strides[3] = { 1, static_cast<size_t>(extent.x), static_cast<size_t>(extent.x) * extent.y };
  for (int axis = 0; axis < 3; ++axis)
  {
    const size_t stride = strides[axis];
    const int length = extent[axis];
    before = values;
    size_t i = 0;
    for (int z = 0; z < extent.z; ++z)
      for (int y = 0; y < extent.y; ++y)
        for (int x = 0; x < extent.x; ++x, ++i)
        {
          const int along = axis == 0 ? x : (axis == 1 ? y : z);
          T v = values[i];
          if (along > 0)
          {
            v = fold(v, before[i - stride]);
          }
          if (along + 1 < length)
          {
            v = fold(v, before[i + stride]);
          }
          values[i] = v;
        }
  }
}
} // namespace

void describeSplitFieldCells(const StoredSplitCells& slot, uint16_t* ranges, uint8_t* planeFree)
{
  const auto index = [&](const Dims& c)
  {
    const Dims s = c - slot.origin;
    return linearIndex(slot.stored, s.x, s.y, s.z);
  };
  // Over the box, the 3^3 cells around each: whether any holds a plane, and their values.
  const Dims extent = slot.last - slot.first;
  std::vector<uint8_t> planedAround(voxelCount(extent));
  std::vector<uint16_t> lowAround(planedAround.size()), highAround(planedAround.size());
  // And the values of the cells around that hold no plane, which blend as they are.
  std::vector<uint16_t> plainLow(planedAround.size()), plainHigh(planedAround.size());
  std::vector<uint8_t> planedHere(slot.stored.x * slot.stored.y * static_cast<size_t>(slot.stored.z), 0);
  for (int z = 0, i = 0; z < extent.z; ++z)
    for (int y = 0; y < extent.y; ++y)
      for (int x = 0; x < extent.x; ++x, ++i)
      {
        const size_t h = index(slot.first + Dims(x, y, z));
        const SplitVoxel& v = slot.cells[h];
        planedAround[i] = planedHere[h] = v.isSplit() || v.hasPlane();
        lowAround[i] = std::min(v.front, v.back);
        highAround[i] = std::max(v.front, v.back);
        plainLow[i] = planedHere[h] ? uint16_t(0xFFFF) : v.front;
        plainHigh[i] = planedHere[h] ? uint16_t(0) : v.front;
      }
  std::vector<uint8_t> scratch8;
  std::vector<uint16_t> scratch16;
  const auto low = [](uint16_t a, uint16_t b) { return std::min(a, b); };
  const auto high = [](uint16_t a, uint16_t b) { return std::max(a, b); };
  foldAround(planedAround, scratch8, extent, [](uint8_t a, uint8_t b) { return static_cast<uint8_t>(a | b); });
  foldAround(lowAround, scratch16, extent, low);
  foldAround(highAround, scratch16, extent, high);
  foldAround(plainLow, scratch16, extent, low);
  foldAround(plainHigh, scratch16, extent, high);
  // The 3^3 block's offsets, x fastest, and their steps between stored cells.
  glm::vec3 offsets[27];
  ptrdiff_t steps[27];
  for (int b = 0; b < 27; ++b)
  {
    const Dims d(b % 3 - 1, (b / 3) % 3 - 1, b / 9 - 1);
    offsets[b] = glm::vec3(d);
    steps[b] = (static_cast<ptrdiff_t>(d.z) * slot.stored.y + d.y) * slot.stored.x + d.x;
  }
  // Per octant o of a cell, the 2^3 cells of its block that its blend reads (bits as `planed`).
  uint32_t octantBlocks[8] = {};
  for (int o = 0; o < 8; ++o)
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i2 = 0; i2 < 2; ++i2)
        {
          const int b = ((((o >> 2) & 1) + k) * 3 + (((o >> 1) & 1) + j)) * 3 + ((o & 1) + i2);
          octantBlocks[o] |= 1u << b;
        }
  // Cells whose whole block lies in the level and in [first, last) read it without clamping.
  const Dims innerLo = glm::max(slot.first, Dims(0)) + 1;
  const Dims innerHi = glm::min(slot.last, slot.levelDims) - 2;
  for (int z = slot.first.z, i = 0; z < slot.last.z; ++z)
    for (int y = slot.first.y; y < slot.last.y; ++y)
      for (int x = slot.first.x; x < slot.last.x; ++x, ++i)
      {
        const Dims home(x, y, z);
        const size_t h = index(home);
        if (!planedAround[i])
        {
          // No plane near: the field blends the 3^3 cells' values, every octant the means'.
          ranges[2 * h] = lowAround[i];
          ranges[2 * h + 1] = highAround[i];
          planeFree[h] = 0xFF;
          continue;
        }
        const SplitVoxel& v = slot.cells[h];
        const RayPlane& plane = slot.planes[h];
        const bool homePlaned = v.isSplit() || v.hasPlane();
        Range range;
        range.add(v.front);
        range.add(v.back);
        uint32_t planed = 0; // bit per block cell (x fastest) that holds a plane
        const bool inner = glm::all(glm::greaterThanEqual(home, innerLo)) && glm::all(glm::lessThanEqual(home, innerHi));
        // Around a cell without a kept plane, the neighbours without a plane add their values
        // whichever side of the cell they blend into: those come folded, the others one by one.
        const bool plainOnesFolded = inner && (v.isSplit() || !v.hasPlane());
        if (plainOnesFolded)
        {
          range.low = std::min(range.low, plainLow[i]);
          range.high = std::max(range.high, plainHigh[i]);
        }
        for (int b = 0; b < 27; ++b)
        {
          size_t n;
          glm::vec3 offset = offsets[b];
          if (inner)
          {
            n = static_cast<size_t>(static_cast<ptrdiff_t>(h) + steps[b]);
            if (b == 13 || (plainOnesFolded && !planedHere[n]))
            {
              continue;
            }
          }
          else
          {
            // Clamped at the level's faces as rays read it (and, for the apron's own cells,
            // around which no ray blends, at the slot's).
            const Dims c = glm::clamp(
              glm::clamp(home + Dims(offset), Dims(0), slot.levelDims - 1), slot.first, slot.last - 1);
            if (c == home)
            {
              continue;
            }
            n = index(c);
            offset = glm::vec3(c - home);
          }
          const SplitVoxel& u = slot.cells[n];
          planed |= static_cast<uint32_t>(u.isSplit() || u.hasPlane()) << b;
          uint16_t material = v.front;
          if (v.isSplit())
          {
            // The neighbour blends into the side its centre lies on.
            material = centreInFront(plane, offset) ? v.front : v.back;
          }
          else if (v.hasPlane() && centreInFront(plane, offset) != (plane.offset > 0.0f))
          {
            continue; // beyond the plane the home cell kept: the home value, counted
          }
          addNeighbour(u, slot.planes[n], offset, material, range);
        }
        ranges[2 * h] = range.low;
        ranges[2 * h + 1] = range.high;
        uint8_t bits = 0;
        if (!homePlaned)
        {
          for (int o = 0; o < 8; ++o)
          {
            bits |= static_cast<uint8_t>((planed & octantBlocks[o]) == 0) << o;
          }
        }
        planeFree[h] = bits;
      }
}

} // namespace svx
