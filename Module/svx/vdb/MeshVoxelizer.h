/**
 * @file MeshVoxelizer.h
 * @brief Triangle meshes into a label volume through OpenVDB (issue 12), a slab at a time: each
 * mesh becomes a sparse interior mask once (memory grows with the surfaces, not the volume),
 * and any run of slices is labelled from the masks on demand, so that a scene far too large to
 * exist densely streams into the converter.
 *
 * A closed mesh (every edge shared by two triangles) is classified exactly: OpenVDB's signed
 * distance (mesh to level set), inside where negative. A mesh with holes (scans) is closed
 * morphologically first (a closing by a ball of `closingRadius` voxels): the voxels nearer its
 * surface than the radius form a shell that seals every hole narrower than twice the radius;
 * the region the shell encloses, less what lies within the radius of the outside, is the
 * interior. Thin parts keep their thickness; concavities narrower than twice the radius (and
 * the holes) are filled. A radius above `fullResolutionClosing` is closed on a coarser grid,
 * the surface kept to the voxel (MorphologicalClosing.h): memory grows with the surface. A
 * mesh whose holes are wider cannot be closed: only its surface is labelled (the voxels it
 * passes through), and its report says so. Where meshes overlap, the later one wins.
 */
#pragma once

#include "../Volume.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace svx::vdb
{

/// Points in world coordinates; triangles as indices into them.
struct TriangleMesh
{
  std::vector<glm::vec3> points;
  std::vector<glm::ivec3> triangles;
};

/// The voxels to label: voxel i has its centre at origin + i * voxelSize.
struct VoxelGrid
{
  glm::dvec3 origin{ 0.0 };
  double voxelSize = 1.0;
  Dims dims{ 0 };
};

struct VoxelizeOptions
{
  /// Voxels: holes narrower than twice this are sealed.
  int closingRadius = 4;
  /// Voxels: a larger closing radius is closed on a grid coarser by ceil(closingRadius / this),
  /// the surface kept at full resolution.
  int fullResolutionClosing = 12;
  /// labels[i] for mesh i, 1 .. 65535; empty: i + 1. Meshes may share a label (a large mesh in
  /// pieces, each voxelized alone: OpenVDB's level set of a surface costs memory by its area).
  std::vector<uint16_t> labels;
};

/// What became of one mesh.
struct MeshReport
{
  size_t boundaryEdges = 0; ///< edges with one triangle (0: closed)
  bool closed = false;      ///< classified by its signed distance
  bool sealed = false;      ///< had holes, closed morphologically
  bool surfaceOnly = false; ///< had holes too wide to seal: only its surface is labelled
  size_t voxels = 0;        ///< inside the grid, before overlaps
};

class MeshVoxelizer
{
public:
  /// meshes[i] gets label i + 1, or options.labels[i]. Throws std::invalid_argument on an empty
  /// grid, a mesh without triangles, a triangle whose indices are out of range, or labels that
  /// are not one per mesh or include 0.
  MeshVoxelizer(const std::vector<TriangleMesh>& meshes, const VoxelGrid& grid, const VoxelizeOptions& options = {});
  /// The same, with the meshes made one at a time by meshAt(0 .. count - 1): only one mesh's
  /// triangles exist at a time beside the masks.
  MeshVoxelizer(size_t count, const std::function<TriangleMesh(size_t)>& meshAt, const VoxelGrid& grid,
    const VoxelizeOptions& options = {});
  ~MeshVoxelizer();
  MeshVoxelizer(const MeshVoxelizer&) = delete;
  MeshVoxelizer& operator=(const MeshVoxelizer&) = delete;

  const VoxelGrid& grid() const { return Grid; }
  const std::vector<MeshReport>& reports() const { return Reports; }
  /// The label of mesh i.
  uint16_t label(size_t mesh) const { return Labels[mesh]; }
  /// Bytes the masks take.
  size_t memoryBytes() const;

  /// Labels of the slices [z0, z1), x fastest (dims.x * dims.y * (z1 - z0) values); 0 outside
  /// every mesh. Safe to call from several threads.
  void labelSlab(int z0, int z1, uint16_t* out) const;
  /// The same for the voxels [lo, hi) of the grid.
  void labelBox(const glm::ivec3& lo, const glm::ivec3& hi, uint16_t* out) const;

  /// Writes the labels as an OpenVDB file (one Int32 grid named "labels", background 0,
  /// constant regions as tiles, zip-compressed): the sparse form VFX tools read. Throws
  /// VdbError (VdbFile.h) when the file cannot be written.
  void writeVdb(const std::string& path) const;

private:
  struct Masks;
  VoxelGrid Grid;
  std::vector<MeshReport> Reports;
  std::vector<uint16_t> Labels;
  std::unique_ptr<Masks> Interiors;
};

} // namespace svx::vdb
