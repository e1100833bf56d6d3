#include "SplitFieldCells.h"

#include <glm/glm.hpp>

#include <algorithm>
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
template<class T, class Fold>
void foldAround(std::vector<T>& values, const Dims& extent, Fold&& fold)
{
  for (int axis = 0; axis < 3; ++axis)
  {
    const size_t stride =
      axis == 0 ? 1 : (axis == 1 ? static_cast<size_t>(extent.x) : static_cast<size_t>(extent.x) * extent.y);
    const size_t length = static_cast<size_t>(extent[axis]);
    const std::vector<T> before = values;
    for (size_t i = 0; i < values.size(); ++i)
    {
      const size_t along = (i / stride) % length;
      if (along > 0)
      {
        values[i] = fold(values[i], before[i - stride]);
      }
      if (along + 1 < length)
      {
        values[i] = fold(values[i], before[i + stride]);
      }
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
  for (int z = 0, i = 0; z < extent.z; ++z)
    for (int y = 0; y < extent.y; ++y)
      for (int x = 0; x < extent.x; ++x, ++i)
      {
        const SplitVoxel& v = slot.cells[index(slot.first + Dims(x, y, z))];
        planedAround[i] = v.isSplit() || v.hasPlane();
        lowAround[i] = std::min(v.front, v.back);
        highAround[i] = std::max(v.front, v.back);
      }
  foldAround(planedAround, extent, [](uint8_t a, uint8_t b) { return static_cast<uint8_t>(a | b); });
  foldAround(lowAround, extent, [](uint16_t a, uint16_t b) { return std::min(a, b); });
  foldAround(highAround, extent, [](uint16_t a, uint16_t b) { return std::max(a, b); });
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
        for (int k = 0; k < 3; ++k)
          for (int j = 0; j < 3; ++j)
            for (int i3 = 0; i3 < 3; ++i3)
            {
              // Clamped at the level's faces as rays read it (and, for the apron's own cells,
              // around which no ray blends, at the slot's).
              const Dims c =
                glm::clamp(glm::clamp(home + Dims(i3 - 1, j - 1, k - 1), Dims(0), slot.levelDims - 1), slot.first,
                  slot.last - 1);
              if (c == home)
              {
                continue;
              }
              const size_t n = index(c);
              const SplitVoxel& u = slot.cells[n];
              planed |= static_cast<uint32_t>(u.isSplit() || u.hasPlane()) << ((k * 3 + j) * 3 + i3);
              const glm::vec3 offset(c - home);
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
            bool free = true;
            for (int k = 0; k < 2; ++k)
              for (int j = 0; j < 2; ++j)
                for (int i2 = 0; i2 < 2; ++i2)
                {
                  const int b = ((((o >> 2) & 1) + k) * 3 + (((o >> 1) & 1) + j)) * 3 + ((o & 1) + i2);
                  free = free && !((planed >> b) & 1u);
                }
            bits |= static_cast<uint8_t>(free) << o;
          }
        }
        planeFree[h] = bits;
      }
}

} // namespace svx
