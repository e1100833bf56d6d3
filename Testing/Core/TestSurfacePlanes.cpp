// Planes from the surface (issue 12, point 3): a labelled ball built with the ball's own planes
// has split voxels whose normals are the sphere's (to the plane code's precision) at every
// level, where the fit's planes, from the labels alone, are degrees off. Placed where they
// leave each label its voxels' share of the cell (the tangent plane in cells of 2 voxels), the
// cells give back fewer wrong labels than the fit's planes at every level; tangent planes alone
// do worse in large cells, where the sphere curves away from them. Intensities are left alone.
// The share behind a plane is checked against counting, and the plane for a share against it.
#include "TestMeshes.h"
#include "svx/fit/PlaneVolume.h"
#include "svx/octree/Conversion.h"
#include "svx/vdb/MeshSurfacePlanes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <vector>

namespace
{
using svx::Plane;

const glm::dvec3 Centre(20.3, 19.7, 21.1);
constexpr double Radius = 13.3;
constexpr int Size = 44;

/// Label 1 inside the ball (at voxel centres v + 0.5), 0 outside.
std::vector<uint8_t> ball()
{
  std::vector<uint8_t> labels(size_t(Size) * Size * Size);
  for (int z = 0; z < Size; ++z)
    for (int y = 0; y < Size; ++y)
      for (int x = 0; x < Size; ++x)
      {
        labels[x + size_t(Size) * (y + size_t(Size) * z)] = glm::length(glm::dvec3(x, y, z) + 0.5 - Centre) < Radius;
      }
  return labels;
}

/// The sphere's tangent plane at the point nearest a cell's centre: phi(p) = |p - c| - R is
/// positive outside, so the outside label's side is the positive one.
class SpherePlanes : public svx::SurfacePlanes
{
public:
  explicit SpherePlanes(bool volume)
    : Volume(volume)
  {
  }
  bool Volume;
  std::optional<Plane> plane(const glm::dvec3& corner, double size, double back, double front) const override
  {
    const glm::dvec3 m = corner + 0.5 * size;
    const glm::dvec3 g = glm::normalize(m - Centre);
    const double phi = glm::length(m - Centre) - Radius;
    const double sign = front == 0.0 && back == 1.0 ? 1.0 : front == 1.0 && back == 0.0 ? -1.0 : 0.0;
    if (sign == 0.0)
    {
      return std::nullopt;
    }
    const glm::vec3 n(sign * g);
    // Cells of 2 voxels hold too few voxels to place a plane by their share: the tangent.
    if (!Volume || size <= 2.0)
    {
      return Plane{ n, static_cast<float>(sign * phi / size) };
    }
    // The sphere's direction, placed to leave the back label its voxels' share of the cell.
    size_t behind = 0, all = 0;
    for (int z = int(corner.z); z < int(corner.z + size); ++z)
      for (int y = int(corner.y); y < int(corner.y + size); ++y)
        for (int x = int(corner.x); x < int(corner.x + size); ++x)
        {
          const bool inside = glm::length(glm::dvec3(x, y, z) + 0.5 - Centre) < Radius;
          behind += inside == (sign > 0.0);
          ++all;
        }
    return Plane{ n, svx::offsetForVolume(n, double(behind) / double(all)) };
  }
};

struct LevelFigures
{
  double meanDegrees = 0.0;
  size_t wrongLabels = 0;
};

/// Per split level: the mean angle between the planes and the sphere's normal there (oriented:
/// the front label's side), and the input voxels whose cell gives the wrong label.
std::vector<LevelFigures> figures(const svx::SplitVoxelVolume& volume, const std::vector<uint8_t>& labels)
{
  std::vector<LevelFigures> out;
  for (const svx::SplitVoxelLevel& level : volume.levels)
  {
    LevelFigures f;
    size_t split = 0;
    const double size = level.blockSize;
    for (size_t i = 0; i < level.voxels.size(); ++i)
    {
      const svx::SplitVoxel& v = level.voxels[i];
      if (!v.isSplit())
      {
        continue;
      }
      const glm::dvec3 cell(double(i % level.dims.x), double((i / level.dims.x) % level.dims.y),
        double(i / (size_t(level.dims.x) * level.dims.y)));
      const glm::dvec3 g = glm::normalize((cell + 0.5) * size - Centre);
      const bool frontOutside = volume.info.codec.decode(v.front) == 0.0;
      const glm::dvec3 expected = frontOutside ? g : -g;
      const double c = glm::clamp(glm::dot(glm::dvec3(svx::decodePlane(v.plane).normal), expected), -1.0, 1.0);
      f.meanDegrees += std::acos(c) * 180.0 / M_PI;
      ++split;
    }
    f.meanDegrees /= double(std::max<size_t>(split, 1));
    const svx::LevelView view = level.view();
    for (int z = 0; z < Size; ++z)
      for (int y = 0; y < Size; ++y)
        for (int x = 0; x < Size; ++x)
        {
          const double label = volume.info.codec.decode(view.sample(glm::vec3(x, y, z) + 0.5f));
          f.wrongLabels += label != labels[x + size_t(Size) * (y + size_t(Size) * z)];
        }
    out.push_back(f);
  }
  return out;
}
} // namespace

