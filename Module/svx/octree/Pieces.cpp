#include "Pieces.h"

#include "LevelLayout.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace svx
{

namespace
{
struct Splitter
{
  Dims grid;
  const std::vector<double>& weights;
  std::vector<VoxelBox>& bricks; // per piece, in bricks

  double weightOf(const Dims& lo, const Dims& hi) const
  {
    double sum = 0.0;
    for (int z = lo.z; z < hi.z; ++z)
      for (int y = lo.y; y < hi.y; ++y)
        for (int x = lo.x; x < hi.x; ++x)
        {
          sum += weights[linearIndex(grid, x, y, z)];
        }
    return sum;
  }

  void split(const Dims& lo, const Dims& hi, int first, int count)
  {
    if (count == 1)
    {
      bricks[static_cast<size_t>(first)] = { lo, hi };
      return;
    }
    const Dims extent = hi - lo;
    int axis = 0;
    for (int a = 1; a < 3; ++a)
    {
      axis = extent[a] > extent[axis] ? a : axis;
    }
    if (extent[axis] < 2)
    {
      // One brick: the first piece takes it, the others nothing.
      bricks[static_cast<size_t>(first)] = { lo, hi };
      for (int i = first + 1; i < first + count; ++i)
      {
        bricks[static_cast<size_t>(i)] = { lo, lo };
      }
      return;
    }
    // The slabs across the axis, and the cut nearest the share of the pieces before it.
    const int below = count / 2;
    std::vector<double> slabs(static_cast<size_t>(extent[axis]));
    double total = 0.0;
    for (int s = 0; s < extent[axis]; ++s)
    {
      Dims a = lo, b = hi;
      a[axis] = lo[axis] + s;
      b[axis] = a[axis] + 1;
      slabs[static_cast<size_t>(s)] = weightOf(a, b);
      total += slabs[static_cast<size_t>(s)];
    }
    const double target = total * below / count;
    int cut = 1;
    double before = slabs[0];
    double best = std::abs(before - target);
    for (int s = 2; s < extent[axis]; ++s)
    {
      before += slabs[static_cast<size_t>(s - 1)];
      if (std::abs(before - target) < best)
      {
        best = std::abs(before - target);
        cut = s;
      }
    }
    if (total <= 0.0)
    {
      cut = extent[axis] * below / count; // nothing weighs: by volume
      cut = cut < 1 ? 1 : cut;
    }
    Dims mid = hi;
    mid[axis] = lo[axis] + cut;
    Dims start = lo;
    start[axis] = mid[axis];
    split(lo, mid, first, below);
    split(start, hi, first + below, count - below);
  }
};
} // namespace

std::vector<VoxelBox> splitIntoPieces(const Dims& volumeDims, int brickSize, const std::vector<double>& weights, int pieces)
{
  const Dims grid = blockGridDims(volumeDims, brickSize);
  if (weights.size() != voxelCount(grid))
  {
    throw std::invalid_argument("splitIntoPieces: " + std::to_string(weights.size()) + " weights for " +
      std::to_string(voxelCount(grid)) + " bricks");
  }
  if (pieces < 1)
  {
    throw std::invalid_argument("splitIntoPieces: " + std::to_string(pieces) + " pieces");
  }
  std::vector<VoxelBox> boxes(static_cast<size_t>(pieces));
  Splitter{ grid, weights, boxes }.split(Dims(0), grid, 0, pieces);
  for (VoxelBox& b : boxes)
  {
    b = b.empty() ? VoxelBox{ Dims(0), Dims(0) }
                  : VoxelBox{ b.lo * brickSize, glm::min(b.hi * brickSize, volumeDims) };
  }
  return boxes;
}

std::pair<int, int> pieceSlabs(int rows, int piece, int pieces)
{
  const auto at = [&](int i) { return static_cast<int>(static_cast<long long>(rows) * i / pieces); };
  return { at(piece), at(piece + 1) };
}

} // namespace svx
