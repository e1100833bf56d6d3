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

svx::FitParameters withValue(svx::IntensityValue value)
{
  svx::FitParameters params;
  params.intensityValue = value;
  return params;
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

TEST(IntensityFit, ContrastBelowTheThresholdIsUniformWithTheBlockValue)
{
  // A step of 6 under the default threshold of 20: one value, the mean (or the paper's median)
  // of the block's voxels.
  const svx::FitWindow window = windowOf({}, [](const glm::vec3& x) { return x.x > 0.6f ? 106 : 100; });
  const svx::SplitVoxel fit = fitIntensity(window);
  EXPECT_FALSE(fit.isSplit());
  // Block voxels: columns 0.25 (100) and 0.75 (106), four each; their mean is 103, their lower
  // median 100.
  EXPECT_EQ(fit.front, 103);
  EXPECT_EQ(fitIntensity(window, withValue(svx::IntensityValue::Median)).front, 100);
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
  // z = 0.5, while the converged fit gives the voxel holding 52 the low value. The clusters keep
  // their means (rounded), or the paper's lower medians (45 and 100 both times).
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

  for (const svx::IntensityValue value : { svx::IntensityValue::Mean, svx::IntensityValue::Median })
  {
    const bool mean = value == svx::IntensityValue::Mean;
    svx::FitParameters oneIteration = withValue(value);
    oneIteration.maxIterations = 1;
    const svx::SplitVoxel early = fitIntensity(window, oneIteration);
    ASSERT_TRUE(early.isSplit());
    EXPECT_EQ(early.front, mean ? 88 : 100);
    EXPECT_EQ(early.back, mean ? 34 : 45);
    EXPECT_EQ(svx::sampleSplitVoxel(early, voxelOf52), early.front);

    const svx::SplitVoxel converged = fitIntensity(window, withValue(value));
    ASSERT_TRUE(converged.isSplit());
    EXPECT_EQ(converged.front, 100);
    EXPECT_EQ(converged.back, mean ? 37 : 45);
    EXPECT_EQ(svx::sampleSplitVoxel(converged, voxelOf52), converged.back);
  }
}

// Skewed clusters, where mean and median part: the low material 40 with a quarter of its voxels
// at 70, the high one 200 with a quarter at 160. The mean keeps each cluster's least-squares
// value (47.5 and 190, rounded: 48 and 190), the median its most common one.
TEST(IntensityFit, SkewedClustersKeepTheirMeanOrTheirMedian)
{
  const svx::FitWindow window = windowOf({},
    [](const glm::vec3& x)
    {
      // The voxel's column and layer, 0 to 5 (centres at -0.75, -0.25, ... 1.75).
      const long i = std::lround(2.0f * x.x + 1.5f), k = std::lround(2.0f * x.z + 1.5f);
      const bool odd = (i + k) % 4 == 0; // 9 of each layer's 36 voxels
      return x.y > 0.5f ? (odd ? 160 : 200) : (odd ? 70 : 40);
    });
  // What a brute-force count over the window gives.
  double sums[2] = { 0.0, 0.0 };
  int counts[2] = { 0, 0 };
  for (size_t i = 0; i < window.size(); ++i)
  {
    const int high = window.codes()[i] > 120 ? 1 : 0;
    sums[high] += window.codes()[i];
    ++counts[high];
  }
  const svx::SplitVoxel mean = fitIntensity(window, withValue(svx::IntensityValue::Mean));
  ASSERT_TRUE(mean.isSplit());
  EXPECT_EQ(mean.front, static_cast<uint16_t>(std::lround(sums[1] / counts[1])));
  EXPECT_EQ(mean.back, static_cast<uint16_t>(std::lround(sums[0] / counts[0])));
  EXPECT_NE(mean.front, 200);
  EXPECT_NE(mean.back, 40);
  const svx::SplitVoxel median = fitIntensity(window, withValue(svx::IntensityValue::Median));
  ASSERT_TRUE(median.isSplit());
  EXPECT_EQ(median.front, 200);
  EXPECT_EQ(median.back, 40);
  EXPECT_EQ(mean.plane, median.plane); // the values alone differ
  EXPECT_THROW(svx::intensityValueFromName("mode"), std::invalid_argument);
  EXPECT_EQ(
    svx::intensityValueFromName(svx::intensityValueName(svx::IntensityValue::Median)), svx::IntensityValue::Median);
}
