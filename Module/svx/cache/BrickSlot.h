/**
 * @file BrickSlot.h
 * @brief What one slot of the brick pool holds, and how a loaded brick fills it. A slot stores
 * the brick's cells and an apron of SlotApron cells from its neighbours of the same level, so
 * that rays read the 3^3 cells around any cell of the brick (the smooth field, gradients,
 * trilinear samples) from the slot alone; for split levels of intensities, per stored cell its
 * mean value, its plane as rays test it, the range of codes its smooth field can take and which
 * of its octants blend no plane (SplitFieldCells.h); per macro cell of the brick, its code range and whether the transfer function
 * shows any of it, without and with one cell of apron. Everything is bytes at fixed offsets, so
 * the slots can be copied to a device as they are.
 */
#pragma once

#include "../octree/LevelLayout.h"
#include "../render/CutSelection.h"
#include "../render/RenderScene.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace svx
{

/// Cells of apron around a brick in its slot.
constexpr int SlotApron = 1;

struct SlotLayout
{
  Representation representation = Representation::Split;
  int brickSize = 0;
  int stored = 0;     ///< cells per axis: brickSize + 2 SlotApron
  int macroCells = 0; ///< macro cells per axis covering a brick
  size_t cellBytes = 0;
  size_t meansOffset = 0; ///< 0 when the slot holds no means (nor the two arrays below)
  size_t planesOffset = 0; ///< per stored cell: its RayPlane
  size_t fieldRangesOffset = 0; ///< per stored cell: the low and high code its field can take
  size_t planeFreeOffset = 0; ///< per stored cell: bit o set where its octant o blends no plane
  size_t rangesOffset = 0; ///< per macro apron (0, 1): low codes, then high codes
  size_t visibleOffset = 0; ///< per macro apron (0, 1): 1 where visible
  size_t bytes = 0;

  size_t storedCells() const { return static_cast<size_t>(stored) * stored * stored; }
  size_t macroCount() const { return static_cast<size_t>(macroCells) * macroCells * macroCells; }
  size_t visibleOffsetFor(int macroApron) const { return visibleOffset + static_cast<size_t>(macroApron) * macroCount(); }
  /// The view rays read the slots through.
  SlotPoolView view(const uint8_t* poolBytes, int macroApron) const;
};

/// The layout of a representation's slots; means for split levels of intensities.
SlotLayout slotLayout(Representation representation, int brickSize, bool means);

/// The level cell a brick's slot starts at (its first cell less the apron).
inline Dims slotOrigin(const Dims& brick, int brickSize)
{
  return brick * brickSize - SlotApron;
}

/// A decoded brick: its cells x fastest over brickBox(level dims, brickSize, coord), as
/// BrickReader gives them (split voxels or value codes).
struct DecodedBrick
{
  Dims lo{ 0 };
  Dims hi{ 0 };
  std::vector<SplitVoxel> split;
  std::vector<uint16_t> values;

  const uint8_t* bytes() const
  {
    return split.empty() ? reinterpret_cast<const uint8_t*>(values.data()) : reinterpret_cast<const uint8_t*>(split.data());
  }
  size_t byteCount() const { return split.size() * sizeof(SplitVoxel) + values.size() * sizeof(uint16_t); }
};

/// Fills a slot (layout.bytes bytes) with brick `coord` of a level of `levelDims` cells: its
/// cells and apron, from `brickAt` (which gives any brick of the same level), the means and
/// the macro ranges. The visibility is left to updateVisibility.
void fillSlot(const SlotLayout& layout, const Dims& levelDims, const Dims& coord,
  const std::function<const DecodedBrick&(const Dims&)>& brickAt, uint8_t* slot);

/// Recomputes a slot's macro visibility for a transfer function.
void updateVisibility(const SlotLayout& layout, const VisibleCodes& visible, uint8_t* slot);

} // namespace svx
