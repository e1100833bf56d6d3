/**
 * @file MorphologicalClosing.h
 * @brief The interior of a triangle mesh with holes, by a morphological closing (private to
 * MeshVoxelizer: it includes OpenVDB).
 *
 * The closing by a ball of `radius` voxels: the voxels nearer the surface than the radius form
 * a shell that seals every hole narrower than twice the radius; the region the shell encloses,
 * less what lies within the radius of the outside, is the interior. Thin parts keep their
 * thickness; concavities narrower than twice the radius (and the holes) are filled.
 *
 * The shell is as thick as the radius, and the radius grows with the resolution (the holes
 * are a size in the world): closed at full resolution, the shell would grow with the volume.
 * A radius above `fullResolutionRadius` is closed on a grid coarser by f = ceil(radius /
 * fullResolutionRadius), which decides what is sealed and where the holes' lids lie (to the
 * coarse voxel). At full resolution only a band of 2 f + 2 voxels about the surface is kept:
 * its voxels take the side of the surface they are on, from the coarse closing beyond the band,
 * spread through the band without crossing the surface, and from the closing at
 * `fullResolutionRadius` (which keeps parts too thin for the coarse grid). The surface stays
 * where the mesh is, to the voxel; memory grows with the surface.
 */
#pragma once

#include "MeshVoxelizer.h"

#include <openvdb/openvdb.h>

#include <vector>

namespace svx::vdb
{

/// A mesh in a grid's index space (voxel centres at integers), as OpenVDB takes it.
struct IndexMesh
{
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> triangles;
};

/// The interior of the closing, or, where the holes are too wide to seal, the voxels the
/// surface passes through (report.surfaceOnly); report.sealed otherwise.
openvdb::BoolGrid::Ptr closeMorphologically(
  const IndexMesh& mesh, int radius, int fullResolutionRadius, MeshReport& report);

} // namespace svx::vdb