TEST(SurfacePlanes, ABallTakesTheSpheresPlanesAtEveryLevel)
{
  const std::vector<uint8_t> labels = ball();
  svx::OctreeOptions options;
  options.brickSize = 4;
  const svx::SplitVoxelVolume fitted =
    svx::buildOctree(labels.data(), svx::Dims(Size), svx::VolumeKind::Labels, options);
  options.surfacePlanes = std::make_shared<SpherePlanes>(false);
  const svx::SplitVoxelVolume tangent =
    svx::buildOctree(labels.data(), svx::Dims(Size), svx::VolumeKind::Labels, options);
  options.surfacePlanes = std::make_shared<SpherePlanes>(true);
  const svx::SplitVoxelVolume surface =
    svx::buildOctree(labels.data(), svx::Dims(Size), svx::VolumeKind::Labels, options);
  const std::vector<LevelFigures> t = figures(tangent, labels);
  ASSERT_GE(fitted.levels.size(), 3u);
  ASSERT_EQ(fitted.levels.size(), surface.levels.size());
  const std::vector<LevelFigures> a = figures(fitted, labels), b = figures(surface, labels);
  for (size_t l = 0; l < a.size(); ++l)
  {
    std::cout << "[ figures  ] level " << l + 1 << ": fitted planes " << a[l].meanDegrees << " deg off, "
              << a[l].wrongLabels << " voxels wrong; the sphere's " << b[l].meanDegrees << " deg, " << b[l].wrongLabels
              << " (its tangent planes: " << t[l].wrongLabels << ")\n";
    // Same labels per cell, only the planes differ.
    for (size_t i = 0; i < fitted.levels[l].voxels.size(); ++i)
    {
      ASSERT_EQ(fitted.levels[l].voxels[i].front, surface.levels[l].voxels[i].front);
      ASSERT_EQ(fitted.levels[l].voxels[i].back, surface.levels[l].voxels[i].back);
    }
    EXPECT_LT(b[l].meanDegrees, 0.5); // the plane code's 11-bit normals
    EXPECT_GT(a[l].meanDegrees, 2.0 * b[l].meanDegrees);
    if (l == 0)
    {
      // Level 1 takes the split of each cell's voxels (VoxelSplits.h): exact, where the
      // sphere's planes trade the voxels its tangent planes miss for the true normal.
      EXPECT_EQ(a[l].wrongLabels, 0u);
      EXPECT_LE(b[l].wrongLabels, t[l].wrongLabels);
      continue;
    }
    EXPECT_LE(b[l].wrongLabels, a[l].wrongLabels);
  }
}

TEST(SurfacePlanes, IntensitiesKeepTheirFit)
{
  std::vector<float> values(size_t(Size) * Size * Size);
  const std::vector<uint8_t> labels = ball();
  for (size_t i = 0; i < values.size(); ++i)
  {
    values[i] = 100.0f * labels[i] + float(i % 7);
  }
  svx::OctreeOptions options;
  options.brickSize = 4;
  const svx::SplitVoxelVolume fitted =
    svx::buildOctree(values.data(), svx::Dims(Size), svx::VolumeKind::Intensity, options);
  options.surfacePlanes = std::make_shared<SpherePlanes>(false);
  const svx::SplitVoxelVolume surface =
    svx::buildOctree(values.data(), svx::Dims(Size), svx::VolumeKind::Intensity, options);
  for (size_t l = 0; l < fitted.levels.size(); ++l)
  {
    for (size_t i = 0; i < fitted.levels[l].voxels.size(); ++i)
    {
      ASSERT_EQ(fitted.levels[l].voxels[i].plane, surface.levels[l].voxels[i].plane);
    }
  }
}

