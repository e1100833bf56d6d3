// The renderer over the brick cache: the same picture for any budget that holds the cut (from
// memory and from a store), the budget never exceeded, missing bricks drawn from their
// ancestors (no holes) and filled in frame after frame, a budget too small for the cut
// coarsening it.
#include "RenderFixtures.h"
#include "StoreBuild.h"

#include "svx/octree/VolumeSource.h"
#include "svx/render/Renderer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

namespace fs = std::filesystem;

namespace
{
using namespace svx::fixtures;

double opacitySum(const svx::RenderedImage& image)
{
  double total = 0.0;
  for (const glm::vec4& p : image.rgba)
  {
    total += p.a;
  }
  return total;
}

/// The largest cut of the orbit, in bricks, and the bytes of one slot.
std::pair<size_t, size_t> largestCut(const std::shared_ptr<const svx::VolumeSource>& volume, svx::RenderSettings s)
{
  svx::Renderer renderer(volume);
  size_t bricks = 0;
  for (const svx::Camera& camera : orbit())
  {
    bricks = std::max(bricks, renderer.render(camera, shells(), s).cutBricks);
  }
  const svx::Representation r = s.mode == svx::RenderMode::Split ? svx::Representation::Split
    : s.mode == svx::RenderMode::Nearest                          ? svx::Representation::Nearest
                                                                  : svx::Representation::Linear;
  return { bricks, svx::slotLayout(r, volume->brickSize(), true).bytes };
}

void expectSameOrbitForBudgets(const std::shared_ptr<const svx::VolumeSource>& volume, svx::RenderMode mode)
{
  svx::RenderSettings everything;
  everything.mode = mode;
  everything.cut.inputLevel = false; // the split levels' cache alone (TestInputLevel: with it)
  everything.memoryBudget = size_t(1) << 30;
  const auto [bricks, slotBytes] = largestCut(volume, everything);
  svx::RenderSettings tight = everything;
  // The largest cut, the root and a spare slot: every view evicts the last one's bricks.
  tight.memoryBudget = (bricks + 2) * slotBytes;
  svx::Renderer all(volume);
  svx::Renderer few(volume);
  for (const svx::Camera& camera : orbit())
  {
    const svx::RenderedImage a = all.render(camera, shells(), everything);
    const svx::RenderedImage b = few.render(camera, shells(), tight);
    EXPECT_TRUE(a.complete && b.complete);
    EXPECT_FALSE(b.coarsened);
    EXPECT_EQ(a.cutBricks, b.cutBricks);
    EXPECT_LE(b.residentBytesPeak, tight.memoryBudget);
    expectSameImage(a, b, "budget of the cut");
    EXPECT_GT(opacitySum(a), 20.0) << "the head must show";
  }
  EXPECT_GT(few.bricksEvicted(), 0u) << "the tight budget must have evicted bricks";
  EXPECT_EQ(all.bricksEvicted(), 0u);
  std::cout << "[ figures  ] " << static_cast<int>(mode) << ": largest cut " << bricks << " bricks of " << slotBytes
            << " bytes; tight budget loaded " << few.bricksLoaded() << ", evicted " << few.bricksEvicted() << "\n";
}
} // namespace

TEST(BrickCache, SameImageForAnyBudgetThatHoldsTheCut)
{
  const auto volume = head();
  for (svx::RenderMode mode : { svx::RenderMode::Split, svx::RenderMode::Nearest, svx::RenderMode::Linear })
  {
    expectSameOrbitForBudgets(volume, mode);
  }
}

