/**
 * @file MeshSurfacePlanes.h
 * @brief The planes of split voxels from the meshes that made the labels (issue 12, point 3):
 * at a cell between label a and another, the direction from the nearest point of mesh a to the
 * cell's centre (the distance field's gradient; the triangle's normal on the surface), turned
 * from the back label's voxels towards the front's, and placed to leave each label its voxels'
 * share of the cell, or as the tangent plane there in cells of 2 voxels, too few to place it
 * by. Between two meshes' labels, the later mesh's surface (the later wins where they
 * overlap). Only closed meshes give planes: the boundary of a sealed scan's label runs where
 * the closing filled holes and hollows, not along the scan, and there the fit's planes stay.
 */
#pragma once

#include "../fit/SurfacePlanes.h"
#include "MeshVoxelizer.h"

#include <memory>
#include <vector>

namespace svx::vdb
{

class MeshSurfacePlanes : public SurfacePlanes
{
public:
  /// meshes: those `labels` was made from, in the same order and world coordinates.
  MeshSurfacePlanes(std::shared_ptr<const MeshVoxelizer> labels, const std::vector<TriangleMesh>& meshes);
  ~MeshSurfacePlanes() override;

  std::optional<Plane> plane(const glm::dvec3& corner, double size, double back, double front) const override;

private:
  struct Surface;
  std::shared_ptr<const MeshVoxelizer> Labels;
  std::vector<std::unique_ptr<Surface>> Surfaces; ///< by label
};

} // namespace svx::vdb
