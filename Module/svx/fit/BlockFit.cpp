#include "BlockFit.h"

#include "WindowKernels.h"

#include <algorithm>
#include <cmath>
#include <tuple>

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

namespace
{
/// The unit cube cut by planes of one normal: with every component made positive (mirroring
/// the cube), the front of n . (x - 0.5) + d > 0 is a . y > sum(a) / 2 - d.
struct CubeCut
{
  double a[3];
  double halfSum = 0.0;

  explicit CubeCut(const glm::vec3& normal)
  {
    for (int i = 0; i < 3; ++i)
    {
      // A component of 0 would divide by 0 below; 1e-3 moves the share by at most 1e-3.
      a[i] = std::max(static_cast<double>(glm::abs(normal[i])), 1e-3);
      halfSum += 0.5 * a[i];
    }
  }

  /// The share of the cube in front of the plane of offset d, and its derivative in d (the
  /// plane's area in the cube): inclusion-exclusion over the cube's corners.
  std::pair<double, double> front(double d) const
  {
    const double t = halfSum - d;
    double below = 0.0, area = 0.0;
    for (int corner = 0; corner < 8; ++corner)
    {
      double s = t;
      int bits = 0;
      for (int i = 0; i < 3; ++i)
      {
        if (corner & (1 << i))
        {
          s -= a[i];
          ++bits;
        }
      }
      if (s > 0.0)
      {
        const double sign = bits % 2 ? -1.0 : 1.0;
        below += sign * s * s * s;
        area += sign * s * s;
      }
    }
    const double product = a[0] * a[1] * a[2];
    return { 1.0 - std::clamp(below / (6.0 * product), 0.0, 1.0), std::max(area / (2.0 * product), 0.0) };
  }
};
} // namespace

Plane keepingShares(const Plane& plane, float frontShare)
{
  // Newton's method on the share, which grows with d, kept inside a bracket that halves
  // whenever a step would leave it.
  const CubeCut cut(plane.normal);
  const double support = cubeSupport(plane.normal);
  double lo = -support, hi = support, d = 0.0;
  for (int i = 0; i < 40; ++i)
  {
    const auto [share, slope] = cut.front(d);
    const double error = share - frontShare;
    if (std::abs(error) < 1e-6)
    {
      break;
    }
    (error < 0.0 ? lo : hi) = d;
    const double step = slope > 0.0 ? d - error / slope : lo - 1.0;
    d = step > lo && step < hi ? step : 0.5 * (lo + hi);
  }
  Plane kept = plane;
  kept.offset = static_cast<float>(d);
  return kept;
}

Plane placedBy(PlanePlacement placement, const Plane& plane, const ClassMoments& front, const ClassMoments& back)
{
  if (placement == PlanePlacement::Barycentres)
  {
    return plane;
  }
  Plane kept = keepingShares(plane, static_cast<float>(front.count) / static_cast<float>(front.count + back.count));
  // The offsets of the planes through either barycentre (the front's is the smaller one when
  // the normal points from the back barycentre to the front one).
  const float throughFront = -glm::dot(plane.normal, front.barycentre() - glm::vec3(0.5f));
  const float throughBack = -glm::dot(plane.normal, back.barycentre() - glm::vec3(0.5f));
  kept.offset = glm::clamp(kept.offset, std::min(throughFront, throughBack), std::max(throughFront, throughBack));
  return kept;
}

SplitVoxel uniformNear(uint16_t code, const Plane& plane)
{
  return glm::abs(plane.offset) <= cubeSupport(plane.normal) ? makeUniformVoxel(code, plane) : makeUniformVoxel(code);
}

