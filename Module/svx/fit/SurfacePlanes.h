/**
 * @file SurfacePlanes.h
 * @brief Planes from the surface itself (issue 12, point 3, beyond the paper): where labels
 * come from surfaces (meshes voxelized), the surface knows where the boundary between two
 * labels runs better than their barycentres in a cell do, and can give each split voxel its
 * plane. The labels of every cell stay those the fit chose; only the plane between them is
 * replaced, where the surface gives one.
 */
#pragma once

#include "../encoding/PlaneCode.h"

#include <glm/glm.hpp>

#include <optional>

namespace svx
{

class SurfacePlanes
{
public:
  virtual ~SurfacePlanes() = default;

  /// The boundary between label values `back` and `front` in the cell whose lowest corner is
  /// `corner` and whose edge is `size` (input-voxel units: voxel v spans [v, v + 1)), as a plane
  /// in the cell's local frame (n . (x - 0.5) + d = 0, x in [0, 1]^3, n of unit length) with
  /// front on its positive side; nothing where the surface does not say. Called from several
  /// threads at once.
  virtual std::optional<Plane> plane(const glm::dvec3& corner, double size, double back, double front) const = 0;
};

} // namespace svx
