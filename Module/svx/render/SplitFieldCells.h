/**
 * @file SplitFieldCells.h
 * @brief What the smooth field of a split level of intensities (SplitField.h) can do in each
 * cell, worked out once when a brick is loaded: the lowest and highest value it can take there
 * (its own values and those its neighbours can contribute, the sides of a neighbour's plane
 * counted only where they reach the cell), so that rays skip cells and macro cells whose field
 * the transfer function cannot show; and the octants of the cell whose blend meets no plane, where
 * a sample is the blend of the means.
 */
#pragma once

#include "../SplitVoxel.h"
#include "RenderScene.h"

#include <cstdint>

namespace svx
{

/// A slot's cells as the field reads them: `stored` cells per axis from level cell `origin`, of
/// which the level has [first, last); split voxels and their planes as rays test them.
struct StoredSplitCells
{
  const SplitVoxel* cells = nullptr;
  const RayPlane* planes = nullptr;
  Dims stored{ 0 };
  Dims origin{ 0 };
  Dims first{ 0 };
  Dims last{ 0 };
  Dims levelDims{ 0 };
};

/// For each cell of [first, last): ranges[2 i], ranges[2 i + 1], the lowest and highest value
/// the field can take in it, and planeFree[i], bit o set where its octant o (towards +a where bit
/// a of o is set) blends no plane; i indexes the stored cells.
void describeSplitFieldCells(const StoredSplitCells& slot, uint16_t* ranges, uint8_t* planeFree);

} // namespace svx
