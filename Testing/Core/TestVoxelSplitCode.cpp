// The plane codes of cells of 2^3 voxels (VoxelSplitCode.h), their bricks (BrickCoding.h) and
// level 1 of label volumes made of them (VoxelSplits.h), against brute force.
#include "svx/encoding/BrickCoding.h"
#include "svx/encoding/VoxelSplitCode.h"
#include "svx/octree/Conversion.h"

#include "RandomVectors.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <set>
#include <stdexcept>

namespace vs = svx::voxel_split;

using svx::test::randomUnitVector;

namespace
{

/// Every split of a cube's eight voxel centres that some plane makes, by sampling planes.
std::set<int> splitsOfRandomPlanes()
{
  std::mt19937 random(3);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::set<int> masks;
  for (int i = 0; i < 200000; ++i)
  {
    svx::Plane p;
    p.normal = randomUnitVector(random);
    p.offset = unit(random) * svx::cubeSupport(p.normal);
    masks.insert(vs::frontMask(p));
  }
  return masks;
}

svx::SplitVoxel split(uint32_t word, uint16_t front, uint16_t back)
{
  svx::SplitVoxel v;
  v.plane = word;
  v.front = front;
  v.back = back;
  return v;
}
} // namespace

// A plane splits a cube's corners in 104 ways (the threshold functions of three variables),
// "all" and "none" among them; every other one has a canonical plane that makes it, and no
// split that planes never make has one.
TEST(VoxelSplitCode, EverySplitThatAPlaneMakesHasItsPlane)
{
  const std::set<int> made = splitsOfRandomPlanes();
  EXPECT_EQ(made.size(), 104u);
  std::set<uint32_t> words;
  for (int mask = 0; mask < 256; ++mask)
  {
    const std::optional<uint32_t> word = vs::splitWord(static_cast<uint8_t>(mask));
    const bool expected = made.count(mask) && mask != 0 && mask != 255;
    ASSERT_EQ(word.has_value(), expected) << "mask " << mask;
    if (word)
    {
      EXPECT_EQ(vs::frontMask(svx::decodePlane(*word)), mask) << "mask " << mask;
      EXPECT_NE(*word, 0u);
      words.insert(*word);
    }
  }
  EXPECT_EQ(words.size(), static_cast<size_t>(vs::SplitCodes));
}

// The canonical plane lies midway: no voxel centre closer to it than a quarter of a voxel.
TEST(VoxelSplitCode, CanonicalPlanesKeepTheirMargin)
{
  for (int mask = 1; mask < 255; ++mask)
  {
    if (const std::optional<uint32_t> word = vs::splitWord(static_cast<uint8_t>(mask)))
    {
      const svx::Plane p = svx::decodePlane(*word);
      for (int i = 0; i < 8; ++i)
      {
        const glm::vec3 c((i & 1) ? 0.75f : 0.25f, (i & 2) ? 0.75f : 0.25f, (i & 4) ? 0.75f : 0.25f);
        EXPECT_GT(std::abs(svx::planeDistance(p, c)), 0.1f) << "mask " << mask << ", voxel " << i;
      }
    }
  }
}

TEST(VoxelSplitCode, CodesRoundTripAndOthersAreRefused)
{
  std::set<int> seen;
  for (int mask = 1; mask < 255; ++mask)
  {
    if (const std::optional<uint32_t> word = vs::splitWord(static_cast<uint8_t>(mask)))
    {
      const std::optional<uint8_t> code = vs::encode(split(*word, 3, 1));
      ASSERT_TRUE(code.has_value());
      EXPECT_GE(*code, vs::FirstSplitCode);
      EXPECT_EQ(vs::codeWords()[*code], *word);
      seen.insert(*code);
    }
  }
  std::mt19937 random(5);
  for (int i = 0; i < 2000; ++i)
  {
    const glm::vec3 n = randomUnitVector(random);
    const float side = (i % 2) ? 1.0f : -1.0f;
    const uint32_t word = vs::uniformWord(n, side * 0.3f);
    const std::optional<uint8_t> code = vs::encode(split(word, 2, 2));
    ASSERT_TRUE(code.has_value());
    EXPECT_GE(*code, 1);
    EXPECT_LT(*code, vs::FirstSplitCode);
    EXPECT_EQ(vs::codeWords()[*code], word);
    seen.insert(*code);
    // The nearest of the 26 lattice directions, by brute force, on the side asked for.
    float best = -2.0f;
    for (int a = -1; a <= 1; ++a)
      for (int b = -1; b <= 1; ++b)
        for (int c = -1; c <= 1; ++c)
          if (a || b || c)
            best = std::max(best, glm::dot(glm::normalize(glm::vec3(a, b, c)), n));
    const svx::Plane p = svx::decodePlane(word);
    EXPECT_NEAR(glm::dot(p.normal, n), best, 2e-3f);
    EXPECT_GT(p.offset * side, 0.0f);
  }
  EXPECT_EQ(seen.size(), static_cast<size_t>(vs::CodeCount - 1));
  EXPECT_EQ(vs::encode(split(0, 4, 4)), std::optional<uint8_t>(0));
  EXPECT_EQ(vs::codeWords()[0], 0u);
  // A fitted plane is not a canonical one; nor is a uniform cell's word on a split cell.
  svx::Plane fitted;
  fitted.normal = glm::normalize(glm::vec3(0.3f, 0.5f, 0.8f));
  fitted.offset = 0.07f;
  EXPECT_FALSE(vs::encode(split(svx::encodePlane(fitted), 1, 2)).has_value());
  EXPECT_FALSE(vs::encode(split(vs::uniformWord(fitted.normal, 1.0f), 1, 2)).has_value());
}

