// The multiresolution octree: levels cover the volume, uniform regions stay uniform, planes agree
// across levels, coarse values of the hierarchy come from the finer level, and the pyramids are
// what they claim.
#include "svx/octree/Conversion.h"
#include "svx/input/Phantoms.h"
#include "svx/octree/Pyramid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numeric>
#include <set>

namespace
{
std::vector<uint8_t> makeVolume(const svx::Dims& dims, const std::function<uint8_t(const glm::vec3&)>& f)
{
  std::vector<uint8_t> v(svx::voxelCount(dims));
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x)
        v[svx::linearIndex(dims, x, y, z)] = f(glm::vec3(x, y, z) + 0.5f);
  return v;
}

svx::OctreeOptions withBaselines(int brickSize)
{
  svx::OctreeOptions octree;
  octree.brickSize = brickSize;
  octree.baselines = true;
  return octree;
}

/// The paper's coarse levels, fitted to the level below (TestDirectLabelFit has the direct fit's).
svx::OctreeOptions hierarchyWithBaselines(int brickSize)
{
  svx::OctreeOptions octree = withBaselines(brickSize);
  octree.fit.coarseFit = svx::CoarseFit::Hierarchy;
  return octree;
}
} // namespace

TEST(Octree, EveryLevelCoversTheVolumeUpToARootBrick)
{
  const svx::Dims dims(70, 45, 33);
  const std::vector<uint8_t> scene = svx::makeShapesScene(dims);
  const svx::SplitVoxelVolume volume = svx::buildOctree(scene.data(), dims, svx::VolumeKind::Labels, withBaselines(8));
  ASSERT_EQ(volume.levels.size(), 4u); // levels 1 (35 x 23 x 17) to 4 (5 x 3 x 3)
  for (size_t i = 0; i < volume.levels.size(); ++i)
  {
    const svx::SplitVoxelLevel& level = volume.levels[i];
    EXPECT_EQ(level.levelNumber(), static_cast<int>(i) + 1);
    // Cells of 2^L voxels cover the volume, and one cell fewer would not.
    EXPECT_TRUE(glm::all(glm::greaterThanEqual(level.dims * level.blockSize, dims)));
    EXPECT_TRUE(glm::all(glm::lessThan((level.dims - 1) * level.blockSize, dims)));
  }
  EXPECT_TRUE(glm::all(glm::lessThanEqual(volume.levels.back().dims, svx::Dims(8))));
  EXPECT_FALSE(glm::all(glm::lessThanEqual(volume.levels[volume.levels.size() - 2].dims, svx::Dims(8))));
  ASSERT_EQ(volume.nearest.size(), 5u);
  ASSERT_EQ(volume.linear.size(), 5u);
  EXPECT_EQ(volume.nearest[0].dims, dims);
  EXPECT_EQ(volume.nearest[4].dims, volume.levels.back().dims);
}

TEST(Octree, PyramidLevelZeroIsTheInputAndHalvingIsExact)
{
  const svx::Dims dims(21, 14, 9);
  const std::vector<uint8_t> values = makeVolume(dims,
    [](const glm::vec3& p) { return static_cast<uint8_t>(static_cast<int>(p.x * 7 + p.y * 13 + p.z * 3) % 200); });
  const svx::SplitVoxelVolume volume =
    svx::buildOctree(values.data(), dims, svx::VolumeKind::Intensity, withBaselines(4));
  for (size_t i = 0; i < values.size(); ++i)
  {
    ASSERT_EQ(volume.nearest[0].codes[i], values[i]);
    ASSERT_EQ(volume.linear[0].codes[i], values[i]);
  }
  // Level 1 against brute force: the lower median and the rounded mean of the children.
  const svx::Dims d1 = volume.nearest[1].dims;
  for (int z = 0; z < d1.z; ++z)
    for (int y = 0; y < d1.y; ++y)
      for (int x = 0; x < d1.x; ++x)
      {
        std::vector<int> children;
        for (int k = 2 * z; k < std::min(2 * z + 2, dims.z); ++k)
          for (int j = 2 * y; j < std::min(2 * y + 2, dims.y); ++j)
            for (int i = 2 * x; i < std::min(2 * x + 2, dims.x); ++i)
              children.push_back(values[svx::linearIndex(dims, i, j, k)]);
        std::sort(children.begin(), children.end());
        const int median = children[(children.size() - 1) / 2];
        const double mean = std::accumulate(children.begin(), children.end(), 0.0) / children.size();
        ASSERT_EQ(volume.nearest[1].codes[svx::linearIndex(d1, x, y, z)], median);
        ASSERT_EQ(volume.linear[1].codes[svx::linearIndex(d1, x, y, z)], static_cast<int>(std::floor(mean + 0.5)));
      }
}