namespace
{

/// Moments of the voxels holding either label of a split voxel: over the block's own voxels
/// and over the whole window.
void splitClassMoments(const FitWindow& window, uint16_t front, uint16_t back, ClassMoments& blockFront,
  ClassMoments& blockBack, ClassMoments& windowFront, ClassMoments& windowBack)
{
  const std::vector<uint16_t>& codes = window.codes();
  const int16_t* xs = window.xs();
  const int16_t* ys = window.ys();
  const int16_t* zs = window.zs();
  const auto sums = [&](auto&& indices, ClassMoments& f, ClassMoments& b)
  {
    glm::ivec3 fs(0), bs(0);
    int fc = 0, bc = 0;
    indices(
      [&](size_t i)
      {
        const int isFront = codes[i] == front;
        const int isBack = codes[i] == back;
        const glm::ivec3 p(xs[i], ys[i], zs[i]);
        fs += isFront * p;
        bs += isBack * p;
        fc += isFront;
        bc += isBack;
      });
    f = { glm::vec3(fs) * window.columnScale(), fc };
    b = { glm::vec3(bs) * window.columnScale(), bc };
  };
  sums(
    [&](auto&& visit)
    {
      for (const uint32_t i : window.blockIndices())
      {
        visit(i);
      }
    },
    blockFront, blockBack);
  sums(
    [&](auto&& visit)
    {
      for (size_t i = 0; i < codes.size(); ++i)
      {
        visit(i);
      }
    },
    windowFront, windowBack);
}

/// Counts window voxel i for its label.
void tallyLabel(const FitWindow& window, size_t i, bool inBlock, std::vector<LabelTally>& tallies)
{
  const uint16_t code = window.codes()[i];
  auto it = std::find_if(tallies.begin(), tallies.end(), [&](const LabelTally& t) { return t.code == code; });
  if (it == tallies.end())
  {
    tallies.push_back({ code, 0, 0, glm::ivec3(0) });
    it = tallies.end() - 1;
  }
  it->columns += glm::ivec3(window.xs()[i], window.ys()[i], window.zs()[i]);
  ++it->count;
  it->inBlock += inBlock ? 1 : 0;
}

/// The block's own plane `place`, turned to the window's `direction` when the window gives one
/// that faces the same way: through the block's point between its classes, whose shares it keeps.
Plane steadied(
  const Plane& place, const Plane& direction, bool hasDirection, const ClassMoments& front, const ClassMoments& back)
{
  if (!hasDirection || glm::dot(direction.normal, place.normal) <= 0.0f)
  {
    return place;
  }
  const glm::vec3 pf = front.barycentre();
  const glm::vec3 pb = back.barycentre();
  const float share = static_cast<float>(back.count) / static_cast<float>(front.count + back.count);
  const glm::vec3 through = pb + (pf - pb) * share;
  Plane plane;
  plane.normal = direction.normal;
  plane.offset = -glm::dot(plane.normal, through - glm::vec3(0.5f));
  return plane;
}

} // namespace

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

SplitVoxel BlockFitter::fitBlockInWindow(const FitWindow& window)
{
  if (Kind == VolumeKind::Intensity)
  {
    return fitIntensityBlockInWindow(window);
  }
  const SplitVoxel own = fitBlockLabels(window);
  if (!own.isSplit())
  {
    SplitVoxel uniform = own;
    const SplitVoxel seen = fitLabels(window);
    uniform.plane = seen.hasPlane() ? seen.plane : 0u;
    return uniform;
  }
  ClassMoments blockFront, blockBack, windowFront, windowBack;
  splitClassMoments(window, own.front, own.back, blockFront, blockBack, windowFront, windowBack);
  const float minSeparation = static_cast<float>(Params.separationThreshold / window.blockSize());
  Plane direction;
  Plane place;
  if (!planeFromMoments(blockFront, blockBack, 0.0f, place))
  {
    return own;
  }
  const bool windowDirection = planeFromMoments(windowFront, windowBack, minSeparation, direction);
  const Plane plane = steadied(place, direction, windowDirection, blockFront, blockBack);
  return makeSplitVoxel(placedBy(Params.planePlacement, plane, blockFront, blockBack), own.front, own.back);
}

