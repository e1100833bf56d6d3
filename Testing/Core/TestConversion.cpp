// Whole-volume conversion: grid shape, agreement with analytic volumes, thread determinism.
#include "svx/octree/Conversion.h"
#include "svx/input/Phantoms.h"
#include "svx/resample/Reconstruction.h"
#include "svx/resample/Resample.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace
{
std::vector<uint8_t> halfSpaceVolume(const svx::Dims& dims, const glm::vec3& n, float offset)
{
  std::vector<uint8_t> v(svx::voxelCount(dims));
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x)
        v[svx::linearIndex(dims, x, y, z)] = glm::dot(n, glm::vec3(x, y, z) + 0.5f) > offset ? 200 : 30;
  return v;
}

std::vector<uint16_t> codesOf(const svx::SplitVoxelVolume& volume, const std::vector<uint8_t>& values)
{
  std::vector<uint16_t> codes(values.size());
  svx::encodeValues(values.data(), values.size(), volume.info.codec, codes.data());
  return codes;
}
} // namespace

TEST(Conversion, FitLevelCoversVolumesOfAnyShapeAndBlock)
{
  const svx::Dims dims(33, 17, 9);
  const std::vector<uint16_t> codes(svx::voxelCount(dims), 4);
  const svx::ValueCodec codec = svx::ValueCodec::forLabels({ 0, 1, 2, 3, 4 });
  for (int block : { 1, 2, 3, 4 })
  {
    svx::FitParameters params;
    params.blockSize = block;
    const svx::SplitVoxelLevel level = svx::fitLevel({ codes.data(), dims }, codec, params);
    EXPECT_EQ(level.dims, svx::Dims((33 + block - 1) / block, (17 + block - 1) / block, (9 + block - 1) / block));
    EXPECT_EQ(level.splitCount(), 0u);
    EXPECT_EQ(level.bytes(1), level.voxels.size() * 6);
  }
}

TEST(Conversion, OctreeBlockSizeMustBeAPowerOfTwo)
{
  const std::vector<uint8_t> values(27, 1);
  svx::OctreeOptions octree;
  octree.fit.blockSize = 3;
  EXPECT_THROW(svx::buildOctree(values.data(), svx::Dims(3), svx::VolumeKind::Labels, octree), std::invalid_argument);
}

TEST(Conversion, PlanarBoundaryIsKeptAtTheVoxelLevel)
{
  // An oblique plane through a 64^3 volume, as labels and as intensities.
  const svx::Dims dims(64);
  const glm::vec3 n = glm::normalize(glm::vec3(0.3f, 0.5f, 0.8f));
  const std::vector<uint8_t> values = halfSpaceVolume(dims, n, 50.0f);
  for (svx::VolumeKind kind : { svx::VolumeKind::Labels, svx::VolumeKind::Intensity })
  {
    const svx::SplitVoxelVolume volume = svx::buildOctree(values.data(), dims, kind, {});
    const std::vector<uint16_t> codes = codesOf(volume, values);
    const svx::ReconstructionStats stats =
      svx::measureReconstruction(volume.levels[0], { codes.data(), dims }, volume.info.codec);
    std::cout << "[ figures  ] " << svx::volumeKindName(kind) << " half-space 64^3: split "
              << volume.levels[0].splitFraction() << ", voxel agreement " << stats.agreement() << "\n";
    // Only blocks the plane crosses are split: a plane crosses about 64^2 * 1.6 / 4 of 32^3.
    EXPECT_GT(volume.levels[0].splitFraction(), 0.02);
    EXPECT_LT(volume.levels[0].splitFraction(), 0.1);
    EXPECT_GT(stats.agreement(), 0.995);
  }
}

TEST(Conversion, SameResultForAnyThreadCount)
{
  const svx::Dims dims(48, 40, 36);
  const std::vector<uint8_t> phantom = svx::makeSheppLogan(dims);
  svx::TaskOptions one;
  one.threads = 1;
  svx::TaskOptions two;
  two.threads = 2;
  const auto a = svx::buildOctree(phantom.data(), dims, svx::VolumeKind::Intensity, {}, one);
  const auto b = svx::buildOctree(phantom.data(), dims, svx::VolumeKind::Intensity, {}, two);
  ASSERT_EQ(a.levels.size(), b.levels.size());
  for (size_t l = 0; l < a.levels.size(); ++l)
  {
    ASSERT_EQ(a.levels[l].voxels.size(), b.levels[l].voxels.size());
    for (size_t i = 0; i < a.levels[l].voxels.size(); ++i)
    {
      ASSERT_EQ(a.levels[l].voxels[i].plane, b.levels[l].voxels[i].plane);
      ASSERT_EQ(a.levels[l].voxels[i].front, b.levels[l].voxels[i].front);
      ASSERT_EQ(a.levels[l].voxels[i].back, b.levels[l].voxels[i].back);
    }
  }
}

