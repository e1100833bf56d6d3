#include "FitWindow.h"

#include <algorithm>

namespace svx
{

namespace
{
glm::vec3 localPosition(const Dims& offset, float inverseBlock)
{
  return (glm::vec3(offset) + 0.5f) * inverseBlock;
}

bool insideBlock(const Dims& offset, int n)
{
  return glm::all(glm::greaterThanEqual(offset, Dims(0))) && glm::all(glm::lessThan(offset, Dims(n)));
}
} // namespace

void FitWindow::makeLayout(int n, int m)
{
  LayoutBlock = n;
  LayoutOverlap = m;
  LayoutPositions.clear();
  LayoutInBlock.clear();
  const float inv = 1.0f / static_cast<float>(n);
  for (int z = -m; z < n + m; ++z)
  {
    for (int y = -m; y < n + m; ++y)
    {
      for (int x = -m; x < n + m; ++x)
      {
        LayoutPositions.push_back(localPosition(Dims(x, y, z), inv));
        LayoutInBlock.push_back(insideBlock(Dims(x, y, z), n));
      }
    }
  }
}

void FitWindow::gather(const SlabView<uint16_t>& codes, const Dims& block, const FitParameters& params)
{
  const int n = params.blockSize;
  const int m = params.overlap;
  BlockSize = n;
  if (n != LayoutBlock || m != LayoutOverlap)
  {
    makeLayout(n, m);
  }
  const Dims first = block * n;
  const Dims lo = glm::max(first - m, Dims(0));
  const Dims hi = glm::min(first + n + m, codes.dims);
  Codes.clear();
  for (int z = lo.z; z < hi.z; ++z)
  {
    for (int y = lo.y; y < hi.y; ++y)
    {
      const uint16_t* row = &codes.at(0, y, z);
      Codes.insert(Codes.end(), row + lo.x, row + hi.x);
    }
  }
  if (lo == first - m && hi == first + n + m)
  {
    PositionData = LayoutPositions.data();
    InBlockData = LayoutInBlock.data();
    return;
  }
  // Clipped by the border: list the positions of the voxels present.
  Positions.clear();
  InBlock.clear();
  const float inv = 1.0f / static_cast<float>(n);
  for (int z = lo.z; z < hi.z; ++z)
  {
    for (int y = lo.y; y < hi.y; ++y)
    {
      for (int x = lo.x; x < hi.x; ++x)
      {
        const Dims offset = Dims(x, y, z) - first;
        Positions.push_back(localPosition(offset, inv));
        InBlock.push_back(insideBlock(offset, n));
      }
    }
  }
  PositionData = Positions.data();
  InBlockData = InBlock.data();
}

void FitWindow::assign(const std::vector<WindowVoxel>& voxels, int blockSize)
{
  BlockSize = blockSize;
  Codes.clear();
  Positions.clear();
  InBlock.clear();
  for (const WindowVoxel& v : voxels)
  {
    Codes.push_back(v.code);
    Positions.push_back(v.position);
    InBlock.push_back(v.inBlock);
  }
  PositionData = Positions.data();
  InBlockData = InBlock.data();
}

std::vector<WindowVoxel> FitWindow::voxels() const
{
  std::vector<WindowVoxel> out;
  for (size_t i = 0; i < size(); ++i)
  {
    out.push_back(voxel(i));
  }
  return out;
}

} // namespace svx
