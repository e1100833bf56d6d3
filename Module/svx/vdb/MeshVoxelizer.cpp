#include "MeshVoxelizer.h"

#include "GridFile.h"
#include "MorphologicalClosing.h"

#include <openvdb/io/Stream.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Dense.h>
#include <openvdb/tools/LevelSetUtil.h>
#include <openvdb/tools/MeshToVolume.h>

#include <algorithm>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace svx::vdb
{

namespace
{
using openvdb::BoolGrid;
using openvdb::Coord;
using openvdb::CoordBBox;

IndexMesh toIndexSpace(const TriangleMesh& mesh, const VoxelGrid& grid, size_t number)
{
  if (mesh.triangles.empty())
  {
    throw std::invalid_argument("mesh " + std::to_string(number + 1) + " has no triangles");
  }
  IndexMesh m;
  m.points.reserve(mesh.points.size());
  for (const glm::vec3& p : mesh.points)
  {
    const glm::dvec3 i = (glm::dvec3(p) - grid.origin) / grid.voxelSize;
    if (!std::isfinite(i.x) || !std::isfinite(i.y) || !std::isfinite(i.z))
    {
      throw std::invalid_argument("mesh " + std::to_string(number + 1) + " has a point that is not finite");
    }
    m.points.emplace_back(static_cast<float>(i.x), static_cast<float>(i.y), static_cast<float>(i.z));
  }
  const int count = static_cast<int>(mesh.points.size());
  m.triangles.reserve(mesh.triangles.size());
  for (const glm::ivec3& t : mesh.triangles)
  {
    if (glm::any(glm::lessThan(t, glm::ivec3(0))) || glm::any(glm::greaterThanEqual(t, glm::ivec3(count))))
    {
      throw std::invalid_argument("mesh " + std::to_string(number + 1) + " has a triangle whose points are not in it");
    }
    m.triangles.emplace_back(static_cast<uint32_t>(t.x), static_cast<uint32_t>(t.y), static_cast<uint32_t>(t.z));
  }
  return m;
}

/// Edges used by one triangle only (degenerate triangles' edges included).
size_t boundaryEdges(const IndexMesh& m)
{
  std::unordered_map<uint64_t, int> uses;
  uses.reserve(m.triangles.size() * 2);
  for (const openvdb::Vec3I& t : m.triangles)
  {
    for (int e = 0; e < 3; ++e)
    {
      const uint64_t a = t[e], b = t[(e + 1) % 3];
      ++uses[std::min(a, b) << 32 | std::max(a, b)];
    }
  }
  return static_cast<size_t>(std::count_if(uses.begin(), uses.end(), [](const auto& u) { return u.second == 1; }));
}

} // namespace

struct MeshVoxelizer::Masks
{
  std::vector<BoolGrid::Ptr> masks;
  std::vector<CoordBBox> boxes;
};

namespace
{
/// The level sets and shells that made a mask were millions of small nodes, and the masks' own
/// nodes lie scattered among the holes they left, which keeps every page of that peak resident
/// (the statue scene at 2048 voxels: 1.5 GB through the whole conversion, for 0.1 GB of masks).
/// The masks go out to bytes, the heap is handed back, and they come back packed.
void compactMasks(std::vector<BoolGrid::Ptr>& masks)
{
  std::stringstream bytes;
  {
    openvdb::GridPtrVec grids(masks.begin(), masks.end());
    openvdb::io::Stream(static_cast<std::ostream&>(bytes)).write(grids);
  }
  const size_t count = masks.size();
  masks.clear();
#ifdef __GLIBC__
  malloc_trim(0);
#endif
  openvdb::io::Stream in(static_cast<std::istream&>(bytes));
  const openvdb::GridPtrVecPtr grids = in.getGrids();
  for (size_t i = 0; i < count; ++i)
  {
    masks.push_back(openvdb::gridPtrCast<BoolGrid>((*grids)[i]));
  }
}
} // namespace

MeshVoxelizer::MeshVoxelizer(
  const std::vector<TriangleMesh>& meshes, const VoxelGrid& grid, const VoxelizeOptions& options)
  : MeshVoxelizer(
      meshes.size(), [&](size_t i) { return meshes[i]; }, grid, options)
{
}

MeshVoxelizer::MeshVoxelizer(size_t count, const std::function<TriangleMesh(size_t)>& meshAt, const VoxelGrid& grid,
  const VoxelizeOptions& options)
  : Grid(grid)
  , Interiors(std::make_unique<Masks>())
{
  if (grid.dims.x < 1 || grid.dims.y < 1 || grid.dims.z < 1 || !(grid.voxelSize > 0.0))
  {
    throw std::invalid_argument("a voxel grid needs at least one voxel and a positive voxel size");
  }
  if (options.labels.empty())
  {
    if (count > 65535)
    {
      throw std::invalid_argument("at most 65535 meshes (one label each)");
    }
    for (size_t i = 0; i < count; ++i)
    {
      Labels.push_back(static_cast<uint16_t>(i + 1));
    }
  }
  else if (options.labels.size() != count ||
    std::find(options.labels.begin(), options.labels.end(), uint16_t(0)) != options.labels.end())
  {
    throw std::invalid_argument("one label from 1 to 65535 per mesh: " + std::to_string(options.labels.size()) +
      " labels for " + std::to_string(count) + " meshes, or a label 0 (outside every mesh)");
  }
  else
  {
    Labels = options.labels;
  }
  initializeOpenVdb();
  const openvdb::math::Transform::Ptr xform = openvdb::math::Transform::createLinearTransform(1.0);
  const CoordBBox inGrid(Coord(0), Coord(grid.dims.x - 1, grid.dims.y - 1, grid.dims.z - 1));
  for (size_t i = 0; i < count; ++i)
  {
    const IndexMesh m = toIndexSpace(meshAt(i), grid, i);
    MeshReport report;
    report.boundaryEdges = boundaryEdges(m);
    BoolGrid::Ptr mask;
    if (report.boundaryEdges == 0)
    {
      report.closed = true;
      const openvdb::FloatGrid::Ptr sdf =
        openvdb::tools::meshToLevelSet<openvdb::FloatGrid>(*xform, m.points, m.triangles, 2.0f);
      mask = openvdb::tools::sdfInteriorMask(*sdf);
    }
    else
    {
      mask = closeMorphologically(m, options.closingRadius, options.fullResolutionClosing, report);
    }
    mask->clip(inGrid);
    // Labels are read as values: true where active, false elsewhere (set operations leave
    // inactive voxels holding true).
    mask = BoolGrid::create(std::make_shared<openvdb::BoolTree>(mask->tree(), false, true, openvdb::TopologyCopy()));
    report.voxels = static_cast<size_t>(mask->tree().activeVoxelCount());
    Interiors->boxes.push_back(mask->evalActiveVoxelBoundingBox());
    Interiors->masks.push_back(mask);
    Reports.push_back(report);
    // After each mesh: its level set or shells go back to the system before the next one's.
    compactMasks(Interiors->masks);
  }
}

MeshVoxelizer::~MeshVoxelizer() = default;

size_t MeshVoxelizer::memoryBytes() const
{
  size_t bytes = 0;
  for (const BoolGrid::Ptr& m : Interiors->masks)
  {
    bytes += static_cast<size_t>(m->memUsage());
  }
  return bytes;
}

void MeshVoxelizer::labelSlab(int z0, int z1, uint16_t* out) const
{
  if (z0 < 0 || z1 > Grid.dims.z || z1 < z0)
  {
    throw std::out_of_range("MeshVoxelizer::labelSlab: slices outside the grid");
  }
  if (z1 > z0)
  {
    labelBox(glm::ivec3(0, 0, z0), glm::ivec3(Grid.dims.x, Grid.dims.y, z1), out);
  }
}

void MeshVoxelizer::labelBox(const glm::ivec3& lo, const glm::ivec3& hi, uint16_t* out) const
{
  if (glm::any(glm::lessThan(lo, glm::ivec3(0))) || glm::any(glm::greaterThan(hi, Grid.dims)) ||
    glm::any(glm::greaterThanEqual(lo, hi)))
  {
    throw std::out_of_range("MeshVoxelizer::labelBox: a box outside the grid");
  }
  const size_t sx = static_cast<size_t>(hi.x - lo.x), sy = static_cast<size_t>(hi.y - lo.y);
  std::fill(out, out + sx * sy * static_cast<size_t>(hi.z - lo.z), uint16_t(0));
  const CoordBBox asked(Coord(lo.x, lo.y, lo.z), Coord(hi.x - 1, hi.y - 1, hi.z - 1));
  for (size_t i = 0; i < Interiors->masks.size(); ++i)
  {
    CoordBBox box = Interiors->boxes[i];
    box.intersect(asked);
    if (box.empty())
    {
      continue;
    }
    openvdb::tools::Dense<bool, openvdb::tools::LayoutXYZ> dense(box, false);
    openvdb::tools::copyToDense(*Interiors->masks[i], dense);
    const uint16_t label = Labels[i];
    const Coord b0 = box.min(), b1 = box.max();
    for (int z = b0.z(); z <= b1.z(); ++z)
      for (int y = b0.y(); y <= b1.y(); ++y)
      {
        uint16_t* row = out + (static_cast<size_t>(z - lo.z) * sy + static_cast<size_t>(y - lo.y)) * sx;
        for (int x = b0.x(); x <= b1.x(); ++x)
        {
          if (dense.getValue(Coord(x, y, z)))
          {
            row[x - lo.x] = label;
          }
        }
      }
  }
}

void MeshVoxelizer::writeVdb(const std::string& path) const
{
  openvdb::Int32Grid::Ptr labels = openvdb::Int32Grid::create(0);
  labels->setName("labels");
  labels->setTransform(openvdb::math::Transform::createLinearTransform(Grid.voxelSize));
  labels->transform().postTranslate(openvdb::Vec3d(Grid.origin.x, Grid.origin.y, Grid.origin.z));
  auto to = labels->getAccessor();
  for (size_t i = 0; i < Interiors->masks.size(); ++i)
  {
    const int label = Labels[i];
    for (auto it = Interiors->masks[i]->cbeginValueOn(); it; ++it)
    {
      if (it.isVoxelValue())
      {
        to.setValueOn(it.getCoord(), label);
      }
      else
      {
        labels->tree().sparseFill(it.getBoundingBox(), label, true); // a tile: later meshes win too
        to.clear();
      }
    }
  }
  labels->tree().prune();
  recordBox(*labels, Grid.dims);
  writeGridsAtomically(path, { labels });
}

} // namespace svx::vdb