TEST(Conversion, ProgressIsReportedAndCancels)
{
  const svx::Dims dims(32);
  const std::vector<uint8_t> scene = svx::makeShapesScene(dims);
  std::vector<double> reported;
  svx::TaskOptions options;
  options.progress = [&](double f)
  {
    reported.push_back(f);
    return true;
  };
  svx::buildOctree(scene.data(), dims, svx::VolumeKind::Labels, {}, options);
  ASSERT_FALSE(reported.empty());
  EXPECT_TRUE(std::is_sorted(reported.begin(), reported.end()));
  EXPECT_DOUBLE_EQ(reported.back(), 1.0);
  options.progress = [](double f) { return f < 0.3; };
  EXPECT_THROW(svx::buildOctree(scene.data(), dims, svx::VolumeKind::Labels, {}, options), svx::Cancelled);
}

TEST(Conversion, BadParametersAreRejectedWithAMessage)
{
  const std::vector<uint8_t> v(8, 1);
  svx::OctreeOptions params;
  params.fit.blockSize = 0;
  try
  {
    svx::buildOctree(v.data(), svx::Dims(2), svx::VolumeKind::Labels, params);
    FAIL() << "expected an error";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("block size"), std::string::npos);
  }
  EXPECT_THROW(svx::buildOctree(v.data(), svx::Dims(0, 2, 2), svx::VolumeKind::Labels, {}), std::invalid_argument);
}

TEST(Resample, RateTwoSamplesHalfVoxels)
{
  // One split voxel per 2^3 block, plane x = 0.5 of the block: at rate 2 the samples of each
  // voxel column follow the sharp value of their own half.
  const svx::Dims dims(4, 2, 2);
  std::vector<uint8_t> values(svx::voxelCount(dims));
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 4; ++x)
        values[svx::linearIndex(dims, x, y, z)] = (x % 2) ? 9 : 1;
  svx::OctreeOptions params;
  params.fit.overlap = 0;
  const svx::SplitVoxelVolume volume = svx::buildOctree(values.data(), dims, svx::VolumeKind::Labels, params);
  std::vector<uint16_t> out(svx::voxelCount(svx::resampledDims(dims, 2)));
  svx::resampleLevel(volume.levels[0], dims, 2, out.data());
  const svx::Dims od = svx::resampledDims(dims, 2);
  for (int x = 0; x < od.x; ++x)
  {
    const double value = volume.info.codec.decode(out[svx::linearIndex(od, x, 1, 3)]);
    EXPECT_EQ(value, ((x / 2) % 2) ? 9.0 : 1.0) << "sample x = " << x;
  }
  EXPECT_THROW(svx::resampleLevel(volume.levels[0], dims, 0, out.data()), std::invalid_argument);
}

TEST(Conversion, BlockStatisticsKeepThinStructuresTheWindowBlurs)
{
  // Oblique sheets one voxel thick (label 2) and thin tubes (label 3) in label 1: structures a
  // window of 6^3 around a 2^3 block mostly does not see as the block does.
  const svx::Dims dims(64);
  const glm::vec3 n = glm::normalize(glm::vec3(0.2f, 0.4f, 0.9f));
  std::vector<uint8_t> values(svx::voxelCount(dims), 1);
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x)
      {
        const glm::vec3 p = glm::vec3(x, y, z) + 0.5f;
        const float d = glm::dot(n, p);
        uint8_t& v = values[svx::linearIndex(dims, x, y, z)];
        if (std::abs(std::fmod(d, 12.0f) - 6.0f) < 0.5f)
          v = 2;
        if (glm::length(glm::vec2(std::fmod(p.x, 16.0f), std::fmod(p.y, 16.0f)) - glm::vec2(8.0f)) < 1.0f)
          v = 3;
      }
  double wrong[2] = { 0, 0 };
  for (svx::FitStatistics statistics : { svx::FitStatistics::Window, svx::FitStatistics::Block })
  {
    svx::OctreeOptions octree;
    octree.fit.statistics = statistics;
    const svx::SplitVoxelVolume volume = svx::buildOctree(values.data(), dims, svx::VolumeKind::Labels, octree);
    const std::vector<uint16_t> codes = codesOf(volume, values);
    const double w =
      1.0 - svx::measureReconstruction(volume.levels[0], { codes.data(), dims }, volume.info.codec).agreement();
    std::cout << "[ figures  ] thin sheets and tubes, " << svx::fitStatisticsName(statistics)
              << " statistics: wrong label on " << 100.0 * w << " % of the voxels\n";
    wrong[static_cast<int>(statistics)] = w;
  }
  // One plane cannot hold a sheet that runs through the middle of a block, with background on
  // both sides, so neither fit is exact. Level 1 takes the split of each cell's own voxels
  // wherever a plane makes it (VoxelSplits.h), which leaves 1.7 % wrong with block statistics
  // and 2.1 % with the window's (3.4 % and 6.0 % with the fitted planes); the window, which
  // chooses the labels of a cell by its own counts, still loses more.
  EXPECT_LT(wrong[1], 0.85 * wrong[0]);
  EXPECT_LT(wrong[1], 0.025);
  EXPECT_LT(wrong[0], 0.03);
}
