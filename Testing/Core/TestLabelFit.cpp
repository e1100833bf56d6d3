// Fitting split voxels to label blocks, against analytic truth.
#include "WindowBuilder.h"

#include "svx/fit/BlockFit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numeric>
#include <random>

using svx::test::windowOf;

namespace
{
svx::SplitVoxel fitLabels(const svx::FitWindow& window, const svx::FitParameters& params = {})
{
  svx::BlockFitter fitter(svx::VolumeKind::Labels, params, 0.0);
  return fitter.fitLabels(window);
}

double percentile(std::vector<double> v, double q)
{
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * static_cast<double>(v.size() - 1))];
}

struct HalfSpace
{
  glm::vec3 normal;
  glm::vec3 point;
  float distance(const glm::vec3& x) const { return glm::dot(normal, x - point); }
};

HalfSpace randomHalfSpace(std::mt19937& random)
{
  std::normal_distribution<float> normal;
  std::uniform_real_distribution<float> inside(0.2f, 0.8f);
  glm::vec3 n(normal(random), normal(random), normal(random));
  return { glm::normalize(n), { inside(random), inside(random), inside(random) } };
}
} // namespace

// Half-spaces at random orientations and offsets through the block (N = 2, M = 2, the paper's
// 6^3 window). Bounds stated: median normal error under 8 degrees, 95th percentile under 20;
// the fitted plane within 0.1 block widths of the true one at the block centre for 95 % of
// the cases; on average under 5 % of the block (sampled 16^3) takes the wrong label, no more
// than half of what the block's own 2^3 input voxels get wrong.
TEST(LabelFit, RandomHalfSpacesMatchTheTruth)
{
  std::mt19937 random(11);
  const svx::FitParameters params;
  std::vector<double> angles, offsets, wrong;
  double voxelWrong = 0.0;
  int uniformWhenBothInBlock = 0;
  for (int trial = 0; trial < 2000; ++trial)
  {
    const HalfSpace h = randomHalfSpace(random);
    const svx::FitWindow window = windowOf(params, [&](const glm::vec3& x) { return h.distance(x) > 0 ? 1 : 0; });
    int inBlockFront = 0, inBlock = 0;
    for (const svx::WindowVoxel& v : window.voxels())
    {
      inBlock += v.inBlock;
      inBlockFront += v.inBlock && v.code == 1;
    }
    const svx::SplitVoxel fit = fitLabels(window, params);
    if (inBlockFront == 0 || inBlockFront == inBlock)
    {
      ASSERT_FALSE(fit.isSplit()) << "a block holding one label must be uniform";
      ASSERT_EQ(fit.front, inBlockFront ? 1 : 0);
      continue;
    }
    if (!fit.isSplit())
    {
      ++uniformWhenBothInBlock;
      continue;
    }
    const svx::Plane p = svx::decodePlane(fit.plane);
    const float side = fit.front == 1 ? 1.0f : -1.0f;
    angles.push_back(std::acos(std::min(1.0f, side * glm::dot(p.normal, h.normal))) * 180.0 / M_PI);
    offsets.push_back(std::abs(side * p.offset - h.distance(glm::vec3(0.5f))));
    int mismatches = 0;
    int voxelMismatches = 0;
    const int s = 16;
    for (int z = 0; z < s; ++z)
      for (int y = 0; y < s; ++y)
        for (int x = 0; x < s; ++x)
        {
          const glm::vec3 q = (glm::vec3(x, y, z) + 0.5f) / static_cast<float>(s);
          const int truth = h.distance(q) > 0 ? 1 : 0;
          mismatches += svx::sampleSplitVoxel(fit, q) != truth;
          // The input voxels themselves (nearest reconstruction at full resolution).
          const glm::vec3 centre = (glm::floor(q * 2.0f) + 0.5f) / 2.0f;
          voxelMismatches += (h.distance(centre) > 0 ? 1 : 0) != truth;
        }
    wrong.push_back(static_cast<double>(mismatches) / (s * s * s));
    voxelWrong += static_cast<double>(voxelMismatches) / (s * s * s);
  }
  ASSERT_GT(angles.size(), 1000u);
  const double meanWrong = std::accumulate(wrong.begin(), wrong.end(), 0.0) / static_cast<double>(wrong.size());
  const double meanVoxelWrong = voxelWrong / static_cast<double>(wrong.size());
  std::cout << "[ figures  ] " << angles.size() << " split half-space blocks: normal error median "
            << percentile(angles, 0.5) << " deg, 95% " << percentile(angles, 0.95) << " deg, max "
            << percentile(angles, 1.0) << " deg; centre offset error 95% " << percentile(offsets, 0.95)
            << " blocks; wrong label " << 100.0 * meanWrong << " % of the block on average, "
            << 100.0 * percentile(wrong, 0.95)
            << " % at the 95th percentile (the 2^3 input voxels themselves: " << 100.0 * meanVoxelWrong << " %); "
            << uniformWhenBothInBlock << " blocks with both labels fitted as uniform\n";
  EXPECT_LT(percentile(angles, 0.5), 8.0);
  EXPECT_LT(percentile(angles, 0.95), 20.0);
  EXPECT_LT(percentile(offsets, 0.95), 0.1);
  EXPECT_LT(meanWrong, 0.05);
  EXPECT_LT(meanWrong, 0.5 * meanVoxelWrong);
}