TEST(Octree, NearestLabelsKeepTheMostFrequentAndPreferForegroundInTies)
{
  const svx::ValueCodec codec = svx::ValueCodec::forLabels({ 0, 5, 9 });
  // Codes: 0 is label 0 (background), 1 is label 5, 2 is label 9.
  const std::vector<uint16_t> fourFour = { 0, 0, 0, 0, 2, 2, 2, 2 };
  const std::vector<uint16_t> majority = { 1, 1, 1, 2, 2, 0, 0, 1 };
  const std::vector<uint16_t> twoTies = { 1, 1, 2, 2, 0, 0, 0, 1 };
  EXPECT_EQ(svx::halveSlab({ fourFour.data(), svx::Dims(2) }, svx::Representation::Nearest, codec)[0], 2);
  EXPECT_EQ(svx::halveSlab({ majority.data(), svx::Dims(2) }, svx::Representation::Nearest, codec)[0], 1);
  EXPECT_EQ(svx::halveSlab({ twoTies.data(), svx::Dims(2) }, svx::Representation::Nearest, codec)[0], 1);
}

TEST(Octree, UniformRegionsGiveUniformBricksAtEveryLevel)
{
  // Label 3 fills z < 32; a sphere of label 7 in label 1 fills the rest.
  const svx::Dims dims(64, 64, 64);
  const std::vector<uint8_t> labels = makeVolume(dims,
    [](const glm::vec3& p) -> uint8_t
    {
      if (p.z < 32)
        return 3;
      return glm::length(p - glm::vec3(32, 32, 48)) < 10 ? 7 : 1;
    });
  const svx::SplitVoxelVolume volume = svx::buildOctree(labels.data(), dims, svx::VolumeKind::Labels, withBaselines(4));
  const uint16_t three = volume.info.codec.encode(3);
  for (const svx::SplitVoxelLevel& level : volume.levels)
  {
    // Cells wholly inside z < 32, away from the overlap of the fit (M cells of the level below).
    const int safe = (32 - 2 * level.blockSize) / level.blockSize;
    for (int z = 0; z < safe; ++z)
      for (int y = 0; y < level.dims.y; ++y)
        for (int x = 0; x < level.dims.x; ++x)
        {
          const svx::SplitVoxel& v = level.voxels[svx::linearIndex(level.dims, x, y, z)];
          ASSERT_FALSE(v.isSplit()) << "level " << level.levelNumber();
          ASSERT_EQ(v.front, three);
        }
    if (level.levelNumber() <= 3)
    {
      EXPECT_GT(level.splitCount(), 0u) << "the sphere and the slab's face are split at level " << level.levelNumber();
    }
  }
}

TEST(Octree, HalfSpacePlanesAgreeAcrossLevels)
{
  const svx::Dims dims(96);
  const glm::vec3 n = glm::normalize(glm::vec3(0.36f, 0.48f, 0.8f));
  const std::vector<uint8_t> values =
    makeVolume(dims, [&](const glm::vec3& p) -> uint8_t { return glm::dot(n, p) > 70.0f ? 200 : 40; });
  for (svx::VolumeKind kind : { svx::VolumeKind::Labels, svx::VolumeKind::Intensity })
  {
    const svx::SplitVoxelVolume volume = svx::buildOctree(values.data(), dims, kind, hierarchyWithBaselines(8));
    for (const svx::SplitVoxelLevel& level : volume.levels)
    {
      double worst = 0.0, total = 0.0;
      size_t split = 0, wrongCells = 0;
      const uint16_t high = volume.info.codec.encode(200);
      for (int z = 0; z < level.dims.z; ++z)
        for (int y = 0; y < level.dims.y; ++y)
          for (int x = 0; x < level.dims.x; ++x)
          {
            const svx::SplitVoxel& v = level.voxels[svx::linearIndex(level.dims, x, y, z)];
            // The cell centre's value against the half-space, away from the volume's end.
            const glm::vec3 centre = (glm::vec3(x, y, z) + 0.5f) * static_cast<float>(level.blockSize);
            if (glm::all(glm::lessThan(centre, glm::vec3(dims))))
            {
              wrongCells += (svx::sampleSplitVoxel(v, glm::vec3(0.5f)) == high) != (glm::dot(n, centre) > 70.0f);
            }
            // Planes fitted from whole windows: a window clipped by the volume's end is lopsided.
            const svx::Dims finer = svx::levelDims(dims, level.levelNumber() - 1);
            const svx::Dims cell(x, y, z);
            const bool interior = glm::all(glm::greaterThanEqual(2 * cell - 2, svx::Dims(0))) &&
              glm::all(glm::lessThanEqual(2 * cell + 4, finer));
            if (!v.isSplit() || !interior)
              continue;
            const svx::Plane p = svx::decodePlane(v.plane);
            const glm::vec3 towardsHigh = v.front == high ? p.normal : -p.normal;
            const double angle = std::acos(std::min(1.0f, glm::dot(towardsHigh, n))) * 180.0 / M_PI;
            worst = std::max(worst, angle);
            total += angle;
            ++split;
          }
      const double cells = static_cast<double>(svx::voxelCount(level.dims));
      std::cout << "[ figures  ] " << svx::volumeKindName(kind) << " half-space, level " << level.levelNumber() << ": "
                << split << " split (interior), normal error mean " << total / std::max<size_t>(split, 1)
                << " deg, worst " << worst << " deg; cell centres on the wrong side " << 100.0 * wrongCells / cells
                << " %\n";
      ASSERT_GT(split, 0u);
      // Level 1 of labels holds the canonical plane of each cell's split of its eight voxels
      // (VoxelSplits.h), whose normals are lattice directions of up to 2 steps.
      const bool voxelSplits = kind == svx::VolumeKind::Labels && level.blockSize == 2;
      EXPECT_LT(total / split, voxelSplits ? 16.0 : 7.0) << "level " << level.levelNumber();
      EXPECT_LT(worst, voxelSplits ? 30.0 : 12.0) << "level " << level.levelNumber();
      // Only cells the plane crosses can be wrong, and few of them are.
      EXPECT_LT(static_cast<double>(wrongCells), 0.2 * static_cast<double>(level.splitCount()));
    }
  }
}

