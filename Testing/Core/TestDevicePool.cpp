// The host side of the device brick pool, with the device's memory in host arrays (HostBackend):
// the same picture as the CPU loop, bit for bit (a ray per pixel and image-space level of
// detail); a brick uploaded once while it stays
// resident; a new transfer function re-sends only the macro cells' visibility and the table;
// unchanged tables are not sent again; a device budget smaller than the cut coarsens it; an
// upload limit draws the rest from ancestors on the device (no holes) until the frames after
// complete the picture.
#include "RenderFixtures.h"

#include "svx/render/DeviceBackend.h"

#include <gtest/gtest.h>

#include <set>

namespace
{
using namespace svx::fixtures;

svx::Renderer onHost(const std::shared_ptr<const svx::VolumeSource>& volume, svx::HostBackend** backend = nullptr)
{
  auto device = std::make_unique<svx::HostBackend>();
  if (backend)
  {
    *backend = device.get();
  }
  return svx::Renderer(volume, std::move(device));
}

svx::RenderSettings settingsFor(svx::RenderMode mode)
{
  svx::RenderSettings s;
  s.mode = mode;
  s.cut.inputLevel = false; // the split levels' pool alone (TestInputLevel: with the input level's)
  s.memoryBudget = size_t(256) << 20;
  s.deviceMemoryBudget = 0; // half of what the device has free when the first frame starts
  return s;
}

size_t slotBytes(const std::shared_ptr<const svx::VolumeSource>& volume)
{
  return svx::slotLayout(svx::Representation::Split, volume->brickSize(), true).bytes;
}
} // namespace

TEST(DevicePool, SameImageAsTheCpuLoopInEveryMode)
{
  const auto volume = head();
  for (const svx::RenderMode mode : { svx::RenderMode::Split, svx::RenderMode::Nearest, svx::RenderMode::Linear })
  {
    svx::Renderer cpu(volume);
    svx::Renderer device = onHost(volume);
    EXPECT_EQ(device.backend(), "host");
    for (const svx::Camera& camera : orbit())
      for (const float tolerance : { 1.0f, 4.0f }) // a ray per pixel, image-space level of detail
      {
        svx::RenderSettings settings = settingsFor(mode);
        settings.cut.pixelTolerance = tolerance;
        const svx::RenderedImage a = cpu.render(camera, shells(), settings);
        const svx::RenderedImage b = device.render(camera, shells(), settings);
        EXPECT_EQ(b.backend, "host");
        EXPECT_TRUE(b.complete);
        EXPECT_EQ(b.imageStep, tolerance > 1.0f ? 4 : 1);
        expectSameImage(a, b, "mode " + std::to_string(static_cast<int>(mode)) + ", tolerance " + std::to_string(tolerance));
        EXPECT_EQ(a.bricksTouched, b.bricksTouched);
      }
    // Nothing visible: no leaf, no ray cast, the cleared image on both.
    svx::TransferFunctionTable clear;
    clear.resize(256);
    const svx::RenderedImage none = device.render(orbit()[0], clear, settingsFor(mode));
    EXPECT_EQ(none.cutBricks, 0u);
    expectSameImage(cpu.render(orbit()[0], clear, settingsFor(mode)), none, "nothing visible");
    EXPECT_EQ(none.rgba.front(), glm::vec4(0.0f));
    EXPECT_EQ(none.hitDepth.back(), -1.0f);
  }
}

