#include "FitWindow.h"

#include <algorithm>

namespace svx
{

namespace
{
/// A voxel's offset from the block's first voxel as an integer column (2 offset + 1).
glm::ivec3 column(const Dims& offset)
{
  return 2 * offset + 1;
}

bool insideBlock(const Dims& offset, int n)
{
  return glm::all(glm::greaterThanEqual(offset, Dims(0))) && glm::all(glm::lessThan(offset, Dims(n)));
}
} // namespace

void FitWindow::PositionColumns::clear()
{
  x.clear();
  y.clear();
  z.clear();
  inBlock.clear();
  blockIndices.clear();
  sum = glm::ivec3(0);
}

void FitWindow::PositionColumns::add(const glm::ivec3& c, bool isInBlock)
{
  x.push_back(static_cast<int16_t>(c.x));
  y.push_back(static_cast<int16_t>(c.y));
  z.push_back(static_cast<int16_t>(c.z));
  if (isInBlock)
  {
    blockIndices.push_back(static_cast<uint32_t>(inBlock.size()));
  }
  inBlock.push_back(isInBlock);
  sum += c;
}

void FitWindow::makeLayout(int n, int m)
{
  LayoutBlock = n;
  LayoutOverlap = m;
  Layout.clear();
  for (int z = -m; z < n + m; ++z)
  {
    for (int y = -m; y < n + m; ++y)
    {
      for (int x = -m; x < n + m; ++x)
      {
        Layout.add(column(Dims(x, y, z)), insideBlock(Dims(x, y, z), n));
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
  const Dims extent = hi - lo;
  Codes.resize(voxelCount(extent));
  uint16_t* out = Codes.data();
  for (int z = lo.z; z < hi.z; ++z)
  {
    for (int y = lo.y; y < hi.y; ++y)
    {
      const uint16_t* row = &codes.at(lo.x, y, z);
      for (int x = 0; x < extent.x; ++x)
      {
        *out++ = row[x];
      }
    }
  }
  if (lo == first - m && hi == first + n + m)
  {
    UsesLayout = true;
    return;
  }
  // Clipped by the border: the positions of the voxels present, taken from the layout.
  Own.clear();
  const int w = n + 2 * m;
  for (int z = lo.z; z < hi.z; ++z)
  {
    for (int y = lo.y; y < hi.y; ++y)
    {
      for (int x = lo.x; x < hi.x; ++x)
      {
        const Dims offset = Dims(x, y, z) - first + m;
        const size_t i = (static_cast<size_t>(offset.z) * w + offset.y) * w + offset.x;
        Own.add(glm::ivec3(Layout.x[i], Layout.y[i], Layout.z[i]), Layout.inBlock[i] != 0);
      }
    }
  }
  UsesLayout = false;
}

void FitWindow::assign(const std::vector<WindowVoxel>& voxels, int blockSize)
{
  BlockSize = blockSize;
  Codes.clear();
  Own.clear();
  for (const WindowVoxel& v : voxels)
  {
    // Positions of explicit voxels are voxel centres: (offset + 0.5) / N.
    Codes.push_back(v.code);
    Own.add(glm::ivec3(glm::round(v.position * static_cast<float>(2 * blockSize))), v.inBlock);
  }
  UsesLayout = false;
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
