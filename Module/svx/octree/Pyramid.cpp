#include "Pyramid.h"

#include <algorithm>

namespace svx
{

namespace
{
/// The code whose value is 0 in a label volume (the background), or -1.
int backgroundCode(const ValueCodec& codec)
{
  if (codec.kind() != VolumeKind::Labels)
  {
    return -1;
  }
  const std::vector<double>& labels = codec.labelValues();
  const auto it = std::lower_bound(labels.begin(), labels.end(), 0.0);
  return it != labels.end() && *it == 0.0 ? static_cast<int>(it - labels.begin()) : -1;
}

/// Insertion sort: at most 8 cells.
void sortCells(uint16_t* cells, int n)
{
  for (int i = 1; i < n; ++i)
  {
    const uint16_t c = cells[i];
    int j = i;
    for (; j > 0 && cells[j - 1] > c; --j)
    {
      cells[j] = cells[j - 1];
    }
    cells[j] = c;
  }
}

uint16_t mostFrequentLabel(uint16_t* cells, int n, int background)
{
  sortCells(cells, n);
  uint16_t best = cells[0];
  int bestCount = 0;
  for (int i = 0; i < n;)
  {
    int j = i;
    while (j < n && cells[j] == cells[i])
    {
      ++j;
    }
    const int count = j - i;
    // Runs come in ascending code order: a later run wins only with more cells, or with as
    // many when it is not the background and the current best is.
    if (count > bestCount || (count == bestCount && best == background && cells[i] != background))
    {
      best = cells[i];
      bestCount = count;
    }
    i = j;
  }
  return best;
}

uint16_t reduce(uint16_t* cells, int n, Representation representation, bool labels, int background)
{
  if (representation == Representation::Linear)
  {
    uint32_t sum = 0;
    for (int i = 0; i < n; ++i)
    {
      sum += cells[i];
    }
    return static_cast<uint16_t>((2 * sum + static_cast<uint32_t>(n)) / (2 * static_cast<uint32_t>(n)));
  }
  if (labels)
  {
    return mostFrequentLabel(cells, n, background);
  }
  sortCells(cells, n);
  return cells[(n - 1) / 2];
}
} // namespace

std::vector<uint16_t> halveSlab(
  const VolumeView<uint16_t>& fine, Representation representation, const ValueCodec& codec, const TaskOptions& options)
{
  const Dims coarse = blockGridDims(fine.dims, 2);
  std::vector<uint16_t> out(voxelCount(coarse));
  const bool labels = codec.kind() == VolumeKind::Labels;
  const int background = backgroundCode(codec);
  parallelForRows(coarse.y, coarse.z, options,
    [&](int y, int z)
    {
      uint16_t cells[8];
      for (int x = 0; x < coarse.x; ++x)
      {
        int n = 0;
        for (int k = 2 * z; k < std::min(2 * z + 2, fine.dims.z); ++k)
          for (int j = 2 * y; j < std::min(2 * y + 2, fine.dims.y); ++j)
            for (int i = 2 * x; i < std::min(2 * x + 2, fine.dims.x); ++i)
              cells[n++] = fine.at(i, j, k);
        out[linearIndex(coarse, x, y, z)] = reduce(cells, n, representation, labels, background);
      }
    });
  return out;
}

std::vector<uint16_t> octantCodes(const SplitVoxel* voxels, const Dims& dims, const TaskOptions& options)
{
  const Dims fine = dims * 2;
  std::vector<uint16_t> out(voxelCount(fine));
  parallelFor(static_cast<size_t>(dims.z) * dims.y, options,
    [&](size_t begin, size_t end)
    {
      for (size_t zy = begin; zy < end; ++zy)
      {
        const int y = static_cast<int>(zy % dims.y);
        const int z = static_cast<int>(zy / dims.y);
        for (int x = 0; x < dims.x; ++x)
        {
          const SplitVoxel& voxel = voxels[linearIndex(dims, x, y, z)];
          const Plane plane = voxel.isSplit() ? decodePlane(voxel.plane) : Plane{};
          for (int k = 0; k < 2; ++k)
            for (int j = 0; j < 2; ++j)
              for (int i = 0; i < 2; ++i)
              {
                const glm::vec3 centre = (glm::vec3(i, j, k) + 0.5f) * 0.5f;
                const uint16_t code =
                  !voxel.isSplit() || planeDistance(plane, centre) > 0.0f ? voxel.front : voxel.back;
                out[linearIndex(fine, 2 * x + i, 2 * y + j, 2 * z + k)] = code;
              }
        }
      }
    });
  return out;
}

} // namespace svx
