// The input level beneath the split levels (issue 28, point 6): where level-1 cells project
// larger than the tolerance, the renderer draws the input's own voxels, as the trilinear
// pyramid draws its level 0; where they do not, nothing changes.
#include "RenderFixtures.h"

#include "svx/encoding/VolumeEncoding.h"
#include "svx/render/CutSelection.h"
#include "svx/render/DeviceBackend.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace
{
using namespace svx;
using namespace svx::fixtures;

/// The head's octree with the input level alone (no pyramids).
std::shared_ptr<const VolumeSource> headWithInputLevel()
{
  static const std::vector<uint8_t> values = makeSheppLogan(HeadDims);
  OctreeOptions octree;
  octree.brickSize = 8;
  octree.inputLevel = true;
  return memorySource(
    std::make_shared<SplitVoxelVolume>(buildOctree(values.data(), HeadDims, VolumeKind::Intensity, octree)));
}

Camera nearCamera()
{
  return lookAt({ 48, -20, 44 }, { 48, 44, 40 }, { 0, 0, 1 }, 40.0f, 120, 90);
}

Camera farCamera()
{
  return lookAt({ 48, -900, 44 }, { 48, 44, 40 }, { 0, 0, 1 }, 40.0f, 60, 45);
}

int finestLeaf(const Cut& cut)
{
  int finest = 99;
  for (const CutLeaf& l : cut.leaves)
  {
    finest = std::min(finest, l.level);
  }
  return finest;
}

double maxDifference(const RenderedImage& a, const RenderedImage& b)
{
  double worst = 0.0;
  for (size_t i = 0; i < a.rgba.size(); ++i)
  {
    const glm::vec4 d = glm::abs(a.rgba[i] - b.rgba[i]);
    worst = std::max<double>(worst, std::max(std::max(d.x, d.y), std::max(d.z, d.w)));
  }
  return worst;
}
} // namespace

TEST(InputLevel, BuildKeepsTheInputCodesAsLinearLevelZeroAlone)
{
  const auto source = headWithInputLevel();
  const LevelSummary* input = source->find(Representation::Linear, 0);
  ASSERT_NE(input, nullptr);
  EXPECT_EQ(source->find(Representation::Linear, 1), nullptr);
  EXPECT_EQ(source->find(Representation::Nearest, 0), nullptr);
  // Level 0 holds the input's codes, voxel for voxel.
  const std::vector<uint8_t> values = makeSheppLogan(HeadDims);
  const auto level = source->valueLevel(Representation::Linear, 0);
  ASSERT_EQ(level->dims, HeadDims);
  const ValueCodec& codec = source->info().codec;
  for (size_t i = 0; i < values.size(); i += 97)
  {
    std::vector<uint16_t> code(1);
    encodeValues(&values[i], 1, codec, code.data());
    ASSERT_EQ(level->codes[i], code[0]) << "voxel " << i;
  }
}

TEST(InputLevel, CutRefinesIntoItOnlyWhereLevelOneCellsExceedTheTolerance)
{
  const auto source = headWithInputLevel();
  const OctreeIndex index(*source, Representation::Split);
  EXPECT_EQ(index.finestLevel(), 0);
  const TransferFunctionTable table = shells();
  const VisibleCodes visible(table);
  CutRequest request;
  const glm::vec3 origin(0.0f), spacing(1.0f);
  EXPECT_EQ(finestLeaf(selectCut(index, nearCamera(), origin, spacing, visible, request)), 0);
  EXPECT_GE(finestLeaf(selectCut(index, farCamera(), origin, spacing, visible, request)), 1);
  request.inputLevel = false;
  EXPECT_EQ(finestLeaf(selectCut(index, nearCamera(), origin, spacing, visible, request)), 1);
  request.forcedLevel = 0;
  EXPECT_THROW(selectCut(index, nearCamera(), origin, spacing, visible, request), std::invalid_argument);
  // Labels keep their split levels finest (their planes may come from a surface).
  const std::vector<uint8_t> labels = makeShapesScene(Dims(32));
  OctreeOptions octree;
  octree.brickSize = 8;
  octree.inputLevel = true;
  const auto labelSource = memorySource(
    std::make_shared<SplitVoxelVolume>(buildOctree(labels.data(), Dims(32), VolumeKind::Labels, octree)));
  EXPECT_EQ(OctreeIndex(*labelSource, Representation::Split).finestLevel(), 1);
}

