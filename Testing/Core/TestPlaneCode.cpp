// The plane quantisation error over random planes crossing the block: the encoding must keep
// the normal within 1 degree and the offset within 1/64 of the block width.
#include "svx/encoding/PlaneCode.h"
#include "svx/SplitVoxel.h"

#include "RandomVectors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

using svx::test::randomUnitVector;

TEST(PlaneCode, QuantisationErrorOverRandomPlanes)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  const int planes = 100000;
  double worstAngle = 0.0;
  double worstOffset = 0.0;
  double worstDisplacement = 0.0;
  for (int i = 0; i < planes; ++i)
  {
    svx::Plane p;
    p.normal = randomUnitVector(random);
    p.offset = unit(random) * svx::cubeSupport(p.normal);
    const svx::Plane q = svx::decodePlane(svx::encodePlane(p));
    const double cosine = std::min(1.0f, glm::dot(p.normal, q.normal));
    worstAngle = std::max(worstAngle, std::acos(cosine) * 180.0 / M_PI);
    worstOffset = std::max(worstOffset, static_cast<double>(std::abs(q.offset - p.offset)));
    // How far the plane moves anywhere in the block: the largest change of signed distance.
    for (int corner = 0; corner < 8; ++corner)
    {
      const glm::vec3 x((corner & 1) ? 1.0f : 0.0f, (corner & 2) ? 1.0f : 0.0f, (corner & 4) ? 1.0f : 0.0f);
      const double moved = std::abs(svx::planeDistance(q, x) - svx::planeDistance(p, x));
      worstDisplacement = std::max(worstDisplacement, moved);
    }
  }
  std::cout << "[ figures  ] planes " << planes << ", worst normal error " << worstAngle << " deg, worst offset error "
            << worstOffset << " block widths (1/" << 1.0 / worstOffset << "), worst displacement in the block "
            << worstDisplacement << " block widths\n";
  RecordProperty("worst_normal_degrees", std::to_string(worstAngle));
  RecordProperty("worst_offset_blocks", std::to_string(worstOffset));
  EXPECT_LT(worstAngle, 1.0);
  EXPECT_LT(worstOffset, 1.0 / 64.0);
  EXPECT_LT(worstDisplacement, 1.0 / 64.0);
}

TEST(PlaneCode, AxisNormalsAndExtremeOffsetsRoundTrip)
{
  const glm::vec3 axes[] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 } };
  for (const glm::vec3& n : axes)
  {
    for (float d : { -0.5f, 0.0f, 0.49f })
    {
      const svx::Plane q = svx::decodePlane(svx::encodePlane({ n, d }));
      EXPECT_NEAR(glm::dot(q.normal, n), 1.0f, 1e-6f);
      EXPECT_NEAR(q.offset, d, 1e-3f);
    }
  }
}

TEST(SplitVoxel, SampleFollowsThePlane)
{
  // Plane x = 0.25 with the front towards +x.
  const svx::SplitVoxel v = svx::makeSplitVoxel({ { 1, 0, 0 }, 0.25f }, 7, 3);
  ASSERT_TRUE(v.isSplit());
  EXPECT_EQ(svx::sampleSplitVoxel(v, { 0.9f, 0.5f, 0.5f }), 7);
  EXPECT_EQ(svx::sampleSplitVoxel(v, { 0.3f, 0.1f, 0.9f }), 7);
  EXPECT_EQ(svx::sampleSplitVoxel(v, { 0.2f, 0.5f, 0.5f }), 3);
  EXPECT_EQ(svx::sampleSplitVoxel(v, { 0.0f, 0.9f, 0.1f }), 3);
}

TEST(SplitVoxel, PlaneMissingTheBlockGivesTheBlocksSide)
{
  // The plane lies beyond the +x face: the whole block is on the back side.
  const svx::SplitVoxel behind = svx::makeSplitVoxel({ { 1, 0, 0 }, -0.6f }, 7, 3);
  EXPECT_FALSE(behind.isSplit());
  EXPECT_EQ(behind.front, 3);
  const svx::SplitVoxel inFront = svx::makeSplitVoxel({ { 0, 0, -1 }, 0.7f }, 7, 3);
  EXPECT_FALSE(inFront.isSplit());
  EXPECT_EQ(inFront.front, 7);
}
