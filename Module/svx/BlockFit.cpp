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
  const std::vector<uint16_t>& codes = window.codes();
  for (size_t i = 0; i < codes.size(); ++i)
  {
    const uint16_t code = codes[i];
    auto it = std::find_if(Tallies.begin(), Tallies.end(), [&](const LabelTally& t) { return t.code == code; });
    if (it == Tallies.end())
    {
      Tallies.push_back({ code, 0, {} });
      it = Tallies.end() - 1;
    }
    it->moments.add(window.position(i));
    it->inBlock += window.inBlock(i) ? 1 : 0;
  }
  // Only labels the block holds may be kept; among them, the most frequent in the window.
  Tallies.erase(
    std::remove_if(Tallies.begin(), Tallies.end(), [](const LabelTally& t) { return t.inBlock == 0; }), Tallies.end());
  if (Tallies.empty())
  {
    return SplitVoxel{};
  }
  const auto moreFrequent = [](const LabelTally& a, const LabelTally& b)
  { return a.moments.count != b.moments.count ? a.moments.count > b.moments.count : a.code < b.code; };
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
  const std::vector<uint16_t>& codes = window.codes();
  for (size_t i = 0; i < codes.size(); ++i)
  {
    if (window.inBlock(i))
    {
      BlockCodes.push_back(codes[i]);
    }
  }
  return lowerMedian(BlockCodes);
}

uint16_t BlockFitter::lowerMedian(std::vector<uint16_t>& values)
{
  const auto mid = values.begin() + (values.size() - 1) / 2;
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

SplitVoxel BlockFitter::fitIntensity(const FitWindow& window)
{
  const std::vector<uint16_t>& codes = window.codes();
  const size_t n = codes.size();
  if (n == 0)
  {
    return SplitVoxel{};
  }
  const auto [lowest, highest] = std::minmax_element(codes.begin(), codes.end());
  if (*lowest == *highest || static_cast<double>(*highest - *lowest) < ThresholdCodes)
  {
    return makeUniformVoxel(blockMedian(window));
  }
  uint64_t total = 0;
  for (uint16_t c : codes)
  {
    total += c;
  }

  // 1-D 2-means from the min and max. Codes are integers, so "at most the cut" is "at most
  // floor(cut)": integer sums over the contiguous codes, which the compiler vectorises.
  double meanLow = *lowest;
  double meanHigh = *highest;
  uint32_t cut = static_cast<uint32_t>(0.5 * (meanLow + meanHigh));
  size_t lowCount = 0;
  for (int iteration = 0; iteration < Params.maxIterations; ++iteration)
  {
    uint64_t count = 0;
    uint64_t lowSum = 0;
    for (uint16_t c : codes)
    {
      const uint32_t low = c <= cut;
      count += low;
      lowSum += low * c;
    }
    if (count == lowCount || count == 0 || count == n)
    {
      break;
    }
    lowCount = count;
    meanLow = static_cast<double>(lowSum) / static_cast<double>(count);
    meanHigh = static_cast<double>(total - lowSum) / static_cast<double>(n - count);
    if (iteration + 1 < Params.maxIterations)
    {
      cut = static_cast<uint32_t>(0.5 * (meanLow + meanHigh));
    }
  }
  if (lowCount == 0 || meanHigh - meanLow < ThresholdCodes)
  {
    return makeUniformVoxel(blockMedian(window));
  }

  LowCodes.clear();
  HighCodes.clear();
  ClassMoments high;
  ClassMoments low;
  for (size_t i = 0; i < n; ++i)
  {
    if (codes[i] <= cut)
    {
      LowCodes.push_back(codes[i]);
      low.add(window.position(i));
    }
    else
    {
      HighCodes.push_back(codes[i]);
      high.add(window.position(i));
    }
  }
  const uint16_t back = lowerMedian(LowCodes);
  const uint16_t front = lowerMedian(HighCodes);
  Plane plane;
  const float minSeparation = static_cast<float>(Params.separationThreshold / window.blockSize());
  if (!planeFromMoments(high, low, minSeparation, plane))
  {
    return makeUniformVoxel(blockMedian(window));
  }
  return makeSplitVoxel(plane, front, back);
}

} // namespace svx
