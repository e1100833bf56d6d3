// The direct coarse fit of labels: label statistics merged level by level equal a count over each
// cell's input block, and the planes fitted to them follow the input (a half-space, thin tubes).
#include "svx/octree/Conversion.h"
#include "svx/fit/DirectLabelFit.h"
#include "svx/fit/LabelStatistics.h"
#include "svx/input/Phantoms.h"
#include "svx/resample/Resample.h"
#include "svx/store/VolumeInfoJson.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

namespace
{
std::vector<uint16_t> makeCodes(const svx::Dims& dims, const std::function<uint16_t(const glm::ivec3&)>& f)
{
  std::vector<uint16_t> v(svx::voxelCount(dims));
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x)
        v[svx::linearIndex(dims, x, y, z)] = f(glm::ivec3(x, y, z));
  return v;
}

struct BlockCount
{
  uint64_t count = 0;
  svx::PositionColumns columns{ 0 };
};

/// Every label of the block of cell c at level L, counted voxel by voxel.
std::map<uint16_t, BlockCount> countBlock(
  const std::vector<uint16_t>& codes, const svx::Dims& dims, int level, const svx::Dims& c)
{
  const int edge = 1 << level;
  std::map<uint16_t, BlockCount> counts;
  const svx::Dims lo = c * edge;
  const svx::Dims hi = glm::min(lo + edge, dims);
  for (int z = lo.z; z < hi.z; ++z)
    for (int y = lo.y; y < hi.y; ++y)
      for (int x = lo.x; x < hi.x; ++x)
      {
        BlockCount& b = counts[codes[svx::linearIndex(dims, x, y, z)]];
        ++b.count;
        b.columns += int64_t(2) * svx::PositionColumns(svx::Dims(x, y, z) - lo) + int64_t(1);
      }
  return counts;
}

/// Level 1 from the input, then every level up to `top` merged from the one below.
std::vector<svx::LabelStatisticsRows> statisticsUpTo(const std::vector<uint16_t>& codes, const svx::Dims& dims, int top)
{
  std::vector<svx::LabelStatisticsRows> levels;
  const svx::Dims level1 = svx::levelDims(dims, 1);
  levels.push_back(svx::blockLabelStatistics(svx::VolumeView<uint16_t>{ codes.data(), dims }, 2, 0, level1.z));
  for (int level = 2; level <= top; ++level)
  {
    const svx::Dims d = svx::levelDims(dims, level);
    levels.push_back(svx::mergeLabelStatistics(levels.back(), d, 0, d.z));
  }
  return levels;
}

svx::OctreeOptions withCoarseFit(svx::CoarseFit fit)
{
  svx::OctreeOptions octree;
  octree.brickSize = 8;
  octree.fit.coarseFit = fit;
  return octree;
}
} // namespace

TEST(LabelStatistics, MergedLevelsEqualACountOverEachBlock)
{
  // Four labels (what a cell keeps) in irregular regions, on a grid no level divides evenly.
  const svx::Dims dims(37, 29, 23);
  const std::vector<uint16_t> codes = makeCodes(dims,
    [](const glm::ivec3& p) -> uint16_t
    {
      const int a = (p.x * 7 + p.y * 3 + p.z * 5) % 11;
      return static_cast<uint16_t>(a < 4 ? 0 : a < 7 ? 1 : a < 9 ? 2 : 3);
    });
  const std::vector<svx::LabelStatisticsRows> levels = statisticsUpTo(codes, dims, 5);
  for (const svx::LabelStatisticsRows& rows : levels)
  {
    const svx::Dims d = svx::levelDims(dims, rows.level);
    ASSERT_EQ(rows.dims, d);
    for (int z = 0; z < d.z; ++z)
      for (int y = 0; y < d.y; ++y)
        for (int x = 0; x < d.x; ++x)
        {
          const std::map<uint16_t, BlockCount> truth = countBlock(codes, dims, rows.level, svx::Dims(x, y, z));
          const size_t c = rows.cell(x, y, z);
          ASSERT_EQ(rows.labelCount(c), static_cast<int>(truth.size())) << "level " << rows.level;
          const svx::LabelMoment* labels = rows.labels(c);
          for (int l = 0; l < rows.labelCount(c); ++l)
          {
            const BlockCount& t = truth.at(labels[l].code);
            EXPECT_EQ(labels[l].count, t.count);
            EXPECT_EQ(labels[l].columns, t.columns) << "level " << rows.level;
            if (l > 0)
            {
              EXPECT_GE(labels[l - 1].count, labels[l].count) << "most frequent first";
            }
          }
        }
  }
}

