// A slot's cells and macro ranges against brute force: every stored cell is the level's (zero
// beyond it), and each macro cell's range is that of the level's stored cells within its apron
// of it, on levels whose faces and bricks fall anywhere on the macro grid; and the smooth field
// within each cell's range, the blend of the means where the slot says an octant meets no plane.
#include "svx/cache/BrickSlot.h"
#include "svx/render/SplitField.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <random>

namespace
{
struct Level
{
  svx::Dims dims;
  int brickSize;
  std::vector<svx::SplitVoxel> cells;
};

Level randomLevel(const svx::Dims& dims, int brickSize, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> code(0, 200);
  Level level{ dims, brickSize, std::vector<svx::SplitVoxel>(svx::voxelCount(dims)) };
  for (svx::SplitVoxel& v : level.cells)
  {
    v.front = static_cast<uint16_t>(code(random));
    v.back = random() % 3 == 0 ? static_cast<uint16_t>(code(random)) : v.front;
    v.plane = v.isSplit() ? 0x12345u : 0u;
  }
  return level;
}

/// The level's bricks as the cache decodes them.
class Bricks
{
public:
  explicit Bricks(const Level& level)
    : L(level)
  {
  }
  const svx::DecodedBrick& operator()(const svx::Dims& coord)
  {
    const auto key = std::make_tuple(coord.x, coord.y, coord.z);
    auto it = Decoded.find(key);
    if (it == Decoded.end())
    {
      svx::DecodedBrick b;
      b.lo = coord * L.brickSize;
      b.hi = glm::min(b.lo + L.brickSize, L.dims);
      for (int z = b.lo.z; z < b.hi.z; ++z)
        for (int y = b.lo.y; y < b.hi.y; ++y)
          for (int x = b.lo.x; x < b.hi.x; ++x)
          {
            b.split.push_back(L.cells[svx::linearIndex(L.dims, x, y, z)]);
          }
      it = Decoded.emplace(key, std::move(b)).first;
    }
    return it->second;
  }

private:
  const Level& L;
  std::map<std::tuple<int, int, int>, svx::DecodedBrick> Decoded;
};

void expectSlotOfBrick(const Level& level, const svx::Dims& coord)
{
  const svx::SlotLayout layout = svx::slotLayout(svx::Representation::Split, level.brickSize, false);
  std::vector<uint8_t> slot(layout.bytes, 0xAB);
  Bricks bricks(level);
  svx::fillSlot(layout, level.dims, coord, std::ref(bricks), slot.data());
  const svx::Dims origin = svx::slotOrigin(coord, level.brickSize);
  const auto* cells = reinterpret_cast<const svx::SplitVoxel*>(slot.data());
  const auto inLevel = [&](const svx::Dims& c)
  { return glm::all(glm::greaterThanEqual(c, svx::Dims(0))) && glm::all(glm::lessThan(c, level.dims)); };
  for (int z = 0; z < layout.stored; ++z)
    for (int y = 0; y < layout.stored; ++y)
      for (int x = 0; x < layout.stored; ++x)
      {
        const svx::Dims c = origin + svx::Dims(x, y, z);
        const svx::SplitVoxel got = cells[svx::linearIndex(svx::Dims(layout.stored), x, y, z)];
        const svx::SplitVoxel want =
          inLevel(c) ? level.cells[svx::linearIndex(level.dims, c.x, c.y, c.z)] : svx::SplitVoxel{};
        ASSERT_TRUE(got.front == want.front && got.back == want.back && got.plane == want.plane)
          << "cell " << c.x << " " << c.y << " " << c.z;
      }
  const svx::Dims macroFirst = (origin + svx::SlotApron) / svx::MacroCellEdge;
  const svx::Dims macroDims(layout.macroCells);
  const auto* ranges = reinterpret_cast<const uint16_t*>(slot.data() + layout.rangesOffset);
  for (int apron = 0; apron <= 1; ++apron)
    for (int mz = 0; mz < macroDims.z; ++mz)
      for (int my = 0; my < macroDims.y; ++my)
        for (int mx = 0; mx < macroDims.x; ++mx)
        {
          // Brute force: the stored cells of the level within `apron` of the macro cell's box.
          const svx::Dims boxLo = (macroFirst + svx::Dims(mx, my, mz)) * svx::MacroCellEdge - apron;
          const svx::Dims boxHi = boxLo + svx::MacroCellEdge + 2 * apron;
          uint16_t low = 0xFFFF, high = 0;
          for (int z = boxLo.z; z < boxHi.z; ++z)
            for (int y = boxLo.y; y < boxHi.y; ++y)
              for (int x = boxLo.x; x < boxHi.x; ++x)
              {
                const svx::Dims c(x, y, z);
                const svx::Dims s = c - origin;
                if (!inLevel(c) || glm::any(glm::lessThan(s, svx::Dims(0))) ||
                  glm::any(glm::greaterThanEqual(s, svx::Dims(layout.stored))))
                {
                  continue;
                }
                const svx::SplitVoxel v = level.cells[svx::linearIndex(level.dims, x, y, z)];
                low = std::min({ low, v.front, v.back });
                high = std::max({ high, v.front, v.back });
              }
          const size_t m = svx::linearIndex(macroDims, mx, my, mz);
          const size_t n = layout.macroCount();
          ASSERT_EQ(ranges[(apron * 2) * n + m], low) << "apron " << apron << " macro " << mx << " " << my << " " << mz;
          ASSERT_EQ(ranges[(apron * 2 + 1) * n + m], high)
            << "apron " << apron << " macro " << mx << " " << my << " " << mz;
        }
}
} // namespace

