/**
 * @file MacroCells.h
 * @brief What the renderer computes once per level it loads: for empty-space skipping inside a
 * brick, the range of value codes in each macro cell of MacroCellEdge^3 cells (per frame, the
 * macro cells that the transfer function leaves visible); for shading a split level of
 * intensities, its cells' mean values.
 */
#pragma once

#include "../SplitVoxel.h"
#include "../Volume.h"
#include "CutSelection.h"
#include "RenderScene.h"

#include <cstdint>
#include <vector>

namespace svx
{

struct MacroRanges
{
  Dims dims{ 0 }; ///< macro cells per axis
  std::vector<uint16_t> low;
  std::vector<uint16_t> high;
};

/// Ranges of a split level (both values of every cell); `apron` as below (1 for the smooth
/// reconstruction of uniform cells).
MacroRanges macroRanges(const SplitVoxel* cells, const Dims& dims, int apron);

/// Ranges of a value level; `apron` cells around each macro cell count too (1 for trilinear
/// interpolation, which blends a cell with its neighbours).
MacroRanges macroRanges(const uint16_t* cells, const Dims& dims, int apron);

/// The mean value of every cell of a split level (cellMean, SplitField.h).
std::vector<float> cellMeans(const SplitVoxel* cells, const Dims& dims);

/// 1 where some code of the macro cell is visible, else 0.
std::vector<uint8_t> visibleMacroCells(const MacroRanges& ranges, const VisibleCodes& visible);

} // namespace svx
