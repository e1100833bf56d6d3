// The brick cache's bookkeeping: slots under the budget, least-recently-used eviction, bricks
// of the frame being drawn never evicted; checked against a brute-force model.
#include "svx/cache/BrickPool.h"

#include <gtest/gtest.h>

#include <map>
#include <random>

namespace
{
svx::BrickKey key(int x, int level = 1, svx::Representation r = svx::Representation::Split)
{
  return { r, level, svx::Dims(x, x / 3, x / 7) };
}
} // namespace

TEST(BrickPool, SlotsFitTheBudget)
{
  const svx::BrickPool pool(1000, 3500);
  EXPECT_EQ(pool.capacity(), 3);
  EXPECT_EQ(pool.residentBytes(), 0u);
  EXPECT_THROW(svx::BrickPool(1000, 999), std::invalid_argument);
  EXPECT_THROW(svx::BrickPool(0, 999), std::invalid_argument);
}

TEST(BrickPool, KeysRoundTrip)
{
  svx::BrickPool pool(8, 64);
  const svx::BrickKey k{ svx::Representation::Linear, 37, svx::Dims(262143, 5, 131072) };
  const int slot = *pool.allocate(k);
  EXPECT_EQ(pool.brickIn(slot)->packed(), k.packed());
  EXPECT_NE(key(1).packed(), key(1, 2).packed());
  EXPECT_NE(key(1).packed(), key(1, 1, svx::Representation::Nearest).packed());
  EXPECT_THROW((svx::BrickKey{ svx::Representation::Split, 1, svx::Dims(1 << 18, 0, 0) }.packed()),
    std::invalid_argument);
  EXPECT_FALSE(pool.brickIn(1).has_value());
}

TEST(BrickPool, EvictsTheLeastRecentlyUsed)
{
  svx::BrickPool pool(16, 48);
  const int a = *pool.allocate(key(1)), b = *pool.allocate(key(2)), c = *pool.allocate(key(3));
  EXPECT_EQ(pool.residentBricks(), 3);
  pool.beginFrame();
  EXPECT_EQ(pool.use(key(1)), a);
  // B and C were last used a frame ago; B first.
  EXPECT_EQ(pool.allocate(key(4)), b);
  EXPECT_FALSE(pool.use(key(2)).has_value());
  pool.beginFrame();
  EXPECT_EQ(pool.use(key(3)), c);
  // Left: A (frame 2), D (frame 2), C (frame 3): A goes.
  EXPECT_EQ(pool.allocate(key(5)), a);
  EXPECT_EQ(pool.bricksLoaded(), 5u);
  EXPECT_EQ(pool.bricksEvicted(), 2u);
}

TEST(BrickPool, TheFrameBeingDrawnIsPinned)
{
  svx::BrickPool pool(16, 64);
  for (int i = 0; i < 4; ++i)
  {
    ASSERT_TRUE(pool.allocate(key(i)).has_value());
  }
  // All four are this frame's: a fifth brick does not fit, and none is evicted for it.
  EXPECT_FALSE(pool.allocate(key(9)).has_value());
  for (int i = 0; i < 4; ++i)
  {
    EXPECT_TRUE(pool.use(key(i)).has_value());
  }
  pool.beginFrame();
  EXPECT_TRUE(pool.allocate(key(9)).has_value());
  EXPECT_THROW(pool.allocate(key(9)), std::logic_error);
}

TEST(BrickPool, MatchesABruteForceModel)
{
  // The model: every resident brick with the frame and the moment it was last used; a new
  // brick takes a free slot, else the brick with the oldest (frame, moment) among those not
  // used this frame.
  std::mt19937 random(7);
  const int capacity = 17;
  svx::BrickPool pool(32, 32 * capacity + 31);
  std::map<int, std::pair<uint64_t, uint64_t>> model; // brick -> (frame, moment)
  uint64_t frame = 1, moment = 0;
  for (int f = 0; f < 300; ++f)
  {
    const int uses = std::uniform_int_distribution<int>(1, capacity + 5)(random);
    for (int u = 0; u < uses; ++u)
    {
      const int brick = std::uniform_int_distribution<int>(0, 40)(random);
      const bool resident = model.count(brick) > 0;
      ASSERT_EQ(pool.use(key(brick)).has_value(), resident) << "frame " << f;
      if (resident)
      {
        model[brick] = { frame, ++moment };
        continue;
      }
      std::optional<int> expectedVictim;
      if (static_cast<int>(model.size()) == capacity)
      {
        std::pair<uint64_t, uint64_t> oldest{ UINT64_MAX, 0 };
        for (const auto& [b, when] : model)
        {
          if (when.first != frame && when < oldest)
          {
            oldest = when;
            expectedVictim = b;
          }
        }
        if (!expectedVictim)
        {
          ASSERT_FALSE(pool.allocate(key(brick)).has_value()) << "evicted a brick of the frame being drawn";
          continue;
        }
      }
      const std::optional<svx::BrickKey> before = expectedVictim ? std::optional<svx::BrickKey>(key(*expectedVictim))
                                                                 : std::nullopt;
      const std::optional<int> slot = pool.allocate(key(brick));
      ASSERT_TRUE(slot.has_value());
      ASSERT_EQ(pool.brickIn(*slot)->packed(), key(brick).packed());
      if (expectedVictim)
      {
        ASSERT_FALSE(pool.use(key(*expectedVictim)).has_value()) << "the wrong brick was evicted";
        model.erase(*expectedVictim);
      }
      model[brick] = { frame, ++moment };
      ASSERT_LE(pool.residentBytes(), 32u * capacity + 31);
      ASSERT_EQ(pool.residentBricks(), static_cast<int>(model.size()));
    }
    pool.beginFrame();
    ++frame;
  }
  EXPECT_GT(pool.bricksEvicted(), 100u);
}
