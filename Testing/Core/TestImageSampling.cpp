// Image-space level of detail (CpuRays.h) against the ray-per-pixel image of the same cut:
// refined everywhere it is that image bit for bit; never refined, its grid rays are that image's
// and every other pixel the bilinear blend of the four around it; and it is the same image for
// any number of threads.
#include "RenderFixtures.h"

#include <gtest/gtest.h>

namespace
{
using namespace svx::fixtures;

svx::RenderedImage render(int step, float threshold, int threads = 0)
{
  svx::Renderer renderer(head());
  svx::RenderSettings settings;
  settings.imageStep = step;
  settings.imageThreshold = threshold;
  settings.task.threads = threads;
  svx::Camera camera = orbit()[1]; // near: the head fills the view
  camera.width = 61;                // blocks that do not divide the image
  camera.height = 43;
  return renderer.render(camera, shells(), settings);
}
} // namespace

TEST(ImageSampling, RefinedEverywhereItIsTheRayPerPixelImage)
{
  const svx::RenderedImage everyPixel = render(1, 0.0f);
  for (const int step : { 2, 4, 16 })
  {
    expectSameImage(render(step, -1.0f), everyPixel, "step " + std::to_string(step));
  }
}

TEST(ImageSampling, UnrefinedBlocksAreBilinearBetweenTheirGridRays)
{
  const svx::RenderedImage everyPixel = render(1, 0.0f);
  const svx::RenderedImage sampled = render(4, 2.0f);
  const int w = 61, h = 43;
  // The grid is the image padded to a multiple of the step: its points beyond the image are
  // the last row's or column's pixels.
  const auto pixel = [](int p, int pixels) { return std::min(p, pixels - 1); };
  int blended = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
    {
      const int x0 = x / 4 * 4, x1 = x0 + 4, y0 = y / 4 * 4, y1 = y0 + 4;
      const auto at = [&](const svx::RenderedImage& image, int px, int py)
      { return image.rgba[pixel(py, h) * w + pixel(px, w)]; };
      if (x == x0 && y == y0)
      {
        ASSERT_EQ(at(sampled, x, y), at(everyPixel, x, y)) << "grid ray " << x << " " << y;
        continue;
      }
      const float u = float(x - x0) / 4.0f, v = float(y - y0) / 4.0f;
      const glm::vec4 want = glm::mix(glm::mix(at(everyPixel, x0, y0), at(everyPixel, x1, y0), u),
        glm::mix(at(everyPixel, x0, y1), at(everyPixel, x1, y1), u), v);
      const glm::vec4 got = at(sampled, x, y);
      for (int c = 0; c < 4; ++c)
      {
        ASSERT_NEAR(got[c], want[c], 1e-6f) << "pixel " << x << " " << y;
      }
      blended += glm::any(glm::notEqual(got, at(everyPixel, x, y)));
    }
  EXPECT_GT(blended, w * h / 10) << "the head's inside varies between grid rays";
}

TEST(ImageSampling, SameImageForAnyThreadCount)
{
  const svx::RenderedImage one = render(4, 0.05f, 1);
  expectSameImage(render(4, 0.05f, 2), one, "2 threads");
  // Refinement casts rays between the grid's where they disagree: the image is between the two.
  const svx::RenderedImage everyPixel = render(1, 0.0f);
  const svx::RenderedImage unrefined = render(4, 2.0f);
  double refinedError = 0.0, unrefinedError = 0.0;
  for (size_t i = 0; i < everyPixel.rgba.size(); ++i)
  {
    refinedError += glm::length(one.rgba[i] - everyPixel.rgba[i]);
    unrefinedError += glm::length(unrefined.rgba[i] - everyPixel.rgba[i]);
  }
  EXPECT_LT(refinedError, 0.5 * unrefinedError);
}
