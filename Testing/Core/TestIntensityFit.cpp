// Fitting split voxels to intensity blocks (2-means), against known materials.
#include "WindowBuilder.h"

#include "svx/fit/BlockFit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

using svx::test::windowOf;

namespace
{
svx::SplitVoxel fitIntensity(const svx::FitWindow& window, const svx::FitParameters& params = {})
{
  svx::BlockFitter fitter(svx::VolumeKind::Intensity, params, params.intensityThreshold);
  return fitter.fitIntensity(window);
}

uint16_t clampCode(double v)
{
  return static_cast<uint16_t>(std::clamp(std::round(v), 0.0, 255.0));
}
} // namespace

// Two materials of means 60 and 180 with Gaussian noise (sigma 8) on either side of random
// planes through the block. Stated bounds: the fitted values within 6 of the true means in
// every case; median normal error under 10 degrees, 95th percentile under 25.
TEST(IntensityFit, NoisyTwoMaterialBlocksRecoverTheMeans)
{
  std::mt19937 random(5);
  std::normal_distribution<double> noise(0.0, 8.0);
  std::normal_distribution<float> direction;
  std::uniform_real_distribution<float> inside(0.3f, 0.7f);
  std::vector<double> angles;
  double worstValueError = 0.0;
  for (int trial = 0; trial < 500; ++trial)
  {
    const glm::vec3 n = glm::normalize(glm::vec3(direction(random), direction(random), direction(random)));
    const glm::vec3 p(inside(random), inside(random), inside(random));
    const svx::FitWindow window = windowOf(
      {}, [&](const glm::vec3& x) { return clampCode((glm::dot(n, x - p) > 0 ? 180.0 : 60.0) + noise(random)); });
    const svx::SplitVoxel fit = fitIntensity(window);
    ASSERT_TRUE(fit.isSplit());
    worstValueError = std::max({ worstValueError, std::abs(fit.front - 180.0), std::abs(fit.back - 60.0) });
    const svx::Plane q = svx::decodePlane(fit.plane);
    angles.push_back(std::acos(std::min(1.0f, glm::dot(q.normal, n))) * 180.0 / M_PI);
  }
  std::sort(angles.begin(), angles.end());
  const double median = angles[angles.size() / 2];
  const double p95 = angles[angles.size() * 95 / 100];
  std::cout << "[ figures  ] noisy two-material blocks: worst value error " << worstValueError
            << ", normal error median " << median << " deg, 95% " << p95 << " deg\n";
  EXPECT_LT(worstValueError, 6.0);
  EXPECT_LT(median, 10.0);
  EXPECT_LT(p95, 25.0);
}

TEST(IntensityFit, CleanStepIsExact)
{
  const svx::FitWindow window = windowOf({}, [](const glm::vec3& x) { return x.y > 0.5f ? 200 : 20; });
  const svx::SplitVoxel fit = fitIntensity(window);
  ASSERT_TRUE(fit.isSplit());
  EXPECT_EQ(fit.front, 200);
  EXPECT_EQ(fit.back, 20);
  const svx::Plane p = svx::decodePlane(fit.plane);
  EXPECT_NEAR(p.normal.y, 1.0f, 1e-3f);
  EXPECT_NEAR(p.offset, 0.0f, 2e-3f);
}

TEST(IntensityFit, ConstantBlockIsUniform)
{
  const svx::SplitVoxel fit = fitIntensity(windowOf({}, [](const glm::vec3&) { return 77; }));
  EXPECT_FALSE(fit.isSplit());
  EXPECT_EQ(fit.front, 77);
}

TEST(IntensityFit, ContrastBelowTheThresholdIsUniformWithTheBlockMedian)
{
  // A step of 6 under the default threshold of 10: one value, the median of the block's voxels.
  const svx::FitWindow window = windowOf({}, [](const glm::vec3& x) { return x.x > 0.6f ? 106 : 100; });
  const svx::SplitVoxel fit = fitIntensity(window);
  EXPECT_FALSE(fit.isSplit());
  // Block voxels: columns 0.25 (100) and 0.75 (106), four each; the lower median is 100.
  EXPECT_EQ(fit.front, 100);
  svx::FitParameters fine;
  fine.intensityThreshold = 5.0;
  EXPECT_TRUE(fitIntensity(window, fine).isSplit());
}

TEST(IntensityFit, TwoMeansIteratesUntilTheClustersAreStable)
{
  // Eight block voxels (the corners of the 2^3 block), values by index: 0, 45, 45, 45 on the
  // z = 0.25 layer; 52, 100, 100, 100 on z = 0.75. From min and max (cut 50) the first pass puts
  // 52 with the high cluster (means 33.75 and 88, new cut 60.9); the second moves it to the low
  // one, where it stays (means 37.4 and 100). One iteration therefore splits the block along
  // z = 0.5, while the converged fit gives the voxel holding 52 the low value.
  const uint16_t values[8] = { 0, 45, 45, 45, 52, 100, 100, 100 };
  std::vector<svx::WindowVoxel> voxels;
  for (int i = 0; i < 8; ++i)
  {
    const glm::vec3 position(0.25f + 0.5f * (i & 1), 0.25f + 0.5f * ((i >> 1) & 1), 0.25f + 0.5f * (i >> 2));
    voxels.push_back({ position, values[i], true });
  }
  svx::FitWindow window;
  window.assign(voxels, 2);
  const glm::vec3 voxelOf52 = voxels[4].position;

  svx::FitParameters oneIteration;
  oneIteration.maxIterations = 1;
  const svx::SplitVoxel early = fitIntensity(window, oneIteration);
  ASSERT_TRUE(early.isSplit());
  EXPECT_EQ(early.front, 100);
  EXPECT_EQ(early.back, 45);
  EXPECT_EQ(svx::sampleSplitVoxel(early, voxelOf52), 100);

  const svx::SplitVoxel converged = fitIntensity(window);
  ASSERT_TRUE(converged.isSplit());
  EXPECT_EQ(converged.front, 100);
  EXPECT_EQ(converged.back, 45);
  EXPECT_EQ(svx::sampleSplitVoxel(converged, voxelOf52), 45);
}
