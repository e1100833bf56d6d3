// A volume in pieces for a parallel server's ranks (issue 29): boxes of whole bricks that
// cover the volume once, balanced by the bricks' weights, not by their count.
#include "svx/octree/Pieces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace
{
using svx::Dims;
using svx::VoxelBox;

double weightOf(const VoxelBox& b, const Dims& grid, int brickSize, const std::vector<double>& weights)
{
  double sum = 0.0;
  if (b.empty())
  {
    return 0.0;
  }
  const Dims lo = b.lo / brickSize, hi = (b.hi + brickSize - 1) / brickSize;
  for (int z = lo.z; z < hi.z; ++z)
    for (int y = lo.y; y < hi.y; ++y)
      for (int x = lo.x; x < hi.x; ++x)
      {
        sum += weights[svx::linearIndex(grid, x, y, z)];
      }
  return sum;
}

void expectCoverOnce(const std::vector<VoxelBox>& boxes, const Dims& dims, int brickSize)
{
  std::vector<int> owners(svx::voxelCount(dims), 0);
  for (const VoxelBox& b : boxes)
  {
    if (b.empty())
    {
      continue;
    }
    for (int a = 0; a < 3; ++a)
    {
      EXPECT_EQ(b.lo[a] % brickSize, 0) << "whole bricks";
      EXPECT_TRUE(b.hi[a] % brickSize == 0 || b.hi[a] == dims[a]) << "whole bricks";
    }
    for (int z = b.lo.z; z < b.hi.z; ++z)
      for (int y = b.lo.y; y < b.hi.y; ++y)
        for (int x = b.lo.x; x < b.hi.x; ++x)
        {
          ++owners[svx::linearIndex(dims, x, y, z)];
        }
  }
  EXPECT_TRUE(std::all_of(owners.begin(), owners.end(), [](int n) { return n == 1; })) << "every voxel in one piece";
}
} // namespace

TEST(Pieces, CoverTheVolumeOnceInWholeBricksForAnyCount)
{
  const Dims dims(50, 33, 20);
  const int brickSize = 8;
  const Dims grid = svx::blockGridDims(dims, brickSize);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> weight(0.0, 10.0);
  std::vector<double> weights(svx::voxelCount(grid));
  for (double& w : weights)
  {
    w = weight(random);
  }
  for (int pieces = 1; pieces <= 9; ++pieces)
  {
    const std::vector<VoxelBox> boxes = svx::splitIntoPieces(dims, brickSize, weights, pieces);
    ASSERT_EQ(boxes.size(), static_cast<size_t>(pieces));
    expectCoverOnce(boxes, dims, brickSize);
  }
}

TEST(Pieces, BalanceWhatTheBricksHoldNotTheirCount)
{
  // Detail in one half of the volume only: two pieces share that half, rather than one piece
  // taking all of it and the other the empty half.
  const Dims dims(64);
  const int brickSize = 8;
  const Dims grid = svx::blockGridDims(dims, brickSize);
  std::vector<double> weights(svx::voxelCount(grid), 0.0);
  for (int z = 0; z < grid.z; ++z)
    for (int y = 0; y < grid.y; ++y)
      for (int x = grid.x / 2; x < grid.x; ++x)
      {
        weights[svx::linearIndex(grid, x, y, z)] = 1.0;
      }
  const double total = 0.5 * static_cast<double>(svx::voxelCount(grid));
  for (int pieces : { 2, 3, 4, 8 })
  {
    const std::vector<VoxelBox> boxes = svx::splitIntoPieces(dims, brickSize, weights, pieces);
    expectCoverOnce(boxes, dims, brickSize);
    for (const VoxelBox& b : boxes)
    {
      // Within a slab of bricks (1/8 of the weighted half here) of an equal share.
      EXPECT_LE(weightOf(b, grid, brickSize, weights), total / pieces + total / 8.0 + 1e-9) << pieces << " pieces";
      EXPECT_GT(weightOf(b, grid, brickSize, weights), 0.0) << pieces << " pieces: every rank works";
    }
  }
  // Uniform weights split evenly.
  const std::vector<double> uniform(svx::voxelCount(grid), 1.0);
  for (const VoxelBox& b : svx::splitIntoPieces(dims, brickSize, uniform, 4))
  {
    EXPECT_DOUBLE_EQ(weightOf(b, grid, brickSize, uniform), static_cast<double>(svx::voxelCount(grid)) / 4.0);
  }
}

TEST(Pieces, MorePiecesThanBricksLeavesSomeEmptyAndBadArgumentsAreRefused)
{
  const Dims dims(8, 8, 16);
  const std::vector<double> weights(2, 1.0);
  const std::vector<VoxelBox> boxes = svx::splitIntoPieces(dims, 8, weights, 3);
  expectCoverOnce(boxes, dims, 8);
  EXPECT_EQ(std::count_if(boxes.begin(), boxes.end(), [](const VoxelBox& b) { return b.empty(); }), 1);
  EXPECT_THROW(svx::splitIntoPieces(dims, 8, weights, 0), std::invalid_argument);
  EXPECT_THROW(svx::splitIntoPieces(dims, 8, std::vector<double>(3, 1.0), 2), std::invalid_argument);
}
