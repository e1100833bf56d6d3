#include "SplitFieldCells.h"

#include <glm/glm.hpp>

#include <algorithm>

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
} // namespace

void describeSplitFieldCells(const StoredSplitCells& slot, uint16_t* ranges, uint8_t* planeFree)
{
  const auto index = [&](const Dims& c)
  {
    const Dims s = c - slot.origin;
    return linearIndex(slot.stored, s.x, s.y, s.z);
  };
  for (int z = slot.first.z; z < slot.last.z; ++z)
    for (int y = slot.first.y; y < slot.last.y; ++y)
      for (int x = slot.first.x; x < slot.last.x; ++x)
      {
        const Dims home(x, y, z);
        const size_t h = index(home);
        const SplitVoxel& v = slot.cells[h];
        const RayPlane& plane = slot.planes[h];
        const bool homePlaned = v.isSplit() || v.hasPlane();
        Range range;
        range.add(v.front);
        range.add(v.back);
        uint32_t planed = 0; // bit per block cell (x fastest) that holds a plane
        for (int k = 0; k < 3; ++k)
          for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 3; ++i)
            {
              // Clamped at the level's faces as rays read it (and, for the apron's own cells,
              // around which no ray blends, at the slot's).
              const Dims c =
                glm::clamp(glm::clamp(home + Dims(i - 1, j - 1, k - 1), Dims(0), slot.levelDims - 1), slot.first,
                  slot.last - 1);
              if (c == home)
              {
                continue;
              }
              const size_t n = index(c);
              const SplitVoxel& u = slot.cells[n];
              planed |= static_cast<uint32_t>(u.isSplit() || u.hasPlane()) << ((k * 3 + j) * 3 + i);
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
                for (int i = 0; i < 2; ++i)
                {
                  const int b = ((((o >> 2) & 1) + k) * 3 + (((o >> 1) & 1) + j)) * 3 + ((o & 1) + i);
                  free = free && !((planed >> b) & 1u);
                }
            bits |= static_cast<uint8_t>(free) << o;
          }
        }
        planeFree[h] = bits;
      }
}

} // namespace svx
