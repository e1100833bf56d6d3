// Where a split voxel's plane crosses its cell: keepingShares leaves each side the share of the
// cell it is asked for (against a count of points), and the volume placement keeps thin slabs
// nearer their thickness at coarse levels than the paper's placement between the barycentres.
#include "svx/fit/BlockFit.h"
#include "svx/octree/Conversion.h"
#include "svx/resample/Resample.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <random>

namespace
{
/// The share of a grid of n^3 points of the unit cube on the plane's front side.
double countedFrontShare(const svx::Plane& plane, int n)
{
  size_t front = 0;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
      {
        const glm::vec3 p = (glm::vec3(x, y, z) + 0.5f) / static_cast<float>(n);
        front += svx::planeDistance(plane, p) > 0.0f;
      }
  return static_cast<double>(front) / (static_cast<double>(n) * n * n);
}

/// A slab two voxels thick, tilted, through a 64^3 volume: 2 inside, 1 outside.
std::vector<uint8_t> tiltedSlab(const svx::Dims& dims, uint8_t inside, uint8_t outside, size_t& insideCount)
{
  std::vector<uint8_t> values(svx::voxelCount(dims), outside);
  const glm::dvec3 normal = glm::normalize(glm::dvec3(1.0, 0.35, 0.2));
  insideCount = 0;
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x)
      {
        const double d = glm::dot(glm::dvec3(x, y, z) + 0.5 - glm::dvec3(27.3, 32.0, 32.0), normal);
        if (std::abs(d) < 1.0)
        {
          values[svx::linearIndex(dims, x, y, z)] = inside;
          ++insideCount;
        }
      }
  return values;
}
} // namespace

TEST(PlanePlacement, KeepingSharesLeavesTheFrontItsShareOfTheCube)
{
  std::mt19937 rng(11);
  std::normal_distribution<float> gauss;
  std::uniform_real_distribution<float> uniform(0.02f, 0.98f);
  double worst = 0.0;
  for (int i = 0; i < 200; ++i)
  {
    svx::Plane plane;
    plane.normal = glm::normalize(glm::vec3(gauss(rng), gauss(rng), gauss(rng)));
    const float share = uniform(rng);
    worst = std::max(worst, std::abs(countedFrontShare(svx::keepingShares(plane, share), 64) - share));
  }
  std::cout << "[ figures  ] largest share error over 200 random planes: " << worst << "\n";
  EXPECT_LT(worst, 0.01); // the grid's own resolution, and normals with a component near 0

  // Axis-aligned, the front x > 0.5 - d holds 0.5 + d of the cube.
  svx::Plane x;
  x.normal = glm::vec3(1.0f, 0.0f, 0.0f);
  EXPECT_NEAR(svx::keepingShares(x, 0.25f).offset, -0.25f, 1e-3f);
  EXPECT_NEAR(svx::keepingShares(x, 0.9f).offset, 0.4f, 1e-3f);
  // Along the diagonal, half the cube is the plane through its centre.
  svx::Plane diagonal;
  diagonal.normal = glm::normalize(glm::vec3(1.0f, -1.0f, 1.0f));
  EXPECT_NEAR(svx::keepingShares(diagonal, 0.5f).offset, 0.0f, 1e-4f);
}

TEST(PlanePlacement, ThinSlabsKeepTheirVolumeAtCoarseLevels)
{
  const svx::Dims dims(64);
  for (svx::VolumeKind kind : { svx::VolumeKind::Labels, svx::VolumeKind::Intensity })
  {
    const bool labels = kind == svx::VolumeKind::Labels;
    size_t truth = 0;
    const std::vector<uint8_t> values = tiltedSlab(dims, labels ? 2 : 200, labels ? 1 : 50, truth);
    std::map<svx::PlanePlacement, std::vector<double>> ratios;
    for (svx::PlanePlacement placement : { svx::PlanePlacement::Volume, svx::PlanePlacement::Barycentres })
    {
      svx::OctreeOptions options;
      options.brickSize = 8;
      options.fit.planePlacement = placement;
      const svx::SplitVoxelVolume volume = svx::buildOctree(values.data(), dims, kind, options);
      const uint16_t inside = volume.info.codec.encode(labels ? 2.0 : 200.0);
      const uint16_t outside = volume.info.codec.encode(labels ? 1.0 : 50.0);
      for (const svx::SplitVoxelLevel& level : volume.levels)
      {
        std::vector<uint16_t> out(svx::voxelCount(dims));
        svx::resampleLevel(level, dims, 1, out.data());
        size_t kept = 0;
        for (uint16_t code : out)
        {
          kept += labels ? code == inside : code > (inside + outside) / 2;
        }
        ratios[placement].push_back(static_cast<double>(kept) / static_cast<double>(truth));
        std::cout << "[ figures  ] slab, " << svx::volumeKindName(kind) << ", " << svx::planePlacementName(placement)
                  << ", level " << level.levelNumber() << ": " << ratios[placement].back() << " of its voxels\n";
      }
    }
    const std::vector<double>& volume = ratios[svx::PlanePlacement::Volume];
    const std::vector<double>& barycentres = ratios[svx::PlanePlacement::Barycentres];
    ASSERT_EQ(volume.size(), 3u); // levels 1 to 3
    for (size_t l = 0; l < volume.size(); ++l)
    {
      EXPECT_NEAR(volume[l], 1.0, 0.2) << svx::volumeKindName(kind) << " level " << l + 1;
    }
    // At level 3 the slab is a quarter of a cell's width: between the barycentres, its side of
    // the plane is more of the cell.
    EXPECT_GT(std::abs(barycentres[2] - 1.0), std::abs(volume[2] - 1.0) + 0.05) << svx::volumeKindName(kind);
  }
}