TEST(InputLevel, NearViewDrawsTheInputAsTheTrilinearPyramidsLevelZero)
{
  // The same volume with both pyramids: split mode near by refines into the input level, and
  // must draw what the trilinear pyramid draws at level 0.
  Renderer renderer(head());
  const TransferFunctionTable table = shells();
  RenderSettings split;
  split.task.threads = 2;
  const RenderedImage drawn = renderer.render(nearCamera(), table, split);
  RenderSettings linear = split;
  linear.mode = RenderMode::Linear;
  linear.cut.forcedLevel = 0;
  const RenderedImage reference = renderer.render(nearCamera(), table, linear);
  double opacity = 0.0;
  for (const glm::vec4& p : reference.rgba)
  {
    opacity += p.a;
  }
  ASSERT_GT(opacity, 100.0) << "the head must fill much of the view";
  EXPECT_EQ(drawn.cutBricks, reference.cutBricks);
  EXPECT_LT(maxDifference(drawn, reference), 1e-5);
  // Without the input level, the split level 1 draws something else.
  split.cut.inputLevel = false;
  EXPECT_GT(maxDifference(renderer.render(nearCamera(), table, split), reference), 0.02);
}

TEST(InputLevel, FarViewIsUnchanged)
{
  Renderer renderer(headWithInputLevel());
  const TransferFunctionTable table = shells();
  RenderSettings with;
  RenderSettings without;
  without.cut.inputLevel = false;
  expectSameImage(renderer.render(farCamera(), table, with), renderer.render(farCamera(), table, without), "far");
}

TEST(InputLevel, ProgressiveFramesDrawAncestorsThenTheCompletePicture)
{
  const auto source = headWithInputLevel();
  const TransferFunctionTable table = shells();
  Renderer waiting(source);
  const RenderedImage complete = waiting.render(nearCamera(), table, RenderSettings());
  Renderer progressive(source);
  RenderSettings settings;
  settings.waitForBricks = false;
  RenderedImage frame = progressive.render(nearCamera(), table, settings);
  EXPECT_FALSE(frame.complete) << "the first frame stands ancestors in for the input level";
  for (int i = 0; i < 200 && !frame.complete; ++i)
  {
    progressive.waitForLoading();
    frame = progressive.render(nearCamera(), table, settings);
  }
  ASSERT_TRUE(frame.complete);
  expectSameImage(frame, complete, "progressive");
}

TEST(InputLevel, BudgetHoldsBothCaches)
{
  const auto source = headWithInputLevel();
  const TransferFunctionTable table = shells();
  Renderer renderer(source);
  RenderSettings settings;
  settings.memoryBudget = 3u << 20;
  const RenderedImage image = renderer.render(nearCamera(), table, settings);
  EXPECT_EQ(image.budgetBytes, settings.memoryBudget);
  EXPECT_LE(image.residentBytesPeak, settings.memoryBudget);
  EXPECT_GT(image.residentBytes, 0u);
}

TEST(InputLevel, TheDeviceDrawsItAsTheCpuLoopDoes)
{
  // The device's memory in host arrays (HostBackend): the input level's bricks in a pool of
  // their own beside the split levels', read by the same per-ray code.
  const auto source = headWithInputLevel();
  const TransferFunctionTable table = shells();
  const RenderedImage onCpu = Renderer(source).render(nearCamera(), table, RenderSettings());
  Renderer device(source, std::make_unique<HostBackend>());
  const RenderedImage drawn = device.render(nearCamera(), table, RenderSettings());
  EXPECT_EQ(drawn.backend, "host");
  EXPECT_TRUE(drawn.complete);
  expectSameImage(drawn, onCpu, "device");
  RenderSettings without;
  without.cut.inputLevel = false;
  EXPECT_GT(maxDifference(device.render(nearCamera(), table, without), onCpu), 0.02)
    << "the input level changes the near view";
}

TEST(InputLevel, OnTheDeviceAnUploadLimitStandsSplitAncestorsInUntilComplete)
{
  const auto source = headWithInputLevel();
  const TransferFunctionTable table = shells();
  const RenderedImage complete = Renderer(source).render(nearCamera(), table, RenderSettings());
  Renderer device(source, std::make_unique<HostBackend>());
  RenderSettings settings;
  settings.waitForBricks = false;
  settings.deviceUploadLimit = 32 * slotLayout(Representation::Linear, source->brickSize(), true).bytes;
  RenderedImage frame = device.render(nearCamera(), table, settings);
  ASSERT_FALSE(frame.complete) << "a few bricks a frame: ancestors stand in at first";
  const size_t rootBytes = slotLayout(Representation::Split, source->brickSize(), true).bytes;
  int frames = 1;
  for (; !frame.complete && frames < 2000; ++frames)
  {
    // Both pools' uploads together keep within the limit (and the root's brick, always sent).
    EXPECT_LE(frame.bytesUploaded, settings.deviceUploadLimit + rootBytes);
    device.waitForLoading();
    frame = device.render(nearCamera(), table, settings);
  }
  ASSERT_TRUE(frame.complete);
  EXPECT_GT(frames, 2);
  expectSameImage(frame, complete, "once complete");
}