TEST(BrickSlot, CellsAndMacroRangesAreTheLevels)
{
  // Bricks of 8 (on the macro grid) and 6 (straddling it), levels ending inside a brick and
  // inside a macro cell.
  for (const int brickSize : { 8, 6 })
  {
    const Level level = randomLevel(svx::Dims(21, 14, 9), brickSize, 7u + static_cast<unsigned>(brickSize));
    const svx::Dims grid = svx::blockGridDims(level.dims, brickSize);
    for (int z = 0; z < grid.z; ++z)
      for (int y = 0; y < grid.y; ++y)
        for (int x = 0; x < grid.x; ++x)
        {
          SCOPED_TRACE(::testing::Message() << "brick size " << brickSize << ", brick " << x << " " << y << " " << z);
          expectSlotOfBrick(level, svx::Dims(x, y, z));
        }
  }
}

namespace
{
/// A level of random split voxels with real planes: split cells, uniform cells that kept a
/// plane, plain ones, in patches so that some neighbourhoods hold no plane.
Level randomSplitLevel(const svx::Dims& dims, int brickSize, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::uniform_int_distribution<int> code(20, 220);
  Level level{ dims, brickSize, std::vector<svx::SplitVoxel>(svx::voxelCount(dims)) };
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x)
      {
        svx::SplitVoxel& v = level.cells[svx::linearIndex(dims, x, y, z)];
        const bool quiet = (x / 4 + y / 4 + z / 4) % 2 == 0; // patches without planes
        const int kind = quiet ? 0 : static_cast<int>(random() % 3);
        svx::Plane plane;
        plane.normal = glm::normalize(glm::vec3(unit(random), unit(random), unit(random)) + glm::vec3(1e-3f));
        plane.offset = 0.4f * unit(random);
        const uint16_t a = static_cast<uint16_t>(code(random)), b = static_cast<uint16_t>(code(random));
        v = kind == 0 ? svx::makeUniformVoxel(a)
          : kind == 1 ? svx::makeSplitVoxel(plane, a, b == a ? static_cast<uint16_t>(a + 1) : b)
                      : svx::makeUniformVoxel(a, plane);
      }
  return level;
}
} // namespace

