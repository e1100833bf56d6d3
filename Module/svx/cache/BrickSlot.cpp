#include "BrickSlot.h"

#include "../render/SplitField.h"
#include "../render/SplitFieldCells.h"

#include <algorithm>
#include <cstring>

namespace svx
{

namespace
{
size_t aligned(size_t bytes, size_t to)
{
  return (bytes + to - 1) / to * to;
}

size_t cellSize(Representation representation)
{
  return representation == Representation::Split ? sizeof(SplitVoxel) : sizeof(uint16_t);
}

uint16_t* ranges(const SlotLayout& layout, uint8_t* slot, int macroApron, int high)
{
  return reinterpret_cast<uint16_t*>(slot + layout.rangesOffset) +
    static_cast<size_t>(macroApron * 2 + high) * layout.macroCount();
}

/// The smallest and largest code of a stored cell.
void codesOf(const SlotLayout& layout, const uint8_t* cells, size_t i, uint16_t& lo, uint16_t& hi)
{
  if (layout.representation == Representation::Split)
  {
    const SplitVoxel& v = reinterpret_cast<const SplitVoxel*>(cells)[i];
    lo = std::min(v.front, v.back);
    hi = std::max(v.front, v.back);
    return;
  }
  lo = hi = reinterpret_cast<const uint16_t*>(cells)[i];
}

/// The smallest and largest code of each cell of a box, x fastest.
struct CellRanges
{
  explicit CellRanges(size_t n)
    : low(n)
    , high(n)
  {
  }
  std::vector<uint16_t> low;
  std::vector<uint16_t> high;
};

/// Each cell's range widened by those of its two neighbours along `axis` that the box holds.
void dilateAlong(CellRanges& cells, const Dims& extent, int axis)
{
  const size_t stride =
    axis == 0 ? 1 : (axis == 1 ? static_cast<size_t>(extent.x) : static_cast<size_t>(extent.x) * extent.y);
  const size_t length = static_cast<size_t>(extent[axis]);
  const CellRanges before = cells;
  // Runs of `stride` cells, one per step along the axis, `length` steps a block.
  for (size_t block = 0; block < cells.low.size(); block += stride * length)
    for (size_t along = 0; along < length; ++along)
    {
      const size_t run = block + along * stride;
      if (along > 0)
      {
        for (size_t i = run; i < run + stride; ++i)
        {
          cells.low[i] = std::min(cells.low[i], before.low[i - stride]);
          cells.high[i] = std::max(cells.high[i], before.high[i - stride]);
        }
      }
      if (along + 1 < length)
      {
        for (size_t i = run; i < run + stride; ++i)
        {
          cells.low[i] = std::min(cells.low[i], before.low[i + stride]);
          cells.high[i] = std::max(cells.high[i], before.high[i + stride]);
        }
      }
    }
}

/// Folds the ranges of the box's cells (whose first is `first`) into the macro cells of the
/// slot that hold them; empty macro cells keep low > high.
void foldIntoMacroCells(const SlotLayout& layout, const CellRanges& cells, const Dims& first, const Dims& extent,
  const Dims& macroFirst, uint16_t* low, uint16_t* high)
{
  const Dims macroDims(layout.macroCells);
  std::fill(low, low + layout.macroCount(), uint16_t(0xFFFF));
  std::fill(high, high + layout.macroCount(), uint16_t(0));
  size_t i = 0;
  for (int z = 0; z < extent.z; ++z)
    for (int y = 0; y < extent.y; ++y)
    {
      const Dims rowMacro = Dims(first.x, first.y + y, first.z + z) / MacroCellEdge - macroFirst;
      const bool rowInside = rowMacro.y >= 0 && rowMacro.y < macroDims.y && rowMacro.z >= 0 && rowMacro.z < macroDims.z;
      for (int x = 0; x < extent.x; ++x, ++i)
      {
        const int mx = (first.x + x) / MacroCellEdge - macroFirst.x;
        if (!rowInside || mx < 0 || mx >= macroDims.x)
        {
          continue;
        }
        const size_t m = linearIndex(macroDims, mx, rowMacro.y, rowMacro.z);
        low[m] = std::min(low[m], cells.low[i]);
        high[m] = std::max(high[m], cells.high[i]);
      }
    }
}
} // namespace

SlotPoolView SlotLayout::view(const uint8_t* poolBytes, int macroApron) const
{
  SlotPoolView v;
  v.bytes = poolBytes;
  v.slotBytes = bytes;
  v.meansOffset = meansOffset;
  v.planesOffset = planesOffset;
  v.fieldRangesOffset = fieldRangesOffset;
  v.planeFreeOffset = planeFreeOffset;
  v.visibleOffset = visibleOffsetFor(macroApron);
  v.stored = stored;
  v.apron = SlotApron;
  v.macroCells = macroCells;
  return v;
}

SlotLayout slotLayout(Representation representation, int brickSize, bool means)
{
  SlotLayout l;
  l.representation = representation;
  l.brickSize = brickSize;
  l.stored = brickSize + 2 * SlotApron;
  // Macro cells are aligned on the level's grid: a brick that is no multiple of their edge
  // straddles one more on each side.
  l.macroCells = brickSize % MacroCellEdge == 0 ? brickSize / MacroCellEdge : brickSize / MacroCellEdge + 2;
  l.cellBytes = l.storedCells() * cellSize(representation);
  size_t offset = aligned(l.cellBytes, 16);
  if (means && representation == Representation::Split)
  {
    l.meansOffset = offset;
    offset = aligned(offset + l.storedCells() * sizeof(float), 16);
    l.planesOffset = offset;
    offset = aligned(offset + l.storedCells() * sizeof(RayPlane), 16);
    l.fieldRangesOffset = offset;
    offset = aligned(offset + l.storedCells() * 2 * sizeof(uint16_t), 16);
    l.planeFreeOffset = offset;
    offset = aligned(offset + l.storedCells(), 16);
  }
  l.rangesOffset = offset;
  offset += 2 * 2 * l.macroCount() * sizeof(uint16_t);
  l.visibleOffset = offset;
  offset += 2 * l.macroCount();
  l.bytes = aligned(offset, 64);
  return l;
}

void fillSlot(const SlotLayout& layout, const Dims& levelDims, const Dims& coord,
  const std::function<const DecodedBrick&(const Dims&)>& brickAt, uint8_t* slot)
{
  const int b = layout.brickSize;
  const size_t size = cellSize(layout.representation);
  const Dims stored(layout.stored);
  const Dims origin = slotOrigin(coord, b);
  const Dims grid = blockGridDims(levelDims, b);
  std::memset(slot, 0, layout.bytes);
  // The stored cells that the level has: the brick and its neighbours' faces.
  const Dims first = glm::max(origin, Dims(0));
  const Dims last = glm::min(origin + stored, levelDims);
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
      {
        const Dims neighbour = coord + Dims(dx, dy, dz);
        if (glm::any(glm::lessThan(neighbour, Dims(0))) || glm::any(glm::greaterThanEqual(neighbour, grid)))
        {
          continue;
        }
        const Dims lo = glm::max(neighbour * b, first);
        const Dims hi = glm::min(glm::min(neighbour * b + b, levelDims), last);
        if (glm::any(glm::lessThanEqual(hi, lo)))
        {
          continue;
        }
        const DecodedBrick& brick = brickAt(neighbour);
        const Dims extent = brick.hi - brick.lo;
        const size_t row = static_cast<size_t>(hi.x - lo.x) * size;
        for (int z = lo.z; z < hi.z; ++z)
          for (int y = lo.y; y < hi.y; ++y)
          {
            const Dims from = Dims(lo.x, y, z) - brick.lo;
            const Dims to = Dims(lo.x, y, z) - origin;
            std::memcpy(slot + linearIndex(stored, to.x, to.y, to.z) * size,
              brick.bytes() + linearIndex(extent, from.x, from.y, from.z) * size, row);
          }
      }
  if (layout.meansOffset)
  {
    const SplitVoxel* cells = reinterpret_cast<const SplitVoxel*>(slot);
    float* means = reinterpret_cast<float*>(slot + layout.meansOffset);
    RayPlane* planes = reinterpret_cast<RayPlane*>(slot + layout.planesOffset);
    for (size_t i = 0; i < layout.storedCells(); ++i)
    {
      means[i] = raycast::cellMean(cells[i]);
      planes[i] = raycast::rayPlane(cells[i]);
    }
    const StoredSplitCells split{ cells, planes, stored, origin, first, last, levelDims };
    describeSplitFieldCells(split, reinterpret_cast<uint16_t*>(slot + layout.fieldRangesOffset),
      slot + layout.planeFreeOffset);
  }
  // Macro ranges: every cell's codes folded into the macro cells within `apron` cells of it
  // (clamped at the level's faces), here those of the brick. With one cell of apron, that is
  // each macro cell's own cells, each holding the range of what rays can draw in it: the field's
  // (split levels of intensities) or the 3^3 cells around it (dilated one axis at a time).
  const Dims extent = last - first;
  CellRanges cells(voxelCount(extent));
  const uint16_t* field = reinterpret_cast<const uint16_t*>(slot + layout.fieldRangesOffset);
  for (int pass = 0; pass < 2; ++pass)
  {
    for (int z = first.z; z < last.z; ++z)
      for (int y = first.y; y < last.y; ++y)
        for (int x = first.x; x < last.x; ++x)
        {
          const Dims s = Dims(x, y, z) - origin;
          const size_t i = linearIndex(extent, x - first.x, y - first.y, z - first.z);
          const size_t at = linearIndex(stored, s.x, s.y, s.z);
          if (pass == 0 || !layout.fieldRangesOffset)
          {
            codesOf(layout, slot, at, cells.low[i], cells.high[i]);
          }
          else
          {
            cells.low[i] = field[2 * at];
            cells.high[i] = field[2 * at + 1];
          }
        }
    if (pass == 1 && !layout.fieldRangesOffset)
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        dilateAlong(cells, extent, axis);
      }
    }
    foldIntoMacroCells(layout, cells, first, extent, (origin + SlotApron) / MacroCellEdge,
      ranges(layout, slot, pass, 0), ranges(layout, slot, pass, 1));
  }
}

void updateVisibility(const SlotLayout& layout, const VisibleCodes& visible, uint8_t* slot)
{
  for (int apron = 0; apron <= 1; ++apron)
  {
    const uint16_t* low = ranges(layout, slot, apron, 0);
    const uint16_t* high = ranges(layout, slot, apron, 1);
    uint8_t* out = slot + layout.visibleOffsetFor(apron);
    for (size_t m = 0; m < layout.macroCount(); ++m)
    {
      out[m] = low[m] <= high[m] && visible.any(low[m], high[m]) ? 1 : 0;
    }
  }
}

} // namespace svx
