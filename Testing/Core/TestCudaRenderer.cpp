// The CUDA backend against the CPU loop: the same per-ray code, so the same picture within 1/255
// per channel (the device fuses multiplies and adds where the CPU rounds each), in every mode,
// over an orbit that evicts, and with image-space level of detail; bricks uploaded once, only
// visibility after a new transfer function, and an upload limit that draws ancestors until the
// frames after complete.
#include "RenderFixtures.h"

#include "svx/cuda/CudaBackend.h"

#include <gtest/gtest.h>

#include <iostream>

namespace
{
using namespace svx::fixtures;

struct Difference
{
  float largest = 0.0f;
  double differing = 0.0; ///< fraction of pixels with any channel different
  double within = 0.0;    ///< fraction of pixels whose channels all differ by at most 1/255
};

Difference difference(const svx::RenderedImage& a, const svx::RenderedImage& b)
{
  Difference d;
  size_t differing = 0, within = 0;
  for (size_t i = 0; i < a.rgba.size(); ++i)
  {
    const glm::vec4 delta = glm::abs(a.rgba[i] - b.rgba[i]);
    const float m = glm::max(glm::max(delta.r, delta.g), glm::max(delta.b, delta.a));
    d.largest = glm::max(d.largest, m);
    differing += m > 0.0f ? 1 : 0;
    within += m <= 1.0f / 255.0f ? 1 : 0;
  }
  d.differing = static_cast<double>(differing) / static_cast<double>(a.rgba.size());
  d.within = static_cast<double>(within) / static_cast<double>(a.rgba.size());
  return d;
}

/// Settings whose budgets hold the test volume on both sides.
svx::RenderSettings budgeted()
{
  svx::RenderSettings s;
  s.memoryBudget = size_t(256) << 20;
  s.deviceMemoryBudget = size_t(64) << 20;
  return s;
}

svx::Renderer onCuda(const std::shared_ptr<const svx::VolumeSource>& volume)
{
  return svx::Renderer(volume, svx::cuda::makeCudaBackend());
}
} // namespace

TEST(CudaRenderer, SameImageAsTheCpuWithin1Over255InEveryMode)
{
  const auto volume = head();
  for (const svx::RenderMode mode : { svx::RenderMode::Split, svx::RenderMode::Nearest, svx::RenderMode::Linear })
  {
    svx::RenderSettings s = budgeted();
    s.mode = mode;
    svx::Renderer cpu(volume);
    svx::Renderer cuda = onCuda(volume);
    for (const svx::Camera& camera : orbit())
    {
      const svx::RenderedImage a = cpu.render(camera, shells(), s);
      const svx::RenderedImage b = cuda.render(camera, shells(), s);
      ASSERT_EQ(b.backend, "cuda");
      const Difference d = difference(a, b);
      std::cout << "[ figures  ] mode " << static_cast<int>(mode) << ": largest difference " << d.largest * 255.0f
                << "/255, " << d.differing * 100.0 << " % of pixels differ; kernel " << b.device.kernelMilliseconds
                << " ms\n";
      EXPECT_LE(d.largest, 1.0f / 255.0f);
      EXPECT_EQ(a.bricksTouched, b.bricksTouched);
    }
  }
}

TEST(CudaRenderer, ImageSampledFramesAreTheCpusWhereNoRefinementFlips)
{
  // Image-space level of detail (tolerance 4: rays every 4 pixels, refined where they differ):
  // the same levels on the device; a float difference at a refinement threshold may cast a ray
  // on one side and blend on the other, so a few pixels may differ more than 1/255.
  const auto volume = head();
  svx::RenderSettings s = budgeted();
  s.cut.pixelTolerance = 4.0f;
  svx::Renderer cpu(volume);
  svx::Renderer cuda = onCuda(volume);
  for (const svx::Camera& camera : orbit())
  {
    const svx::RenderedImage a = cpu.render(camera, shells(), s);
    const svx::RenderedImage b = cuda.render(camera, shells(), s);
    ASSERT_EQ(b.imageStep, 4);
    const Difference d = difference(a, b);
    std::cout << "[ figures  ] tolerance 4: " << 100.0 * d.within << " % of pixels within 1/255; kernel "
              << b.device.kernelMilliseconds << " ms\n";
    EXPECT_GE(d.within, 0.99);
  }
}

TEST(CudaRenderer, UploadsOnceAndOnlyVisibilityForANewTransferFunction)
{
  const auto volume = head();
  svx::Renderer cuda = onCuda(volume);
  svx::Renderer cpu(volume);
  const svx::RenderSettings s;
  const svx::Camera camera = orbit()[1];
  const svx::RenderedImage first = cuda.render(camera, shells(), s);
  EXPECT_GT(first.bytesUploaded, 0u);
  const svx::RenderedImage again = cuda.render(camera, shells(), s);
  EXPECT_EQ(again.bytesUploaded, 0u);
  EXPECT_EQ(again.tableBytesUploaded, 0u);
  EXPECT_EQ(difference(first, again).largest, 0.0f);
  svx::TransferFunctionTable narrower = shells();
  for (int c = 30; c < 120; ++c)
  {
    narrower.set(static_cast<uint16_t>(c), glm::vec3(0.0f), 0.0f);
  }
  const svx::RenderedImage changed = cuda.render(camera, narrower, s);
  EXPECT_EQ(changed.bricksUploaded, 0u);
  EXPECT_LT(changed.bytesUploaded, first.bytesUploaded);
  EXPECT_LE(difference(cpu.render(camera, narrower, s), changed).largest, 1.0f / 255.0f);
}

TEST(CudaRenderer, AnUploadLimitDrawsAncestorsUntilComplete)
{
  const auto volume = head();
  const svx::Camera camera = orbit()[1];
  svx::RenderSettings s;
  const svx::RenderedImage full = svx::Renderer(volume).render(camera, shells(), s);
  svx::Renderer cuda = onCuda(volume);
  cuda.render(orbit()[0], shells(), s);
  s.waitForBricks = false;
  s.deviceUploadLimit = 4 * svx::slotLayout(svx::Representation::Split, volume->brickSize(), true).bytes;
  svx::RenderedImage frame = cuda.render(camera, shells(), s);
  EXPECT_FALSE(frame.complete);
  for (int k = 0; k < 1000 && !frame.complete; ++k)
  {
    cuda.waitForLoading();
    frame = cuda.render(camera, shells(), s);
  }
  EXPECT_TRUE(frame.complete);
  EXPECT_LE(difference(full, frame).largest, 1.0f / 255.0f);
}