TEST(LabelFit, TwoLabelsAxisAlignedBoundaryIsExact)
{
  // Label 4 where x > 0.5 (local), label 9 elsewhere: the plane is x = 0.5, normal towards 4 or 9.
  const svx::FitWindow window = windowOf({}, [](const glm::vec3& x) { return x.x > 0.5f ? 4 : 9; });
  const svx::SplitVoxel fit = fitLabels(window);
  ASSERT_TRUE(fit.isSplit());
  const svx::Plane p = svx::decodePlane(fit.plane);
  const glm::vec3 towardsFour = fit.front == 4 ? p.normal : -p.normal;
  EXPECT_NEAR(towardsFour.x, 1.0f, 1e-3f);
  EXPECT_NEAR(p.offset, 0.0f, 2e-3f);
  EXPECT_EQ(svx::sampleSplitVoxel(fit, { 0.75f, 0.3f, 0.3f }), 4);
  EXPECT_EQ(svx::sampleSplitVoxel(fit, { 0.25f, 0.3f, 0.3f }), 9);
}

TEST(LabelFit, UnequalCountsPlaceThePlaneByTheCounts)
{
  // N = 4: window columns at local x = -0.375 .. 1.375 in steps of 0.25. Label 2 where x > 0.75
  // (3 columns, barycentre 1.125), label 1 elsewhere (5 columns, barycentre 0.125). The plane
  // lies at 1.125 + (0.125 - 1.125) * 3 / 8 = 0.75: the true boundary.
  svx::FitParameters params;
  params.blockSize = 4;
  const svx::FitWindow window = windowOf(params, [](const glm::vec3& x) { return x.x > 0.75f ? 2 : 1; });
  const svx::SplitVoxel fit = fitLabels(window, params);
  ASSERT_TRUE(fit.isSplit());
  EXPECT_EQ(fit.front, 1) << "the most frequent label is the front value";
  const svx::Plane p = svx::decodePlane(fit.plane);
  EXPECT_NEAR(std::abs(p.normal.x), 1.0f, 1e-3f);
  EXPECT_NEAR(0.5f - p.offset / p.normal.x, 0.75f, 2e-3f);
}

TEST(LabelFit, ThreeLabelsKeepTheTwoMostFrequent)
{
  // Label 5 on the three columns x < 0.5 (108 voxels), label 6 on the others, except one
  // block voxel relabelled 7: counts 108, 107 and 1, all three present in the block.
  const svx::FitWindow slabs = windowOf({}, [](const glm::vec3& x) { return x.x < 0.5f ? 5 : 6; });
  std::vector<svx::WindowVoxel> voxels = slabs.voxels();
  int relabelled = 0;
  for (svx::WindowVoxel& v : voxels)
  {
    if (glm::length(v.position - glm::vec3(0.75f, 0.25f, 0.25f)) < 1e-3f)
    {
      v.code = 7;
      ++relabelled;
    }
  }
  ASSERT_EQ(relabelled, 1);
  svx::FitWindow three;
  three.assign(voxels, 2);
  const svx::SplitVoxel fit = fitLabels(three);
  ASSERT_TRUE(fit.isSplit());
  EXPECT_EQ(fit.front, 5);
  EXPECT_EQ(fit.back, 6);
}

TEST(LabelFit, LabelsAbsentFromTheBlockAreNeverKept)
{
  // The block itself is all label 3; the overlap around it holds labels 1 and 2 in majority.
  const svx::FitWindow window = windowOf({},
    [](const glm::vec3& x)
    {
      const bool inBlock = glm::all(glm::greaterThan(x, glm::vec3(0))) && glm::all(glm::lessThan(x, glm::vec3(1)));
      if (inBlock)
        return 3;
      return x.x < 0.5f ? 1 : 2;
    });
  const svx::SplitVoxel fit = fitLabels(window);
  EXPECT_FALSE(fit.isSplit());
  EXPECT_EQ(fit.front, 3);
}