TEST(Octree, CoarseLabelsComeFromTheirChildren)
{
  // At every split level, a voxel's values are among the octant values of its (up to) 8
  // children, so no label appears where the finer level has none.
  const svx::Dims dims(80, 72, 64);
  const std::vector<uint8_t> scene = svx::makeShapesScene(dims);
  const svx::SplitVoxelVolume volume =
    svx::buildOctree(scene.data(), dims, svx::VolumeKind::Labels, hierarchyWithBaselines(8));
  const std::set<uint8_t> input(scene.begin(), scene.end());
  for (size_t l = 0; l < volume.levels.size(); ++l)
  {
    const svx::SplitVoxelLevel& level = volume.levels[l];
    for (const svx::SplitVoxel& v : level.voxels)
    {
      ASSERT_TRUE(input.count(static_cast<uint8_t>(volume.info.codec.decode(v.front))));
      ASSERT_TRUE(input.count(static_cast<uint8_t>(volume.info.codec.decode(v.back))));
    }
    if (l == 0)
      continue;
    const svx::SplitVoxelLevel& finer = volume.levels[l - 1];
    const std::vector<uint16_t> octants = svx::octantCodes(finer.voxels.data(), finer.dims);
    const svx::Dims octantDims = finer.dims * 2;
    for (int z = 0; z < level.dims.z; ++z)
      for (int y = 0; y < level.dims.y; ++y)
        for (int x = 0; x < level.dims.x; ++x)
        {
          std::set<uint16_t> children;
          for (int k = 4 * z; k < std::min(4 * z + 4, octantDims.z); ++k)
            for (int j = 4 * y; j < std::min(4 * y + 4, octantDims.y); ++j)
              for (int i = 4 * x; i < std::min(4 * x + 4, octantDims.x); ++i)
                children.insert(octants[svx::linearIndex(octantDims, i, j, k)]);
          const svx::SplitVoxel& v = level.voxels[svx::linearIndex(level.dims, x, y, z)];
          ASSERT_TRUE(children.count(v.front)) << "level " << level.levelNumber();
          ASSERT_TRUE(children.count(v.back)) << "level " << level.levelNumber();
        }
  }
}

TEST(Octree, OctantCodesSampleEachSplitVoxelAtItsOctantCentres)
{
  // A plane x = 0.6 of the cell: the octants at x = 0.25 are behind it, those at 0.75 in front.
  const svx::SplitVoxel halfX = svx::makeSplitVoxel({ glm::vec3(1, 0, 0), -0.1f }, 4, 9);
  // A corner cut off at (1,1,1): only the octant nearest that corner is in front.
  const svx::SplitVoxel corner = svx::makeSplitVoxel({ glm::normalize(glm::vec3(1, 1, 1)), -0.3f }, 4, 9);
  const svx::SplitVoxel voxels[] = { halfX, corner, svx::makeUniformVoxel(2) };
  const svx::Dims dims(3, 1, 1);
  const std::vector<uint16_t> octants = svx::octantCodes(voxels, dims);
  ASSERT_EQ(octants.size(), 24u);
  const svx::Dims fine(6, 2, 2);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
      {
        EXPECT_EQ(octants[svx::linearIndex(fine, i, j, k)], i == 1 ? 4 : 9);
        EXPECT_EQ(octants[svx::linearIndex(fine, 2 + i, j, k)], i + j + k == 3 ? 4 : 9);
        EXPECT_EQ(octants[svx::linearIndex(fine, 4 + i, j, k)], 2);
      }
}
