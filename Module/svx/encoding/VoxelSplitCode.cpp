#include "VoxelSplitCode.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <utility>
#include <vector>

namespace svx::voxel_split
{

namespace
{

glm::vec3 voxelCentre(int i)
{
  return glm::vec3((i & 1) ? 0.75f : 0.25f, (i & 2) ? 0.75f : 0.25f, (i & 4) ? 0.75f : 0.25f);
}

/// The directions (a, b, c), each of -k..k, not all zero, z slowest.
std::vector<glm::vec3> latticeDirections(int k)
{
  std::vector<glm::vec3> directions;
  for (int c = -k; c <= k; ++c)
  {
    for (int b = -k; b <= k; ++b)
    {
      for (int a = -k; a <= k; ++a)
      {
        if (a != 0 || b != 0 || c != 0)
        {
          directions.push_back(glm::normalize(glm::vec3(a, b, c)));
        }
      }
    }
  }
  return directions;
}

/// The plane of widest margin between the voxels of `mask` and the others, among the
/// directions with components of -2..2 (which make every split that a plane can make of a
/// cube's corners); nothing when none separates them.
std::optional<Plane> widestPlane(uint8_t mask)
{
  std::optional<Plane> best;
  float bestMargin = 0.0f;
  for (const glm::vec3& n : latticeDirections(2))
  {
    float lowestFront = 1e9f, highestBack = -1e9f;
    for (int i = 0; i < 8; ++i)
    {
      const float s = glm::dot(n, voxelCentre(i) - glm::vec3(0.5f));
      if (mask & (1 << i))
      {
        lowestFront = std::min(lowestFront, s);
      }
      else
      {
        highestBack = std::max(highestBack, s);
      }
    }
    const float margin = lowestFront - highestBack;
    if (margin > bestMargin + 1e-6f)
    {
      bestMargin = margin;
      best = Plane{ n, -0.5f * (lowestFront + highestBack) };
    }
  }
  return best;
}

struct Tables
{
  std::array<uint32_t, CodeCount> words{};
  /// (word, code) sorted by word, for the uniform codes and for the split codes.
  std::vector<std::pair<uint32_t, uint8_t>> uniform, split;
  std::array<std::optional<uint32_t>, 256> splitOfMask{};
  std::vector<glm::vec3> directions = latticeDirections(1);

  Tables()
  {
    for (size_t k = 0; k < directions.size(); ++k)
    {
      for (int side = 0; side < 2; ++side)
      {
        const glm::vec3& n = directions[k];
        const SplitVoxel v = makeUniformVoxel(0, Plane{ n, (side == 0 ? 1.0f : -1.0f) * cubeSupport(n) });
        const auto code = static_cast<uint8_t>(1 + 2 * k + static_cast<size_t>(side));
        words[code] = v.plane;
        uniform.emplace_back(v.plane, code);
      }
    }
    int code = FirstSplitCode;
    for (int mask = 1; mask < 255; ++mask)
    {
      if (const std::optional<Plane> plane = widestPlane(static_cast<uint8_t>(mask)))
      {
        if (code == CodeCount)
        {
          throw std::logic_error("voxel_split: more splits than SplitCodes");
        }
        const uint32_t word = encodePlane(*plane);
        splitOfMask[static_cast<size_t>(mask)] = word;
        words[static_cast<size_t>(code)] = word;
        split.emplace_back(word, static_cast<uint8_t>(code));
        ++code;
      }
    }
    if (code != CodeCount)
    {
      throw std::logic_error("voxel_split: fewer splits than SplitCodes");
    }
    std::sort(uniform.begin(), uniform.end());
    std::sort(split.begin(), split.end());
  }
};

const Tables& tables()
{
  static const Tables t;
  return t;
}

std::optional<uint8_t> find(const std::vector<std::pair<uint32_t, uint8_t>>& table, uint32_t word)
{
  const auto it = std::lower_bound(
    table.begin(), table.end(), word, [](const std::pair<uint32_t, uint8_t>& e, uint32_t w) { return e.first < w; });
  if (it == table.end() || it->first != word)
  {
    return std::nullopt;
  }
  return it->second;
}

} // namespace

uint8_t frontMask(const Plane& plane)
{
  uint8_t mask = 0;
  for (int i = 0; i < 8; ++i)
  {
    if (planeDistance(plane, voxelCentre(i)) > 0.0f)
    {
      mask = static_cast<uint8_t>(mask | (1 << i));
    }
  }
  return mask;
}

std::optional<uint32_t> splitWord(uint8_t mask)
{
  return tables().splitOfMask[mask];
}

uint32_t uniformWord(const glm::vec3& normal, float offset)
{
  const Tables& t = tables();
  size_t nearest = 0;
  for (size_t k = 1; k < t.directions.size(); ++k)
  {
    if (glm::dot(t.directions[k], normal) > glm::dot(t.directions[nearest], normal))
    {
      nearest = k;
    }
  }
  return t.words[1 + 2 * nearest + (offset >= 0.0f ? 0 : 1)];
}

std::optional<uint8_t> encode(const SplitVoxel& voxel)
{
  if (!voxel.hasPlane())
  {
    return uint8_t{ 0 };
  }
  return find(voxel.isSplit() ? tables().split : tables().uniform, voxel.plane);
}

const std::array<uint32_t, CodeCount>& codeWords()
{
  return tables().words;
}

} // namespace svx::voxel_split