SplitVoxel BlockFitter::fitLabels(const FitWindow& window)
{
  Tallies.clear();
  const std::vector<uint16_t>& codes = window.codes();
  if (!codes.empty() && std::all_of(codes.begin(), codes.end(), [&](uint16_t c) { return c == codes.front(); }))
  {
    return makeUniformVoxel(codes.front());
  }
  for (size_t i = 0; i < codes.size(); ++i)
  {
    tallyLabel(window, i, window.inBlock(i), Tallies);
  }
  return chooseLabels(window);
}

SplitVoxel BlockFitter::fitBlockLabels(const FitWindow& window)
{
  Tallies.clear();
  for (const uint32_t i : window.blockIndices())
  {
    tallyLabel(window, i, true, Tallies);
  }
  return chooseLabels(window);
}

SplitVoxel BlockFitter::chooseLabels(const FitWindow& window)
{
  if (Tallies.empty())
  {
    return SplitVoxel{};
  }
  if (Tallies.size() == 1)
  {
    return makeUniformVoxel(Tallies[0].code);
  }
  // Only labels the block holds may be kept; among them, the most frequent in the window.
  const auto moreFrequent = [](const LabelTally& a, const LabelTally& b)
  {
    const bool aIn = a.inBlock > 0, bIn = b.inBlock > 0;
    if (aIn != bIn)
    {
      return aIn;
    }
    return a.count != b.count ? a.count > b.count : a.code < b.code;
  };
  std::partial_sort(Tallies.begin(), Tallies.begin() + 2, Tallies.end(), moreFrequent);
  const LabelTally& first = Tallies[0];
  if (first.inBlock == 0)
  {
    return SplitVoxel{};
  }
  const float minSeparation = static_cast<float>(Params.separationThreshold / window.blockSize());
  const float scale = window.columnScale();
  Plane plane;
  if (Tallies[1].inBlock == 0)
  {
    // One label in the block, another in the window around it: the block stays uniform and keeps
    // the boundary's plane for shading.
    return planeFromMoments(first.moments(scale), Tallies[1].moments(scale), minSeparation, plane)
      ? uniformNear(first.code, plane)
      : makeUniformVoxel(first.code);
  }
  if (!planeFromMoments(first.moments(scale), Tallies[1].moments(scale), minSeparation, plane))
  {
    return makeUniformVoxel(first.code);
  }
  return makeSplitVoxel(plane, first.code, Tallies[1].code);
}

uint16_t BlockFitter::blockValue(const FitWindow& window)
{
  BlockCodes.clear();
  const std::vector<uint16_t>& codes = window.codes();
  for (const uint32_t i : window.blockIndices())
  {
    BlockCodes.push_back(codes[i]);
  }
  return blockCodesValue();
}

SplitVoxel BlockFitter::uniformBlock(const SlabView<uint16_t>& codes, const Dims& block, int blockSize)
{
  BlockCodes.clear();
  const Dims lo = block * blockSize;
  const Dims hi = glm::min(lo + blockSize, codes.dims);
  for (int z = lo.z; z < hi.z; ++z)
  {
    for (int y = lo.y; y < hi.y; ++y)
    {
      const uint16_t* row = &codes.at(0, y, z);
      BlockCodes.insert(BlockCodes.end(), row + lo.x, row + hi.x);
    }
  }
  return makeUniformVoxel(blockCodesValue());
}

