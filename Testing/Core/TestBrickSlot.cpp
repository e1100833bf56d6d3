// A slot's cells and macro ranges against brute force: every stored cell is the level's (zero
// beyond it), and each macro cell's range is that of the level's stored cells within its apron
// of it, on levels whose faces and bricks fall anywhere on the macro grid.
#include "svx/cache/BrickSlot.h"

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