TEST(LabelStatistics, CellsKeepTheirMostFrequentLabels)
{
  // Nine labels in slabs of growing thickness along x: the first cell of level 4 covers six of
  // them and keeps four, the most frequent one first and exactly counted.
  const svx::Dims dims(48, 16, 16);
  const int starts[] = { 0, 1, 3, 6, 10, 15, 21, 28, 36, 48 };
  const std::vector<uint16_t> codes = makeCodes(dims,
    [&](const glm::ivec3& p)
    {
      uint16_t label = 0;
      while (p.x >= starts[label + 1])
        ++label;
      return label;
    });
  const svx::LabelStatisticsRows top = statisticsUpTo(codes, dims, 4).back();
  ASSERT_EQ(top.dims, svx::Dims(3, 1, 1));
  for (int x = 0; x < 3; ++x)
  {
    std::map<uint16_t, BlockCount> truth = countBlock(codes, dims, 4, svx::Dims(x, 0, 0));
    const size_t c = top.cell(x, 0, 0);
    ASSERT_EQ(top.labelCount(c), std::min<int>(svx::TopLabels, static_cast<int>(truth.size())));
    for (int l = 0; l < top.labelCount(c); ++l)
    {
      const svx::LabelMoment& m = top.labels(c)[l];
      EXPECT_LE(m.count, truth.at(m.code).count);
    }
    // The most frequent label of the block comes first, exactly counted.
    const auto mostFrequent = std::max_element(
      truth.begin(), truth.end(), [](const auto& a, const auto& b) { return a.second.count < b.second.count; });
    EXPECT_EQ(top.labels(c)[0].code, mostFrequent->first);
    EXPECT_EQ(top.labels(c)[0].count, mostFrequent->second.count);
  }
}

TEST(LabelStatistics, ByteFormPackedRowsAndRowRangesRoundTrip)
{
  const svx::Dims dims(19, 11, 13);
  const std::vector<uint16_t> codes =
    makeCodes(dims, [](const glm::ivec3& p) { return static_cast<uint16_t>((p.x / 3 + p.y / 2 + p.z) % 6 + 250); });
  const svx::LabelStatisticsRows rows = statisticsUpTo(codes, dims, 1).front();
  svx::LabelStatisticsRows joined = rows.rows(0, 2);
  joined.append(rows.rows(2, 5));
  joined.append(rows.rows(5, rows.dims.z));
  const std::vector<uint8_t> bytes = svx::encodeLabelStatistics(rows);
  EXPECT_EQ(svx::encodeLabelStatistics(joined), bytes);
  const svx::LabelStatisticsRows back = svx::decodeLabelStatistics(bytes, 1, 0, rows.dims);
  EXPECT_EQ(back.first, rows.first);
  ASSERT_EQ(back.moments.size(), rows.moments.size());
  for (size_t i = 0; i < rows.moments.size(); ++i)
  {
    EXPECT_EQ(back.moments[i].code, rows.moments[i].code);
    EXPECT_EQ(back.moments[i].count, rows.moments[i].count);
    EXPECT_EQ(back.moments[i].columns, rows.moments[i].columns);
  }
  std::vector<uint8_t> truncated(bytes.begin(), bytes.end() - 3);
  EXPECT_THROW(svx::decodeLabelStatistics(truncated, 1, 0, rows.dims), std::runtime_error);

  // Packed row by row, as sinks keep them, and back.
  std::vector<svx::PackedLabelRow> packed;
  svx::packLabelStatistics(rows, 0, 4, packed);
  svx::packLabelStatistics(rows, 4, rows.dims.z, packed);
  ASSERT_EQ(packed.size(), static_cast<size_t>(rows.dims.z));
  EXPECT_EQ(svx::encodeLabelStatistics(svx::unpackLabelStatistics(packed, svx::levelDims(dims, 1))), bytes);
  const std::vector<svx::PackedLabelRow> middle(packed.begin() + 3, packed.begin() + 6);
  EXPECT_EQ(svx::encodeLabelStatistics(svx::unpackLabelStatistics(middle, svx::levelDims(dims, 1))),
    svx::encodeLabelStatistics(rows.rows(3, 6)));
  std::vector<svx::PackedLabelRow> gap = packed;
  gap.erase(gap.begin() + 2);
  EXPECT_THROW(svx::unpackLabelStatistics(gap, svx::levelDims(dims, 1)), std::runtime_error);
}

