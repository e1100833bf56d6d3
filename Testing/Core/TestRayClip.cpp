// RayClip.h: the parts of a ray that clipping planes and cropping keep, against brute force
// (points along the ray tested one by one).
#include "RandomVectors.h"

#include "svx/render/RayClip.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace svx
{
namespace
{

/// Whether clipping and cropping keep point p, by their definitions.
bool kept(const RayClip& clip, const glm::vec3& p)
{
  for (int i = 0; i < clip.planeCount; ++i)
  {
    if (glm::dot(glm::vec3(clip.planes[i]), p) + clip.planes[i].w < 0.0f)
    {
      return false;
    }
  }
  if (!clip.cropping)
  {
    return true;
  }
  int region = 0;
  for (int a = 2; a >= 0; --a)
  {
    region = region * 3 + (p[a] < clip.cropLo[a] ? 0 : (p[a] <= clip.cropHi[a] ? 1 : 2));
  }
  return (clip.cropRegions >> region) & 1u;
}

/// Planes through random points of [0, 10]^3 and random region planes there; the caller sets
/// the flags.
RayClip randomClip(std::mt19937& random, int planes, bool cropping)
{
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  RayClip clip;
  clip.planeCount = planes;
  for (int i = 0; i < planes; ++i)
  {
    const glm::vec3 n = test::randomUnitVector(random);
    clip.planes[i] = glm::vec4(n, -glm::dot(n, glm::vec3(10.0f * unit(random), 10.0f * unit(random), 10.0f * unit(random))));
  }
  clip.cropping = cropping;
  for (int a = 0; a < 3; ++a)
  {
    const float x = 10.0f * unit(random), y = 10.0f * unit(random);
    clip.cropLo[a] = glm::min(x, y);
    clip.cropHi[a] = glm::max(x, y);
  }
  return clip;
}

struct Span
{
  float a, b;
};

std::vector<Span> keptSpans(const RayClip& clip, const glm::vec3& o, const glm::vec3& d, float t0, float t1)
{
  float kept[2 * MaxKeptSpans];
  const int count = keptSpans(clip, o, d, t0, t1, kept);
  EXPECT_LE(count, MaxKeptSpans);
  std::vector<Span> spans;
  for (int i = 0; i < count; ++i)
  {
    spans.push_back({ kept[2 * i], kept[2 * i + 1] });
  }
  return spans;
}

TEST(RayClip, NothingToClipKeepsTheWholeSpan)
{
  const RayClip clip;
  EXPECT_FALSE(clip.active());
  const std::vector<Span> spans = keptSpans(clip, glm::vec3(0.0f), glm::vec3(1.0f, 0.0f, 0.0f), 2.0f, 5.0f);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_EQ(spans[0].a, 2.0f);
  EXPECT_EQ(spans[0].b, 5.0f);
}

TEST(RayClip, APlaneKeepsTheSideItsNormalPointsTo)
{
  RayClip clip;
  clip.planes[clip.planeCount++] = glm::vec4(1.0f, 0.0f, 0.0f, -3.0f); // x >= 3
  std::vector<Span> spans = keptSpans(clip, glm::vec3(0.0f), glm::vec3(1.0f, 0.0f, 0.0f), 0.0f, 10.0f);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_FLOAT_EQ(spans[0].a, 3.0f);
  EXPECT_FLOAT_EQ(spans[0].b, 10.0f);
  // Along the plane, on the side cut away: nothing.
  EXPECT_TRUE(keptSpans(clip, glm::vec3(1.0f, 0.0f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f), 0.0f, 10.0f).empty());
}

TEST(RayClip, CroppingSubVolumeKeepsTheMiddleRegion)
{
  RayClip clip;
  clip.cropping = true;
  clip.cropLo = glm::vec3(2.0f);
  clip.cropHi = glm::vec3(6.0f);
  clip.cropRegions = 1u << 13; // VTK_CROP_SUBVOLUME
  const std::vector<Span> spans =
    keptSpans(clip, glm::vec3(0.0f, 4.0f, 4.0f), glm::vec3(1.0f, 0.0f, 0.0f), 0.0f, 10.0f);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_FLOAT_EQ(spans[0].a, 2.0f);
  EXPECT_FLOAT_EQ(spans[0].b, 6.0f);
}

TEST(RayClip, KeptSpansAreWhatPointByPointTestsKeep)
{
  std::mt19937 random(27);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  // VTK's named flag sets (vtkVolumeMapper.h) and random ones.
  const uint32_t named[] = { 0x0002000u, 0x2ebfebau, 0x5140145u, 0x0417410u, 0x7be8befu };
  int tried = 0, pointsKept = 0, pointsCut = 0;
  for (int trial = 0; trial < 2000; ++trial)
  {
    RayClip clip = randomClip(random, static_cast<int>(random() % 4), trial % 3 != 0);
    clip.cropRegions = trial % 2 ? named[trial % 5] : static_cast<uint32_t>(random()) & AllCropRegions;
    const glm::vec3 o(-5.0f + 20.0f * unit(random), -5.0f + 20.0f * unit(random), -5.0f + 20.0f * unit(random));
    const glm::vec3 d = test::randomUnitVector(random);
    const float t0 = 30.0f * unit(random), t1 = t0 + 30.0f * unit(random);
    const std::vector<Span> spans = keptSpans(clip, o, d, t0, t1);
    for (size_t i = 0; i < spans.size(); ++i)
    {
      ASSERT_LT(spans[i].a, spans[i].b);
      ASSERT_GE(spans[i].a, t0);
      ASSERT_LE(spans[i].b, t1);
      if (i)
      {
        ASSERT_LT(spans[i - 1].b, spans[i].a) << "spans in order, apart";
      }
    }
    // Points along the ray, away from the spans' ends (where rounding decides).
    for (int k = 0; k < 200; ++k)
    {
      const float t = t0 + (t1 - t0) * (k + 0.5f) / 200.0f;
      bool nearEnd = false, inSpan = false;
      for (const Span& s : spans)
      {
        nearEnd |= glm::abs(t - s.a) < 1e-3f || glm::abs(t - s.b) < 1e-3f;
        inSpan |= t > s.a && t < s.b;
      }
      if (nearEnd)
      {
        continue;
      }
      const bool expected = kept(clip, o + t * d);
      ASSERT_EQ(inSpan, expected) << "trial " << trial << " t " << t;
      (expected ? pointsKept : pointsCut)++;
    }
    ++tried;
  }
  EXPECT_EQ(tried, 2000);
  EXPECT_GT(pointsKept, 10000);
  EXPECT_GT(pointsCut, 10000);
}

TEST(RayClip, ABoxCutAwayHoldsNoKeptPoint)
{
  std::mt19937 random(28);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  int cutAway = 0, keptBoxes = 0;
  for (int trial = 0; trial < 3000; ++trial)
  {
    RayClip clip = randomClip(random, static_cast<int>(random() % 3), trial % 2 == 0);
    clip.cropRegions = static_cast<uint32_t>(random()) & static_cast<uint32_t>(random()) & AllCropRegions;
    const glm::vec3 lo(10.0f * unit(random), 10.0f * unit(random), 10.0f * unit(random));
    const glm::vec3 hi = lo + glm::vec3(4.0f * unit(random), 4.0f * unit(random), 4.0f * unit(random));
    bool anyKept = false;
    for (int k = 0; k < 512 && !anyKept; ++k)
    {
      const glm::vec3 f((k & 7) / 7.0f, ((k >> 3) & 7) / 7.0f, (k >> 6) / 7.0f);
      anyKept = kept(clip, lo + f * (hi - lo));
    }
    if (boxCutAway(clip, lo, hi))
    {
      ASSERT_FALSE(anyKept) << "trial " << trial;
      ++cutAway;
    }
    keptBoxes += anyKept ? 1 : 0;
  }
  // Both outcomes occur, and most boxes holding no kept point are found.
  EXPECT_GT(cutAway, 500);
  EXPECT_GT(keptBoxes, 500);
}

} // namespace
} // namespace svx