TEST(BrickCache, StoreBricksLoadedByThreadsGiveTheMemoryImage)
{
  const fs::path dir = fs::temp_directory_path() / ("svx_cache_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "head.svx").string();
  const std::vector<uint8_t> values = svx::makeSheppLogan(HeadDims);
  svx::test::buildStore(path, values, HeadDims, svx::VolumeKind::Intensity, smallBricks());
  const auto store = svx::storeSource(path);
  const auto memory = head();
  svx::RenderSettings settings;
  settings.memoryBudget = size_t(64) << 20;
  settings.loadingThreads = 3;
  svx::Renderer fromStore(store);
  svx::Renderer fromMemory(memory);
  for (const svx::Camera& camera : orbit())
  {
    expectSameImage(fromStore.render(camera, shells(), settings), fromMemory.render(camera, shells(), settings),
      "store against memory");
  }
  expectSameOrbitForBudgets(store, svx::RenderMode::Split);
  fs::remove_all(dir);
}

TEST(BrickCache, MissingBricksAreDrawnFromAncestorsUntilTheCutIsComplete)
{
  const auto volume = head();
  const svx::Camera camera = orbit()[1];
  svx::RenderSettings waiting;
  const svx::RenderedImage complete = svx::Renderer(volume).render(camera, shells(), waiting);
  svx::RenderSettings progressive = waiting;
  progressive.waitForBricks = false;
  svx::Renderer renderer(volume);
  svx::RenderedImage frame = renderer.render(camera, shells(), progressive);
  // A cold cache has the root alone: every other brick of the cut is an ancestor's part.
  EXPECT_FALSE(frame.complete);
  EXPECT_GT(frame.bricksMissing, 0u);
  // Idle loading threads are asked for the missing bricks once the frame is drawn, not while
  // it is: only the root's brick was read for it.
  EXPECT_EQ(frame.bricksLoaded, 1u);
  // No holes: where the complete picture is nearly opaque, the coarse one shows something.
  size_t opaque = 0, shown = 0;
  for (size_t i = 0; i < complete.rgba.size(); ++i)
  {
    if (complete.rgba[i].a > 0.6f)
    {
      ++opaque;
      shown += frame.rgba[i].a > 0.2f;
    }
  }
  std::cout << "[ figures  ] first frame: " << frame.bricksMissing << " of " << frame.cutBricks
            << " bricks from ancestors; " << shown << " of " << opaque << " opaque pixels shown\n";
  ASSERT_GT(opaque, 400u);
  EXPECT_GT(static_cast<double>(shown) / opaque, 0.97);
  int frames = 1;
  size_t missing = frame.bricksMissing;
  while (!frame.complete && frames < 1000)
  {
    renderer.waitForLoading();
    frame = renderer.render(camera, shells(), progressive);
    EXPECT_LE(frame.bricksMissing, missing) << "bricks only arrive for a still camera";
    missing = frame.bricksMissing;
    ++frames;
  }
  std::cout << "[ figures  ] complete after " << frames << " frames, " << frame.bricksLoaded << " bricks loaded\n";
  ASSERT_TRUE(frame.complete);
  expectSameImage(frame, complete, "the progressive frames once complete");
}

TEST(BrickCache, ABudgetTooSmallForTheCutCoarsensIt)
{
  const auto volume = head();
  const svx::Camera camera = orbit()[1];
  svx::RenderSettings settings;
  const svx::RenderedImage full = svx::Renderer(volume).render(camera, shells(), settings);
  ASSERT_GT(full.cutBricks, 12u);
  const size_t slot = svx::slotLayout(svx::Representation::Split, volume->brickSize(), true).bytes;
  settings.memoryBudget = 10 * slot;
  svx::Renderer renderer(volume);
  const svx::RenderedImage coarse = renderer.render(camera, shells(), settings);
  EXPECT_TRUE(coarse.coarsened);
  EXPECT_TRUE(coarse.complete);
  EXPECT_GT(coarse.pixelTolerance, settings.cut.pixelTolerance);
  EXPECT_LE(coarse.cutBricks, 8u);
  EXPECT_LE(coarse.residentBytesPeak, settings.memoryBudget);
  EXPECT_GT(opacitySum(coarse), 0.5 * opacitySum(full)) << "the coarse cut still shows the head";
  // A forced level too fine for the budget is drawn at a coarser level.
  settings.cut.forcedLevel = 1;
  const svx::RenderedImage level = renderer.render(camera, shells(), settings);
  EXPECT_TRUE(level.coarsened);
  EXPECT_GT(level.forcedLevel, 1);
  // Not even one brick: a clear error.
  settings.memoryBudget = slot / 2;
  EXPECT_THROW(svx::Renderer(volume).render(camera, shells(), settings), std::invalid_argument);
}