TEST(DirectLabelFit, HalfSpacePlanesMatchTheAnalyticPlane)
{
  const svx::Dims dims(96);
  const glm::dvec3 n = glm::normalize(glm::dvec3(0.36, 0.48, 0.8));
  const std::vector<uint8_t> values = [&]
  {
    std::vector<uint8_t> v(svx::voxelCount(dims));
    for (int z = 0; z < dims.z; ++z)
      for (int y = 0; y < dims.y; ++y)
        for (int x = 0; x < dims.x; ++x)
          v[svx::linearIndex(dims, x, y, z)] = glm::dot(n, glm::dvec3(x, y, z) + 0.5) > 70.0 ? 200 : 40;
    return v;
  }();
  const svx::SplitVoxelVolume volume =
    svx::buildOctree(values.data(), dims, svx::VolumeKind::Labels, withCoarseFit(svx::CoarseFit::Direct));
  const uint16_t high = volume.info.codec.encode(200);
  for (const svx::SplitVoxelLevel& level : volume.levels)
  {
    if (level.levelNumber() < 2)
      continue;
    const double edge = level.blockSize;
    double worstAngle = 0.0, totalAngle = 0.0, worstOffset = 0.0;
    size_t split = 0;
    for (int z = 0; z < level.dims.z; ++z)
      for (int y = 0; y < level.dims.y; ++y)
        for (int x = 0; x < level.dims.x; ++x)
        {
          const svx::SplitVoxel& v = level.voxels[svx::linearIndex(level.dims, x, y, z)];
          // The analytic plane in the cell's frame: n . (x - 0.5) + d = 0.
          const double d = (glm::dot(n, (glm::dvec3(x, y, z) + 0.5) * edge) - 70.0) / edge;
          const bool crossed = std::abs(d) < 0.5 * (std::abs(n.x) + std::abs(n.y) + std::abs(n.z));
          if (!crossed)
          {
            EXPECT_FALSE(v.isSplit()) << "level " << level.levelNumber();
            EXPECT_EQ(v.front, d > 0 ? high : volume.info.codec.encode(40));
            continue;
          }
          if (!v.isSplit())
            continue; // the plane only grazes the cell
          const svx::Plane p = svx::decodePlane(v.plane);
          const glm::dvec3 towardsHigh = glm::dvec3(v.front == high ? p.normal : -p.normal);
          const double offset = v.front == high ? p.offset : -p.offset;
          const double angle = std::acos(std::min(1.0, glm::dot(towardsHigh, n))) * 180.0 / M_PI;
          worstAngle = std::max(worstAngle, angle);
          totalAngle += angle;
          // Where the planes cross the line through the cell centre along n.
          worstOffset = std::max(worstOffset, std::abs(offset / glm::dot(towardsHigh, n) - d));
          ++split;
        }
    std::cout << "[ figures  ] half-space, direct level " << level.levelNumber() << ": " << split
              << " split, normal error mean " << totalAngle / std::max<size_t>(split, 1) << " deg, worst " << worstAngle
              << " deg; plane offset error worst " << worstOffset << " cells\n";
    ASSERT_GT(split, 0u);
    // Without overlap, a plane that cuts a corner off a cell tilts its barycentres' axis.
    EXPECT_LT(totalAngle / split, 10.0) << "level " << level.levelNumber();
    EXPECT_LT(worstAngle, 25.0) << "level " << level.levelNumber();
    EXPECT_LT(worstOffset, 0.15) << "level " << level.levelNumber();
  }
}

TEST(DirectLabelFit, ThinTubesSurviveTheCoarseLevels)
{
  // Tilted tubes of radius one voxel (label 2) through label 1, 16 voxels apart: at level 3 a
  // cell of 8^3 voxels holds one tube, 3 % of its voxels, which the octants of the level below
  // lose and the cell's own counts keep.
  const svx::Dims dims(64);
  std::vector<uint8_t> values(svx::voxelCount(dims), 1);
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x)
      {
        const glm::dvec3 p = glm::dvec3(x, y, z) + 0.5;
        const glm::dvec2 across(std::fmod(p.x, 16.0), std::fmod(p.y + 0.3 * p.z, 16.0));
        if (glm::length(across - glm::dvec2(8.0)) < 1.0)
          values[svx::linearIndex(dims, x, y, z)] = 2;
      }
  std::map<svx::CoarseFit, std::vector<double>> kept;
  for (svx::CoarseFit fit : { svx::CoarseFit::Hierarchy, svx::CoarseFit::Direct })
  {
    const svx::SplitVoxelVolume volume =
      svx::buildOctree(values.data(), dims, svx::VolumeKind::Labels, withCoarseFit(fit));
    const uint16_t tube = volume.info.codec.encode(2);
    for (const svx::SplitVoxelLevel& level : volume.levels)
    {
      std::vector<uint16_t> out(svx::voxelCount(dims));
      svx::resampleLevel(level, dims, 1, out.data());
      // The tubes' voxels that come back as tube within a voxel of where they were.
      size_t inTubes = 0, found = 0;
      for (int z = 0; z < dims.z; ++z)
        for (int y = 0; y < dims.y; ++y)
          for (int x = 0; x < dims.x; ++x)
          {
            if (values[svx::linearIndex(dims, x, y, z)] != 2)
              continue;
            ++inTubes;
            bool near = false;
            const svx::Dims lo = glm::max(svx::Dims(x, y, z) - 1, svx::Dims(0));
            const svx::Dims hi = glm::min(svx::Dims(x, y, z) + 2, dims);
            for (int k = lo.z; k < hi.z; ++k)
              for (int j = lo.y; j < hi.y; ++j)
                for (int i = lo.x; i < hi.x; ++i)
                  near = near || out[svx::linearIndex(dims, i, j, k)] == tube;
            found += near;
          }
      kept[fit].push_back(static_cast<double>(found) / static_cast<double>(inTubes));
      std::cout << "[ figures  ] thin tubes, " << svx::coarseFitName(fit) << " level " << level.levelNumber() << ": "
                << 100.0 * kept[fit].back() << " % of their voxels kept\n";
    }
  }
  const std::vector<double>& direct = kept[svx::CoarseFit::Direct];
  const std::vector<double>& hierarchy = kept[svx::CoarseFit::Hierarchy];
  ASSERT_EQ(direct.size(), 3u); // levels 1 to 3
  EXPECT_EQ(direct[0], hierarchy[0]) << "level 1 is the same fit";
  EXPECT_GT(direct[1], 0.95);
  EXPECT_GT(direct[2], 0.9);
  EXPECT_LT(hierarchy[2], 0.75);
}