uint16_t BlockFitter::blockCodesValue()
{
  if (Params.intensityValue == IntensityValue::Mean)
  {
    uint64_t sum = 0;
    for (const uint16_t c : BlockCodes)
    {
      sum += c;
    }
    const uint64_t n = BlockCodes.size();
    return n == 0 ? 0 : static_cast<uint16_t>((sum + n / 2) / n);
  }
  if (BlockCodes.size() > 64)
  {
    const auto mid = BlockCodes.begin() + (BlockCodes.size() - 1) / 2;
    std::nth_element(BlockCodes.begin(), mid, BlockCodes.end());
    return *mid;
  }
  // Small blocks (8 codes for N = 2): an insertion sort beats selection.
  for (size_t i = 1; i < BlockCodes.size(); ++i)
  {
    const uint16_t c = BlockCodes[i];
    size_t j = i;
    for (; j > 0 && BlockCodes[j - 1] > c; --j)
    {
      BlockCodes[j] = BlockCodes[j - 1];
    }
    BlockCodes[j] = c;
  }
  return BlockCodes[(BlockCodes.size() - 1) / 2];
}

std::pair<uint16_t, uint16_t> BlockFitter::clusterMedians(
  const std::vector<uint16_t>& codes, uint16_t lowest, uint16_t highest, uint32_t cut, size_t lowCount)
{
  const size_t n = codes.size();
  const size_t lowRank = (lowCount - 1) / 2;
  const size_t highRank = lowCount + (n - lowCount - 1) / 2;
  const size_t range = static_cast<size_t>(highest - lowest) + 1;
  if (range <= 1024)
  {
    Histogram.assign(range, 0);
    for (uint16_t c : codes)
    {
      ++Histogram[c - lowest];
    }
    std::pair<uint16_t, uint16_t> medians{ lowest, highest };
    size_t seen = 0;
    size_t v = 0;
    for (; v < range && (seen += Histogram[v]) <= lowRank; ++v)
    {
    }
    medians.first = static_cast<uint16_t>(lowest + v);
    for (; seen <= highRank && ++v < range;)
    {
      seen += Histogram[v];
    }
    medians.second = static_cast<uint16_t>(lowest + std::min(v, range - 1));
    return medians;
  }
  // Wide ranges (16-bit data): partition, then select in each cluster.
  BlockCodes.clear();
  HighCodes.clear();
  for (uint16_t c : codes)
  {
    (c <= cut ? BlockCodes : HighCodes).push_back(c);
  }
  std::nth_element(BlockCodes.begin(), BlockCodes.begin() + lowRank, BlockCodes.end());
  const size_t inHigh = highRank - lowCount;
  std::nth_element(HighCodes.begin(), HighCodes.begin() + inHigh, HighCodes.end());
  return { BlockCodes[lowRank], HighCodes[inHigh] };
}

bool BlockFitter::clusterIntensities(const FitWindow& window, IntensityClusters& clusters)
{
  const std::vector<uint16_t>& codes = window.codes();
  const size_t n = codes.size();
  const kernels::CodeSummary summary = kernels::summarize(codes.data(), n);
  const uint16_t lowest = static_cast<uint16_t>(summary.lowest);
  const uint16_t highest = static_cast<uint16_t>(summary.highest);
  if (lowest == highest || static_cast<double>(highest - lowest) < ThresholdCodes)
  {
    return false;
  }

  // 1-D 2-means from the min and max. Codes are integers, so "at most the cut" is "at most
  // floor(cut)": each step is one branch-free pass over the codes.
  const double total = static_cast<double>(summary.sum);
  double meanLow = lowest;
  double meanHigh = highest;
  uint32_t cut = static_cast<uint32_t>(0.5 * (meanLow + meanHigh));
  size_t lowCount = 0;
  for (int iteration = 0; iteration < Params.maxIterations; ++iteration)
  {
    uint32_t count = 0;
    uint64_t lowSum = 0;
    kernels::countAtMost(codes.data(), n, cut, count, lowSum);
    if (count == lowCount || count == 0 || count == n)
    {
      break;
    }
    lowCount = count;
    meanLow = static_cast<double>(lowSum) / static_cast<double>(count);
    meanHigh = (total - static_cast<double>(lowSum)) / static_cast<double>(n - count);
    if (iteration + 1 < Params.maxIterations)
    {
      cut = static_cast<uint32_t>(0.5 * (meanLow + meanHigh));
    }
  }
  if (lowCount == 0 || meanHigh - meanLow < ThresholdCodes)
  {
    return false;
  }
  clusters.cut = cut;
  if (Params.intensityValue == IntensityValue::Mean)
  {
    // The loop's last means are those of the final cut's clusters.
    clusters.low = static_cast<uint16_t>(std::lround(meanLow));
    clusters.high = static_cast<uint16_t>(std::lround(meanHigh));
  }
  else
  {
    std::tie(clusters.low, clusters.high) = clusterMedians(codes, lowest, highest, cut, lowCount);
  }
  // Barycentres in exact integer sums, without branches: the high class's sums, and the low
  // class's by difference.
  const glm::ivec4 above = kernels::sumsAbove(codes.data(), window.xs(), window.ys(), window.zs(), n, cut);
  clusters.highMoments.sum = glm::vec3(glm::ivec3(above)) * window.columnScale();
  clusters.highMoments.count = above.w;
  clusters.lowMoments.sum = glm::vec3(window.columnSum() - glm::ivec3(above)) * window.columnScale();
  clusters.lowMoments.count = static_cast<int>(n) - above.w;
  return true;
}