TEST(LabelFit, BoundaryOnABlockFaceKeepsItsPlaneForShading)
{
  // Label 4 below y = 0 (the block's lower face), label 9 above: the block is all 9, and the
  // window's barycentres put the plane exactly on that face. The block stays uniform but keeps
  // the plane, normal along +y (towards the block's label), for the renderer.
  const svx::SplitVoxel fit = fitLabels(windowOf({}, [](const glm::vec3& x) { return x.y < 0.0f ? 4 : 9; }));
  EXPECT_FALSE(fit.isSplit());
  EXPECT_EQ(fit.front, 9);
  ASSERT_TRUE(fit.hasPlane());
  const svx::Plane plane = svx::decodePlane(fit.plane);
  EXPECT_GT(plane.normal.y, std::cos(1.0 * M_PI / 180.0));
  EXPECT_NEAR(plane.offset, 0.5, 1.0 / 64.0);
  for (float t : { 0.01f, 0.5f, 0.99f })
    EXPECT_EQ(svx::sampleSplitVoxel(fit, glm::vec3(0.5f, t, 0.5f)), 9);
  // Far from any boundary there is no plane.
  EXPECT_FALSE(fitLabels(windowOf({}, [](const glm::vec3&) { return 9; })).hasPlane());
}

TEST(LabelFit, UniformBlockIsUniform)
{
  const svx::SplitVoxel fit = fitLabels(windowOf({}, [](const glm::vec3&) { return 12; }));
  EXPECT_FALSE(fit.isSplit());
  EXPECT_EQ(fit.front, 12);
  EXPECT_EQ(fit.back, 12);
}

TEST(LabelFit, OneVoxelOfAnotherLabelClaimsAtMostItsCorner)
{
  // A lone voxel of label 2 at the block voxel (0.75, 0.75, 0.75): the plane passes almost
  // through its centre, across the diagonal, so label 2 keeps the corner x + y + z > 2.25
  // (7 % of the block) and label 1 the rest.
  const svx::FitWindow window =
    windowOf({}, [](const glm::vec3& x) { return glm::length(x - glm::vec3(0.75f)) < 0.1f ? 2 : 1; });
  const svx::SplitVoxel fit = fitLabels(window);
  int minority = 0;
  const int s = 16;
  for (int z = 0; z < s; ++z)
    for (int y = 0; y < s; ++y)
      for (int x = 0; x < s; ++x)
        minority += svx::sampleSplitVoxel(fit, (glm::vec3(x, y, z) + 0.5f) / float(s)) == 2;
  EXPECT_NEAR(minority / double(s * s * s), 0.0703, 0.02);
  EXPECT_EQ(svx::sampleSplitVoxel(fit, glm::vec3(0.25f)), 1);
  EXPECT_EQ(svx::sampleSplitVoxel(fit, glm::vec3(0.95f)), 2);
}

TEST(LabelFit, OneVoxelOfAnotherLabelAtTheWindowCentreIsUniform)
{
  // N = 3, M = 1: the 5^3 window's centre voxel is the block's centre. Alone in label 2, it
  // has the same barycentre as the label-1 voxels around it, so there is no plane to fit.
  svx::FitParameters params;
  params.blockSize = 3;
  params.overlap = 1;
  const svx::FitWindow window =
    windowOf(params, [](const glm::vec3& x) { return glm::length(x - glm::vec3(0.5f)) < 0.1f ? 2 : 1; });
  const svx::SplitVoxel fit = fitLabels(window, params);
  EXPECT_FALSE(fit.isSplit());
  EXPECT_EQ(fit.front, 1);
}

TEST(LabelFit, TiesAreBrokenTowardsTheLowerCode)
{
  // Two labels with equal counts: a checkerboard has coincident barycentres, so the block is
  // uniform, and the tie goes to the lower code.
  const svx::FitWindow window = windowOf({},
    [](const glm::vec3& x)
    {
      const glm::ivec3 c(glm::floor(x * 2.0f + 8.0f));
      return (c.x + c.y + c.z) % 2 ? 8 : 3;
    });
  const svx::SplitVoxel fit = fitLabels(window);
  EXPECT_FALSE(fit.isSplit());
  EXPECT_EQ(fit.front, 3);
  // Three labels tied in count: the two lowest codes are kept.
  std::vector<svx::WindowVoxel> voxels;
  for (int i = 0; i < 6; ++i)
  {
    voxels.push_back({ glm::vec3(0.25f + 0.5f * (i % 2), 0.25f + 0.25f * (i / 2), 0.5f), uint16_t(10 + i / 2), true });
  }
  svx::FitWindow tied;
  tied.assign(voxels, 2);
  const svx::SplitVoxel three = fitLabels(tied);
  ASSERT_TRUE(three.isSplit());
  EXPECT_EQ(three.front, 10);
  EXPECT_EQ(three.back, 11);
}

TEST(LabelFit, SeparationThresholdMakesNearlyMixedBlocksUniform)
{
  const svx::FitWindow window = windowOf({}, [](const glm::vec3& x) { return x.x > 0.5f ? 4 : 9; });
  svx::FitParameters strict;
  strict.separationThreshold = 10.0; // barycentres are 3 voxels apart here
  const svx::SplitVoxel fit = fitLabels(window, strict);
  EXPECT_FALSE(fit.isSplit());
}