TEST(BrickSlot, TheFieldStaysWithinEachCellsRangeAndPlaneFreeOctantsBlendTheMeans)
{
  // Brute force: the smooth field sampled at random points of every brick cell (both sides of
  // a split cell) lies within the range the slot keeps for the cell, and where the slot says an
  // octant blends no plane, the plane-aware blend is the blend of the means.
  const Level level = randomSplitLevel(svx::Dims(19, 14, 11), 8, 11u);
  const svx::SlotLayout layout = svx::slotLayout(svx::Representation::Split, level.brickSize, true);
  std::mt19937 random(5u);
  std::uniform_real_distribution<float> inside(0.001f, 0.999f);
  const svx::Dims grid = svx::blockGridDims(level.dims, level.brickSize);
  size_t planeFreeSamples = 0, blendedSamples = 0;
  for (int bz = 0; bz < grid.z; ++bz)
    for (int by = 0; by < grid.y; ++by)
      for (int bx = 0; bx < grid.x; ++bx)
      {
        const svx::Dims coord(bx, by, bz);
        std::vector<uint8_t> slot(layout.bytes);
        Bricks bricks(level);
        svx::fillSlot(layout, level.dims, coord, std::ref(bricks), slot.data());
        svx::RenderScene scene;
        scene.pool = layout.view(slot.data(), 1);
        scene.mode = svx::RenderMode::Split;
        svx::Leaf leaf;
        leaf.slot = 0;
        leaf.levelDims = level.dims;
        leaf.slotOrigin = svx::slotOrigin(coord, level.brickSize);
        const svx::CellGridView g = svx::leafCells(scene, leaf);
        const svx::Dims lo = coord * level.brickSize, hi = glm::min(lo + level.brickSize, level.dims);
        for (int z = lo.z; z < hi.z; ++z)
          for (int y = lo.y; y < hi.y; ++y)
            for (int x = lo.x; x < hi.x; ++x)
            {
              const svx::Dims cell(x, y, z);
              const size_t stored = g.index(cell);
              const svx::SplitVoxel& v = g.split[stored];
              uint16_t low, high;
              svx::raycast::fieldRange(g, stored, low, high);
              svx::raycast::Neighbourhood nb(g, cell);
              for (int n = 0; n < 40; ++n)
              {
                const glm::vec3 q = glm::vec3(cell) + glm::vec3(inside(random), inside(random), inside(random));
                const svx::raycast::BlockPoint p = svx::raycast::blockPoint(q, cell);
                std::vector<float> values;
                if (v.isSplit())
                {
                  const glm::vec2 sides = svx::raycast::blendedSides(
                    g, nb.block(), p, q, g.planes[stored], static_cast<float>(v.back), static_cast<float>(v.front));
                  values = { sides.x, sides.y };
                }
                else
                {
                  const svx::raycast::HomeCell home = svx::raycast::homeCell(v, g.planes[stored]);
                  const float blended = svx::raycast::blendedValue(g, nb.block(), p, q, home);
                  values = { blended };
                  if ((g.planeFree[stored] >> p.octant()) & 1u)
                  {
                    ASSERT_NEAR(blended, svx::raycast::blockValue(nb.means(), p), 1e-3f)
                      << "cell " << x << " " << y << " " << z;
                    ++planeFreeSamples;
                  }
                }
                for (const float value : values)
                {
                  ASSERT_GE(value, static_cast<float>(low) - 1e-3f) << "cell " << x << " " << y << " " << z;
                  ASSERT_LE(value, static_cast<float>(high) + 1e-3f) << "cell " << x << " " << y << " " << z;
                  ++blendedSamples;
                }
              }
            }
      }
  EXPECT_GT(planeFreeSamples, blendedSamples / 10);
  EXPECT_GT(blendedSamples - planeFreeSamples, blendedSamples / 3);
}