TEST(VoxelSplitCode, CodedBricksRoundTripSmallerAndPlainOnesStayPlain)
{
  std::mt19937 random(11);
  std::vector<uint32_t> splitWords;
  for (int mask = 1; mask < 255; ++mask)
  {
    if (const auto w = vs::splitWord(static_cast<uint8_t>(mask)))
    {
      splitWords.push_back(*w);
    }
  }
  for (const int valueBytes : { 1, 2 })
  {
    std::vector<svx::SplitVoxel> cells(777);
    for (svx::SplitVoxel& v : cells)
    {
      const int kind = static_cast<int>(random() % 3);
      const uint16_t a = static_cast<uint16_t>(random() % (valueBytes == 1 ? 256 : 65536));
      const uint16_t b = static_cast<uint16_t>((a + 1 + random() % 200) % (valueBytes == 1 ? 256 : 65536));
      v = kind == 0 ? svx::makeUniformVoxel(a)
        : kind == 1 ? split(vs::uniformWord(randomUnitVector(random), 1.0f - 2.0f * float(random() % 2)), a, a)
                    : split(splitWords[random() % splitWords.size()], a, b);
    }
    const std::vector<uint8_t> coded = svx::encodeBrick(cells, valueBytes);
    const std::vector<svx::SplitVoxel> decoded = svx::decodeBrick(coded, cells.size(), valueBytes);
    ASSERT_EQ(decoded.size(), cells.size());
    for (size_t i = 0; i < cells.size(); ++i)
    {
      ASSERT_EQ(decoded[i].plane, cells[i].plane) << i;
      ASSERT_EQ(decoded[i].front, cells[i].front) << i;
      ASSERT_EQ(decoded[i].back, cells[i].back) << i;
    }
    // One fitted plane among them: the plain layout, which round-trips too.
    std::vector<svx::SplitVoxel> mixed = cells;
    svx::Plane fitted;
    fitted.normal = glm::normalize(glm::vec3(0.3f, 0.5f, 0.8f));
    fitted.offset = 0.07f;
    mixed[400] = split(svx::encodePlane(fitted), 1, 2);
    const std::vector<uint8_t> plain = svx::encodeBrick(mixed, valueBytes);
    const std::vector<svx::SplitVoxel> back = svx::decodeBrick(plain, mixed.size(), valueBytes);
    for (size_t i = 0; i < mixed.size(); ++i)
    {
      ASSERT_EQ(back[i].plane, mixed[i].plane) << i;
      ASSERT_EQ(back[i].back, mixed[i].back) << i;
    }
    const size_t plainRaw = mixed.size() * static_cast<size_t>(4 + 2 * valueBytes);
    EXPECT_EQ(svx::decompressBytes(plain, plainRaw).size(), plainRaw);
    EXPECT_LT(svx::decompressBytes(coded, plainRaw).size(), cells.size() * static_cast<size_t>(1 + 2 * valueBytes));
  }
}

