/**
 * @file PlaneNormalError.h
 * @brief How far split voxels' planes turn from the surfaces they stand for: at a sample of
 * the split voxels of each level of a store made from meshes, the angle between the plane's
 * normal and the normal of the nearest mesh triangle (issue 12, point 3).
 */
#pragma once

#include "vtkSplitVoxelVoxelizer.h"

#include <nlohmann/json.hpp>

#include <string>

namespace svxtool
{

/// Per split level of `store` (converted from `scene`'s labels): the split voxels sampled
/// (those within half a cell's diagonal of a mesh), and the mean, median and 95th percentile
/// of the angle in degrees between plane and triangle (unoriented: planes face either way).
nlohmann::json planeNormalError(const std::string& store, vtkSplitVoxelVoxelizer* scene, size_t samplesPerLevel);

} // namespace svxtool
