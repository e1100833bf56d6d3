#include "BlockFit.h"

#include <algorithm>

namespace svx
{

bool planeFromMoments(const ClassMoments& front, const ClassMoments& back, float minSeparation, Plane& plane)
{
  if (front.count == 0 || back.count == 0)
  {
    return false;
  }
  const glm::vec3 pf = front.barycentre();
  const glm::vec3 pb = back.barycentre();
  const glm::vec3 diff = pf - pb;
  const float separation = glm::length(diff);
  if (!(separation > 0.0f) || separation < minSeparation)
  {
    return false;
  }
  plane.normal = diff / separation;
  const float share = static_cast<float>(back.count) / static_cast<float>(front.count + back.count);
  const glm::vec3 through = pb + diff * share;
  plane.offset = -glm::dot(plane.normal, through - glm::vec3(0.5f));
  return true;
}

BlockFitter::BlockFitter(VolumeKind kind, const FitParameters& params, double intensityThresholdCodes)
  : Kind(kind)
  , Params(params)
  , ThresholdCodes(intensityThresholdCodes)
{
}

SplitVoxel BlockFitter::fit(const FitWindow& window)
{
  return Kind == VolumeKind::Labels ? fitLabels(window) : fitIntensity(window);
}

SplitVoxel BlockFitter::fitLabels(const FitWindow& window)
{
  Tallies.clear();
  for (const WindowVoxel& v : window.voxels())
  {
    auto it = std::find_if(Tallies.begin(), Tallies.end(), [&](const LabelTally& t) { return t.code == v.code; });
    if (it == Tallies.end())
    {
      Tallies.push_back({ v.code, 0, {} });
      it = Tallies.end() - 1;
    }
    it->moments.add(v.position);
    it->inBlock += v.inBlock ? 1 : 0;
  }
  // Only labels the block holds may be kept; among them, the most frequent in the window.
  Tallies.erase(std::remove_if(Tallies.begin(), Tallies.end(), [](const LabelTally& t) { return t.inBlock == 0; }),
    Tallies.end());
  if (Tallies.empty())
  {
    return SplitVoxel{};
  }
  const auto moreFrequent = [](const LabelTally& a, const LabelTally& b) {
    return a.moments.count != b.moments.count ? a.moments.count > b.moments.count : a.code < b.code;
  };
  if (Tallies.size() > 2)
  {
    std::partial_sort(Tallies.begin(), Tallies.begin() + 2, Tallies.end(), moreFrequent);
  }
  else
  {
    std::sort(Tallies.begin(), Tallies.end(), moreFrequent);
  }
  if (Tallies.size() == 1)
  {
    return makeUniformVoxel(Tallies[0].code);
  }
  const LabelTally& first = Tallies[0];
  const LabelTally& second = Tallies[1];
  Plane plane;
  const float minSeparation = static_cast<float>(Params.separationThreshold / window.blockSize());
  if (!planeFromMoments(first.moments, second.moments, minSeparation, plane))
  {
    return makeUniformVoxel(first.code);
  }
  return makeSplitVoxel(plane, first.code, second.code);
}

uint16_t BlockFitter::blockMedian(const FitWindow& window)
{
  BlockCodes.clear();
  for (const WindowVoxel& v : window.voxels())
  {
    if (v.inBlock)
    {
      BlockCodes.push_back(v.code);
    }
  }
  const auto mid = BlockCodes.begin() + (BlockCodes.size() - 1) / 2;
  std::nth_element(BlockCodes.begin(), mid, BlockCodes.end());
  return *mid;
}

SplitVoxel BlockFitter::fitIntensity(const FitWindow& window)
{
  const std::vector<WindowVoxel>& voxels = window.voxels();
  if (voxels.empty())
  {
    return SplitVoxel{};
  }
  Sorted.clear();
  for (const WindowVoxel& v : voxels)
  {
    Sorted.push_back(v.code);
  }
  std::sort(Sorted.begin(), Sorted.end());
  const size_t n = Sorted.size();
  if (Sorted.front() == Sorted.back() || static_cast<double>(Sorted.back() - Sorted.front()) < ThresholdCodes)
  {
    return makeUniformVoxel(blockMedian(window));
  }

  // 1-D 2-means on sorted values: each cluster is a run, split at k (values <= cut go low).
  double total = 0.0;
  for (uint16_t c : Sorted)
  {
    total += c;
  }
  double meanLow = Sorted.front();
  double meanHigh = Sorted.back();
  size_t k = 0;
  for (int iteration = 0; iteration < Params.maxIterations; ++iteration)
  {
    const double cut = 0.5 * (meanLow + meanHigh);
    const size_t split =
      std::upper_bound(Sorted.begin(), Sorted.end(), cut, [](double c, uint16_t v) { return c < v; }) - Sorted.begin();
    if (split == k || split == 0 || split == n)
    {
      break;
    }
    k = split;
    double low = 0.0;
    for (size_t i = 0; i < k; ++i)
    {
      low += Sorted[i];
    }
    meanLow = low / static_cast<double>(k);
    meanHigh = (total - low) / static_cast<double>(n - k);
  }
  if (k == 0 || meanHigh - meanLow < ThresholdCodes)
  {
    return makeUniformVoxel(blockMedian(window));
  }
  const uint16_t back = Sorted[(k - 1) / 2];
  const uint16_t front = Sorted[k + (n - k - 1) / 2];
  const uint16_t lastLow = Sorted[k - 1];

  ClassMoments high;
  ClassMoments low;
  for (const WindowVoxel& v : voxels)
  {
    (v.code > lastLow ? high : low).add(v.position);
  }
  Plane plane;
  const float minSeparation = static_cast<float>(Params.separationThreshold / window.blockSize());
  if (!planeFromMoments(high, low, minSeparation, plane))
  {
    return makeUniformVoxel(blockMedian(window));
  }
  return makeSplitVoxel(plane, front, back);
}

} // namespace svx