TEST(VoxelSplitCode, DamagedCodedBricksAreRefused)
{
  const uint32_t word = *vs::splitWord(1);
  // Three cells: a split one (code, front, back), a uniform one, a uniform one with a plane.
  const uint8_t splitCode = *vs::encode(split(word, 7, 3));
  const uint8_t uniformCode = *vs::encode(split(vs::uniformWord(glm::vec3(0, 0, 1), 1.0f), 5, 5));
  const std::vector<uint8_t> good{ splitCode, 0, uniformCode, 7, 5, 5, 3 };
  const std::vector<svx::SplitVoxel> cells = svx::decodeBrick(svx::compressBytes(good), 3, 1);
  EXPECT_EQ(cells[0].plane, word);
  EXPECT_EQ(cells[0].back, 3);
  EXPECT_EQ(cells[2].front, 5);
  const auto refused = [](std::vector<uint8_t> raw, const char* what)
  {
    try
    {
      svx::decodeBrick(svx::compressBytes(raw), 3, 1);
      ADD_FAILURE() << "accepted: " << what;
    }
    catch (const std::runtime_error& e)
    {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  std::vector<uint8_t> bad = good;
  bad[1] = vs::CodeCount;
  refused(bad, "plane code out of range");
  bad = good;
  bad.resize(5); // less than a code and a front value a cell
  refused(bad, "expected size");
  bad = good;
  bad.pop_back(); // a split cell without its back value
  refused(bad, "does not match its plane codes");
  bad = good;
  bad[1] = splitCode; // two split cells, one back value
  refused(bad, "does not match its plane codes");
  bad = good;
  bad[6] = 7; // the back value equal to the front
  refused(bad, "split voxel with one value");
}

// Level 1 of random label volumes: every cell whose voxels hold two labels that a plane can
// split gives each of its voxels its own label at the voxel's centre.
TEST(VoxelSplits, LevelOneReproducesEveryCellThatAPlaneSplits)
{
  const std::set<int> made = splitsOfRandomPlanes();
  std::mt19937 random(17);
  const svx::Dims dims(31, 24, 19); // odd sizes: border cells of fewer voxels
  std::vector<uint16_t> codes(svx::voxelCount(dims));
  // Balls of labels 1..4 on background 0, and a few voxels of noise.
  std::uniform_real_distribution<float> at(0.0f, 1.0f);
  std::vector<std::pair<glm::vec3, float>> balls;
  for (int b = 0; b < 12; ++b)
  {
    balls.push_back({ glm::vec3(at(random) * dims.x, at(random) * dims.y, at(random) * dims.z), 2.0f + 6.0f * at(random) });
  }
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x)
      {
        uint16_t label = 0;
        for (size_t b = 0; b < balls.size(); ++b)
        {
          if (glm::distance(glm::vec3(x, y, z) + 0.5f, balls[b].first) < balls[b].second)
          {
            label = static_cast<uint16_t>(1 + b % 4);
          }
        }
        codes[svx::linearIndex(dims, x, y, z)] = random() % 50 == 0 ? static_cast<uint16_t>(random() % 5) : label;
      }
  const svx::ValueCodec codec = svx::ValueCodec::forLabels({ 0, 1, 2, 3, 4 });
  const svx::SplitVoxelLevel level = svx::fitLevel({ codes.data(), dims }, codec, svx::FitParameters{});
  size_t twoLabelCells = 0, reproduced = 0, coded = 0;
  for (int cz = 0; cz < level.dims.z; ++cz)
    for (int cy = 0; cy < level.dims.y; ++cy)
      for (int cx = 0; cx < level.dims.x; ++cx)
      {
        const svx::SplitVoxel& v = level.voxels[svx::linearIndex(level.dims, cx, cy, cz)];
        coded += vs::encode(v).has_value() ? 1 : 0;
        std::set<uint16_t> labels;
        int mask = 0;
        std::vector<std::pair<int, uint16_t>> voxels;
        for (int i = 0; i < 8; ++i)
        {
          const int x = 2 * cx + (i & 1), y = 2 * cy + ((i >> 1) & 1), z = 2 * cz + ((i >> 2) & 1);
          if (x < dims.x && y < dims.y && z < dims.z)
          {
            voxels.push_back({ i, codes[svx::linearIndex(dims, x, y, z)] });
            labels.insert(voxels.back().second);
          }
        }
        if (labels.size() != 2 || voxels.size() != 8)
        {
          continue;
        }
        for (const auto& [i, label] : voxels)
        {
          mask |= label == *labels.rbegin() ? 1 << i : 0;
        }
        if (!made.count(mask))
        {
          continue;
        }
        ++twoLabelCells;
        bool all = true;
        for (const auto& [i, label] : voxels)
        {
          const glm::vec3 c((i & 1) ? 0.75f : 0.25f, (i & 2) ? 0.75f : 0.25f, (i & 4) ? 0.75f : 0.25f);
          all = all && svx::sampleSplitVoxel(v, c) == label;
        }
        reproduced += all ? 1 : 0;
      }
  std::cout << "[ figures  ] cells of two labels a plane splits " << twoLabelCells << ", reproduced " << reproduced
            << "; cells with a plane code " << coded << " of " << level.voxels.size() << "\n";
  EXPECT_GT(twoLabelCells, 200u);
  EXPECT_EQ(reproduced, twoLabelCells);
  EXPECT_EQ(coded, level.voxels.size());
}
