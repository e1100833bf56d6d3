#include "FitWindow.h"

#include <algorithm>

namespace svx
{

void FitWindow::gather(const VolumeView<uint16_t>& codes, const Dims& block, const FitParameters& params)
{
  const int n = params.blockSize;
  const int m = params.overlap;
  BlockSize = n;
  Voxels.clear();
  const Dims first = block * n;
  const Dims lo = glm::max(first - m, Dims(0));
  const Dims hi = glm::min(first + n + m, codes.dims);
  const float inv = 1.0f / static_cast<float>(n);
  for (int z = lo.z; z < hi.z; ++z)
  {
    for (int y = lo.y; y < hi.y; ++y)
    {
      const uint16_t* row = &codes.at(0, y, z);
      for (int x = lo.x; x < hi.x; ++x)
      {
        const Dims local(x - first.x, y - first.y, z - first.z);
        const bool inBlock = local.x >= 0 && local.x < n && local.y >= 0 && local.y < n &&
          local.z >= 0 && local.z < n;
        Voxels.push_back({ (glm::vec3(local) + 0.5f) * inv, row[x], inBlock });
      }
    }
  }
}

void FitWindow::assign(std::vector<WindowVoxel> voxels, int blockSize)
{
  Voxels = std::move(voxels);
  BlockSize = blockSize;
}

} // namespace svx