SplitVoxel BlockFitter::fitIntensity(const FitWindow& window)
{
  IntensityClusters clusters;
  if (window.size() == 0)
  {
    return SplitVoxel{};
  }
  Plane plane;
  const float minSeparation = static_cast<float>(Params.separationThreshold / window.blockSize());
  if (!clusterIntensities(window, clusters) ||
    !planeFromMoments(clusters.highMoments, clusters.lowMoments, minSeparation, plane))
  {
    return makeUniformVoxel(blockValue(window));
  }
  return makeSplitVoxel(plane, clusters.high, clusters.low);
}

SplitVoxel BlockFitter::fitIntensityBlockInWindow(const FitWindow& window)
{
  IntensityClusters clusters;
  if (window.size() == 0)
  {
    return SplitVoxel{};
  }
  if (!clusterIntensities(window, clusters))
  {
    return makeUniformVoxel(blockValue(window));
  }
  // The window's classes and values, which the noise of a few voxels cannot sway; where the
  // boundary crosses the block from the block's own voxels of each class.
  const std::vector<uint16_t>& codes = window.codes();
  const int16_t* xs = window.xs();
  const int16_t* ys = window.ys();
  const int16_t* zs = window.zs();
  glm::ivec3 highColumns(0), lowColumns(0);
  int highCount = 0, lowCount = 0;
  for (const uint32_t i : window.blockIndices())
  {
    const glm::ivec3 p(xs[i], ys[i], zs[i]);
    if (codes[i] > clusters.cut)
    {
      highColumns += p;
      ++highCount;
    }
    else
    {
      lowColumns += p;
      ++lowCount;
    }
  }
  const ClassMoments high{ glm::vec3(highColumns) * window.columnScale(), highCount };
  const ClassMoments low{ glm::vec3(lowColumns) * window.columnScale(), lowCount };
  const float minSeparation = static_cast<float>(Params.separationThreshold / window.blockSize());
  Plane direction;
  const bool windowDirection = planeFromMoments(clusters.highMoments, clusters.lowMoments, minSeparation, direction);
  if (high.count == 0 || low.count == 0)
  {
    const uint16_t value = blockValue(window);
    return windowDirection ? uniformNear(value, direction) : makeUniformVoxel(value);
  }
  Plane place;
  if (!planeFromMoments(high, low, 0.0f, place))
  {
    return makeUniformVoxel(blockValue(window));
  }
  const Plane plane = steadied(place, direction, windowDirection, high, low);
  return makeSplitVoxel(placedBy(Params.planePlacement, plane, high, low), clusters.high, clusters.low);
}

} // namespace svx
