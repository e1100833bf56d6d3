/**
 * @file StatueScene.h
 * @brief The statue scene (issue 12; the paper's largest test was a labelled volume of
 * voxelized statues): the scanned meshes of ../shared/data standing on a floor, one label each,
 * as a vtkSplitVoxelVoxelizer ready to stream into the converter.
 *
 * The layout: a square floor (label 1, in FloorTiles x FloorTiles boxes), a 32nd of the scene
 * thick; on it a 4 x 4 grid of cells,
 * the statues in the order of statueMeshes() (labels 2, 3, ...), each turned upright, scaled
 * to its height share of the space above the floor (at most 85 % of its cell's width), centred
 * in its cell and standing on the floor. The scene is a cube of `size` voxels per side.
 */
#pragma once

#include "vtkSmartPointer.h"
#include "vtkSplitVoxelVoxelizer.h"

#include <string>
#include <vector>

namespace svxtool
{

struct StatueMesh
{
  std::string file; ///< relative to the meshes folder
  std::string name;
  char up = 'z';     ///< the mesh's up axis: 'y' or 'z'
  double height = 1; ///< share of the height above the floor
};

/// The statues, in label order (label = place + 2).
const std::vector<StatueMesh>& statueMeshes();

/// The floor's boxes, per side: the scene's first FloorTiles^2 input connections.
constexpr int FloorTiles = 4;

/// The input connection of statue `place` (statueMeshes() order).
inline int statueConnection(size_t place)
{
  return FloorTiles * FloorTiles + static_cast<int>(place);
}

/// The scene of `size` voxels per side from the meshes under `meshes` (statueMeshes() files).
/// Throws CommandError when a mesh file is missing or unreadable.
vtkSmartPointer<vtkSplitVoxelVoxelizer> statueScene(const std::string& meshes, int size, int closingRadius);

} // namespace svxtool