TEST(DirectLabelFit, CoarseLevelsDependOnTheInputAlone)
{
  // Fitted to the input under each cell, a coarse level is the same whatever the first level's
  // block size, the brick size (odd ones too) and so the slabs the input came in.
  const svx::Dims dims(70, 45, 33);
  const std::vector<uint8_t> scene = svx::makeShapesScene(dims);
  std::vector<svx::SplitVoxelVolume> volumes;
  for (const auto& [blockSize, brickSize] : { std::pair{ 2, 3 }, std::pair{ 4, 8 }, std::pair{ 1, 5 } })
  {
    svx::OctreeOptions octree = withCoarseFit(svx::CoarseFit::Direct);
    octree.fit.blockSize = blockSize;
    octree.brickSize = brickSize;
    volumes.push_back(svx::buildOctree(scene.data(), dims, svx::VolumeKind::Labels, octree));
  }
  int compared = 0;
  for (const svx::SplitVoxelLevel& level : volumes[0].levels)
  {
    if (level.levelNumber() < 3)
      continue; // a first level (2, for N = 4) is fitted to its windows
    for (const svx::SplitVoxelVolume& other : volumes)
    {
      const auto same = std::find_if(other.levels.begin(), other.levels.end(),
        [&](const svx::SplitVoxelLevel& l) { return l.levelNumber() == level.levelNumber(); });
      if (same == other.levels.end())
        continue; // past that build's root
      ASSERT_EQ(same->voxels.size(), level.voxels.size());
      for (size_t i = 0; i < level.voxels.size(); ++i)
      {
        const svx::SplitVoxel &a = level.voxels[i], &b = same->voxels[i];
        ASSERT_TRUE(a.plane == b.plane && a.front == b.front && a.back == b.back)
          << "level " << level.levelNumber() << " cell " << i;
      }
      ++compared;
    }
  }
  EXPECT_GE(compared, 6);
}

TEST(DirectLabelFit, IntensityVolumesAndOlderStoresUseTheHierarchy)
{
  const svx::Dims dims(24, 20, 16);
  std::vector<uint8_t> values(svx::voxelCount(dims));
  for (size_t i = 0; i < values.size(); ++i)
    values[i] = static_cast<uint8_t>((i * 37) % 200);
  const svx::SplitVoxelVolume volume =
    svx::buildOctree(values.data(), dims, svx::VolumeKind::Intensity, withCoarseFit(svx::CoarseFit::Direct));
  EXPECT_EQ(volume.info.fit.coarseFit, svx::CoarseFit::Hierarchy);

  // Metadata written before the choice existed describes a hierarchy.
  svx::VolumeInfo labels = volume.info;
  labels.codec = svx::ValueCodec::forLabels({ 0, 1 });
  labels.fit.coarseFit = svx::CoarseFit::Direct;
  std::string meta = svx::volumeInfoToJson(labels);
  const std::string entry = "\"coarse_fit\":\"direct\",";
  ASSERT_NE(meta.find(entry), std::string::npos) << meta;
  EXPECT_EQ(svx::volumeInfoFromJson(meta).fit.coarseFit, svx::CoarseFit::Direct);
  meta.erase(meta.find(entry), entry.size());
  EXPECT_EQ(svx::volumeInfoFromJson(meta).fit.coarseFit, svx::CoarseFit::Hierarchy);
  EXPECT_THROW(svx::coarseFitFromName("octants"), std::invalid_argument);
}