TEST(SurfacePlanes, TheShareBehindAPlaneAndThePlaneForAShare)
{
  // An axis plane: the share behind is 0.5 - d.
  EXPECT_NEAR(svx::volumeBehind(Plane{ glm::vec3(0, 0, 1), 0.2f }), 0.3, 1e-7); // d is a float
  EXPECT_NEAR(svx::offsetForVolume(glm::vec3(0, 0, 1), 0.3), 0.2, 1e-5);
  // Turned planes against counting on a fine grid.
  for (const glm::vec3 n : { glm::vec3(1, 1, 1), glm::vec3(0.3f, -0.8f, 0.52f), glm::vec3(-0.1f, 0.05f, -1) })
  {
    for (const float d : { -0.6f, -0.2f, 0.0f, 0.35f })
    {
      const Plane plane{ glm::normalize(n), d };
      size_t behind = 0;
      constexpr int G = 64;
      for (int z = 0; z < G; ++z)
        for (int y = 0; y < G; ++y)
          for (int x = 0; x < G; ++x)
          {
            const glm::vec3 p = (glm::vec3(x, y, z) + 0.5f) / float(G) - 0.5f;
            behind += glm::dot(plane.normal, p) + d < 0.0f;
          }
      const double counted = double(behind) / (G * G * G);
      EXPECT_NEAR(svx::volumeBehind(plane), counted, 0.01) << n.x << " " << d;
      EXPECT_NEAR(svx::volumeBehind(Plane{ plane.normal, svx::offsetForVolume(plane.normal, counted) }), counted, 1e-4);
    }
  }
}

TEST(SurfacePlanes, ASphereMeshGivesItsPlanes)
{
  // The ball as a closed mesh, voxelized (voxel v's centre at v + 0.5, as the cells count).
  svx::vdb::VoxelGrid grid;
  grid.origin = glm::dvec3(0.5);
  grid.dims = svx::Dims(Size);
  const std::vector<svx::vdb::TriangleMesh> meshes{ svx::test::sphere(glm::vec3(Centre), float(Radius)) };
  const auto voxelized = std::make_shared<const svx::vdb::MeshVoxelizer>(meshes, grid);
  ASSERT_TRUE(voxelized->reports()[0].closed);
  std::vector<uint16_t> wide(size_t(Size) * Size * Size);
  voxelized->labelSlab(0, Size, wide.data());
  const std::vector<uint8_t> labels(wide.begin(), wide.end());
  svx::OctreeOptions options;
  options.brickSize = 4;
  const svx::SplitVoxelVolume fitted =
    svx::buildOctree(labels.data(), svx::Dims(Size), svx::VolumeKind::Labels, options);
  options.surfacePlanes = std::make_shared<svx::vdb::MeshSurfacePlanes>(voxelized, meshes);
  const svx::SplitVoxelVolume surface =
    svx::buildOctree(labels.data(), svx::Dims(Size), svx::VolumeKind::Labels, options);
  const std::vector<LevelFigures> a = figures(fitted, labels), b = figures(surface, labels);
  for (size_t l = 0; l < a.size(); ++l)
  {
    std::cout << "[ figures  ] mesh, level " << l + 1 << ": fitted planes " << a[l].meanDegrees << " deg off, "
              << a[l].wrongLabels << " voxels wrong; the mesh's " << b[l].meanDegrees << " deg, " << b[l].wrongLabels
              << "\n";
    EXPECT_LT(b[l].meanDegrees, 1.5); // facets of 2.25 degrees
    EXPECT_LT(b[l].meanDegrees, a[l].meanDegrees);
    if (l == 0)
    {
      EXPECT_EQ(a[l].wrongLabels, 0u); // level 1's voxel splits are exact (as above)
    }
    else
    {
      EXPECT_LE(b[l].wrongLabels, a[l].wrongLabels);
    }
  }
}