TEST(DevicePool, UploadsABrickOnceAndUnchangedTablesNever)
{
  const auto volume = head();
  svx::HostBackend* backend = nullptr;
  svx::Renderer renderer = onHost(volume, &backend);
  const svx::RenderSettings s = settingsFor(svx::RenderMode::Split);
  const svx::Camera camera = orbit()[1];
  const svx::RenderedImage first = renderer.render(camera, shells(), s);
  ASSERT_GT(first.bricksUploaded, 0u);
  EXPECT_EQ(first.deviceBricksHit, 0u);
  EXPECT_EQ(first.bricksUploaded, first.deviceBricksUsed);
  EXPECT_EQ(first.bytesUploaded, first.bricksUploaded * slotBytes(volume));
  EXPECT_GT(first.tableBytesUploaded, 0u);
  size_t copied = 0;
  for (const svx::HostBackend::Copy& c : backend->copies())
  {
    copied += c.bytes;
  }
  EXPECT_EQ(copied, first.bytesUploaded);

  const svx::RenderedImage again = renderer.render(camera, shells(), s);
  EXPECT_EQ(again.bricksUploaded, 0u);
  EXPECT_EQ(again.bytesUploaded, 0u);
  EXPECT_EQ(again.tableBytesUploaded, 0u);
  EXPECT_EQ(again.deviceBricksHit, again.deviceBricksUsed);
  EXPECT_TRUE(backend->copies().empty());
  expectSameImage(first, again, "the same view again");
}

TEST(DevicePool, ANewTransferFunctionSendsOnlyVisibility)
{
  const auto volume = head();
  svx::Renderer renderer = onHost(volume);
  svx::Renderer cpu(volume);
  const svx::RenderSettings s = settingsFor(svx::RenderMode::Split);
  const svx::Camera camera = orbit()[0];
  renderer.render(camera, shells(), s);
  svx::TransferFunctionTable narrower = shells();
  for (int c = 30; c < 120; ++c)
  {
    narrower.set(static_cast<uint16_t>(c), glm::vec3(0.0f), 0.0f);
  }
  const svx::RenderedImage changed = renderer.render(camera, narrower, s);
  const svx::SlotLayout layout = svx::slotLayout(svx::Representation::Split, volume->brickSize(), true);
  EXPECT_EQ(changed.bricksUploaded, 0u);
  EXPECT_EQ(changed.bytesUploaded, changed.deviceBricksUsed * 2 * layout.macroCount());
  EXPECT_GE(changed.tableBytesUploaded, 256 * sizeof(glm::vec4));
  expectSameImage(cpu.render(camera, narrower, s), changed, "after the transfer function changed");
}

TEST(DevicePool, ADeviceBudgetSmallerThanTheCutCoarsensIt)
{
  const auto volume = head();
  svx::RenderSettings s = settingsFor(svx::RenderMode::Split);
  const svx::Camera camera = orbit()[1];
  const svx::RenderedImage full = onHost(volume).render(camera, shells(), s);
  ASSERT_GT(full.cutBricks, 6u);
  s.deviceMemoryBudget = (full.cutBricks / 2) * slotBytes(volume);
  const svx::RenderedImage small = onHost(volume).render(camera, shells(), s);
  EXPECT_TRUE(small.coarsened);
  EXPECT_LE(small.cutBricks + 2, full.cutBricks / 2);
  EXPECT_LE(small.deviceResidentBytes, s.deviceMemoryBudget);
  EXPECT_TRUE(small.complete);
}

TEST(DevicePool, AnUploadLimitDrawsAncestorsUntilTheFramesAfterComplete)
{
  const auto volume = head();
  const svx::Camera camera = orbit()[1];
  svx::RenderSettings s = settingsFor(svx::RenderMode::Split);
  const svx::RenderedImage full = svx::Renderer(volume).render(camera, shells(), s);
  // The host cache holds everything already; the device takes four bricks a frame.
  svx::Renderer renderer = onHost(volume);
  renderer.render(orbit()[0], shells(), s);
  s.waitForBricks = false;
  s.deviceUploadLimit = 4 * slotBytes(volume);
  svx::RenderedImage frame = renderer.render(camera, shells(), s);
  ASSERT_FALSE(frame.complete);
  int frames = 1;
  for (; !frame.complete && frames < 1000; ++frames)
  {
    // Ancestors stand for what is missing: nothing is left out.
    EXPECT_GT(frame.deviceBricksUsed, 0u);
    renderer.waitForLoading();
    frame = renderer.render(camera, shells(), s);
    EXPECT_LE(frame.bricksUploaded, 5u); // four, and the root's brick if it is new
  }
  EXPECT_TRUE(frame.complete);
  EXPECT_GE(frames, static_cast<int>(full.cutBricks / 5));
  expectSameImage(full, frame, "once complete");
}
