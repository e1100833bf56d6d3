// The reference ray caster against analytic answers: a single split voxel seen face-on and
// edge-on, the order of its two values, planes crossed outside the cell, the silhouette of a
// sphere, and the same image for any thread count.
#include "svx/octree/Conversion.h"
#include "svx/input/Phantoms.h"
#include "svx/octree/VolumeSource.h"
#include "svx/render/Renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace
{
constexpr float FrontTau = 0.5f;
constexpr float BackTau = 0.25f;
const glm::vec3 Red(1, 0, 0);
const glm::vec3 Blue(0, 0, 1);

/// One split voxel of a 2^3-voxel volume (world [-0.5, 1.5]^3), front code 1 and back code 2.
std::shared_ptr<const svx::VolumeSource> singleVoxel(const svx::Plane& plane)
{
  auto volume = std::make_shared<svx::SplitVoxelVolume>();
  volume->info.dims = svx::Dims(2);
  volume->info.codec = svx::ValueCodec::forIntensity(svx::ScalarType::UInt8, 0, 255);
  svx::SplitVoxelLevel level;
  level.blockSize = 2;
  level.dims = svx::Dims(1);
  level.voxels = { svx::makeSplitVoxel(plane, 1, 2) };
  EXPECT_TRUE(level.voxels[0].isSplit());
  volume->levels.push_back(level);
  return svx::memorySource(volume);
}

svx::TransferFunctionTable twoMaterials()
{
  svx::TransferFunctionTable table;
  table.resize(256);
  table.set(1, Red, FrontTau);
  table.set(2, Blue, BackTau);
  return table;
}

/// A 1 x 1 parallel camera whose one ray starts at `from` along `direction`.
svx::Camera rayCamera(const glm::vec3& from, const glm::vec3& direction)
{
  svx::Camera c = svx::lookAt(
    from, from + direction, std::abs(direction.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0), 30.0f, 1, 1);
  c.parallel = true;
  c.parallelScale = 1e-3f;
  return c;
}

/// The paper's rules (constant cells, sharp planes, uniform cells unshaded), unshaded.
svx::RenderSettings unshaded()
{
  svx::RenderSettings s;
  s.reconstruction.split = svx::SplitReconstruction::Constant;
  s.reconstruction.shading = svx::SplitShading::Paper;
  s.reconstruction.edgeWidth = 0.0f;
  s.shading.enabled = false;
  s.earlyTermination = 1.0f;
  return s;
}

glm::vec4 castOne(const svx::Plane& plane, const glm::vec3& from, const glm::vec3& direction)
{
  svx::Renderer renderer(singleVoxel(plane));
  const svx::RenderedImage image =
    renderer.render(rayCamera(from, glm::normalize(direction)), twoMaterials(), unshaded());
  return image.rgba[0];
}

/// Where a ray along x crosses `plane` (normal along x) of the single voxel, in world units (the
/// block spans [-0.5, 1.5]), as the renderer sees the plane: decoded from its stored code.
float storedCrossing(const svx::Plane& plane)
{
  const svx::Plane stored = svx::decodePlane(svx::encodePlane(plane));
  return 2.0f * (0.5f - stored.offset / stored.normal.x) - 0.5f;
}

float opacity(float tau, float length)
{
  return 1.0f - std::exp(-tau * length);
}

/// An n^3 label volume holding label 1 inside a ball of `radius` voxels about its centre.
std::shared_ptr<const svx::VolumeSource> labelledBall(int n, float radius, int brickSize)
{
  const svx::Dims dims(n);
  const glm::vec3 centre(0.5f * static_cast<float>(n - 1));
  std::vector<uint8_t> labels(svx::voxelCount(dims));
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        labels[svx::linearIndex(dims, x, y, z)] = glm::length(glm::vec3(x, y, z) - centre) < radius;
  svx::OctreeOptions octree;
  octree.brickSize = brickSize;
  return svx::memorySource(
    std::make_shared<svx::SplitVoxelVolume>(svx::buildOctree(labels.data(), dims, svx::VolumeKind::Labels, octree)));
}
} // namespace

TEST(RayCaster, FaceOnCrossesBothValuesInOrder)
{
  const svx::Plane plane{ { 1, 0, 0 }, 0.0f }; // x = 0.5 of the block (world 0.5), front at +x
  // The renderer sees the plane as stored: the crossing of its decoded plane, in world units
  // (the block spans world [-0.5, 1.5]); it lies within 0.002 of 0.5.
  const float crossing = storedCrossing(plane);
  ASSERT_NEAR(crossing, 0.5f, 2e-3f);
  const float backLength = crossing + 0.5f;
  const float frontLength = 1.5f - crossing;
  // Along +x the ray meets the back value first.
  const glm::vec4 backFirst = castOne(plane, { -5.0f, 0.5f, 0.5f }, { 1, 0, 0 });
  EXPECT_NEAR(backFirst.a, 1.0f - std::exp(-(FrontTau * frontLength + BackTau * backLength)), 1e-5f);
  EXPECT_NEAR(backFirst.b, opacity(BackTau, backLength), 1e-5f);
  EXPECT_NEAR(backFirst.r, (1 - opacity(BackTau, backLength)) * opacity(FrontTau, frontLength), 1e-5f);
  // Along -x the front value comes first.
  const glm::vec4 frontFirst = castOne(plane, { 5.0f, 0.5f, 0.5f }, { -1, 0, 0 });
  EXPECT_NEAR(frontFirst.a, backFirst.a, 1e-5f);
  EXPECT_NEAR(frontFirst.r, opacity(FrontTau, frontLength), 1e-5f);
  EXPECT_NEAR(frontFirst.b, (1 - opacity(FrontTau, frontLength)) * opacity(BackTau, backLength), 1e-5f);
  EXPECT_GT(frontFirst.r, backFirst.r);
}

TEST(RayCaster, ARayEndedNearlyOpaqueDrawsAsOneCastOnToVTKsThreshold)
{
  // Both values red and dense: the ray is past 0.99 opaque at the plane (1 - exp(-5 x 1.0)) and
  // ends there. What it still lets through, up to what VTK's GPU mapper leaves (1/255), is
  // filled with its last colour: its pixel is within one 8-bit step of the one cast through both
  // values to the end, not 0.7 % darker.
  svx::Renderer renderer(singleVoxel(svx::Plane{ { 1, 0, 0 }, 0.0f }));
  svx::TransferFunctionTable dense;
  dense.resize(256);
  dense.set(1, Red, 5.0f);
  dense.set(2, Red, 5.0f);
  const svx::Camera camera = rayCamera({ 5.0f, 0.5f, 0.5f }, { -1, 0, 0 });
  svx::RenderSettings toTheEnd = unshaded();
  svx::RenderSettings endedEarly = unshaded();
  endedEarly.earlyTermination = 0.99f;
  const glm::vec4 full = renderer.render(camera, dense, toTheEnd).rgba[0];
  const glm::vec4 ended = renderer.render(camera, dense, endedEarly).rgba[0];
  EXPECT_NEAR(full.r, 1.0f - std::exp(-5.0f * 2.0f), 1e-4f);
  EXPECT_NEAR(ended.a, 1.0f - 1.0f / 255.0f, 1e-5f);
  EXPECT_NEAR(ended.r, ended.a, 1e-5f);
  EXPECT_LT(full.r - ended.r, 1.0f / 255.0f);
  EXPECT_EQ(ended.g, 0.0f);
}

TEST(RayCaster, GradientOpacityScalesTheOpacityOfEachSampleStep)
{
  // VTK's mappers multiply each sample's opacity (over their sample distance) by the gradient
  // opacity; here a factor of 0.3 at every magnitude, the sample step half a voxel.
  const svx::Plane plane{ { 1, 0, 0 }, 0.0f };
  const float crossing = storedCrossing(plane);
  const float frontLength = 1.5f - crossing, backLength = crossing + 0.5f;
  svx::Renderer renderer(singleVoxel(plane));
  svx::TransferFunctionTable table = twoMaterials();
  constexpr float Factor = 0.3f;
  table.setGradientOpacity(std::vector<float>(16, Factor), 1.0f);
  const svx::RenderSettings settings = unshaded();
  const float step = 1.0f / settings.reconstruction.samplesPerCell;
  const glm::vec4 pixel = renderer.render(rayCamera({ 5.0f, 0.5f, 0.5f }, { -1, 0, 0 }), table, settings).rgba[0];
  const auto transmitted = [&](float tau, float length)
  { return std::pow(1.0f - Factor * opacity(tau, step), length / step); };
  EXPECT_NEAR(pixel.r, 1.0f - transmitted(FrontTau, frontLength), 1e-4f);
  EXPECT_NEAR(pixel.a, 1.0f - transmitted(FrontTau, frontLength) * transmitted(BackTau, backLength), 1e-4f);
}

TEST(RayCaster, ACameraThatMapsItsRaysMeetsTheVolumeWhereTheWorldPlacesIt)
{
  // The same face-on ray, the volume stretched 3 times along x in the world (the camera's rays
  // mapped back by a third along x) and sheared: the ray meets the volume where the world
  // places it, and each value's opacity accumulates over its length in the data's coordinates
  // (as VTK's mappers take the opacity's unit distance), a third of the world's.
  const svx::Plane plane{ { 1, 0, 0 }, 0.0f };
  const float crossing = storedCrossing(plane);
  svx::Renderer renderer(singleVoxel(plane));
  // World = (3 x, y + 0.25 x, z): data = (x / 3, y - x / 12, z). In the data the ray runs
  // along (1/3, -1/12, 0), its y from 0.75 to 0.25 while it crosses the volume, each unit of
  // x a length of 1 / cos.
  svx::Camera camera = rayCamera({ -15.0f, 0.625f, 0.5f }, { 1, 0, 0 });
  camera.mapsRays = true;
  camera.toData = glm::mat3(glm::vec3(1.0f / 3.0f, -1.0f / 12.0f, 0.0f), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1));
  const float cos = glm::normalize(glm::vec3(1.0f / 3.0f, -1.0f / 12.0f, 0.0f)).x;
  const float backLength = (crossing + 0.5f) / cos;
  const float frontLength = (1.5f - crossing) / cos;
  const svx::RenderedImage image = renderer.render(camera, twoMaterials(), unshaded());
  const glm::vec4 p = image.rgba[0];
  EXPECT_NEAR(p.a, 1.0f - std::exp(-(FrontTau * frontLength + BackTau * backLength)), 1e-4f);
  EXPECT_NEAR(p.b, opacity(BackTau, backLength), 1e-4f);
  EXPECT_NEAR(p.r, (1 - opacity(BackTau, backLength)) * opacity(FrontTau, frontLength), 1e-4f);
  // The hit is a distance in the data's coordinates, from x = -5 there, within the volume.
  ASSERT_GE(image.hitDepth[0], 0.0f);
  EXPECT_GT(image.hitDepth[0], 4.5f / cos);
  EXPECT_LT(image.hitDepth[0], 6.5f / cos);
}

TEST(RayCaster, RaysDrawOnlyWithinTheCamerasClippingRange)
{
  // Face-on along -x from x = 5: the front value from x = 1.5 to the plane, the back one after.
  const svx::Plane plane{ { 1, 0, 0 }, 0.0f };
  const float crossing = storedCrossing(plane);
  const float frontLength = 1.5f - crossing, backLength = crossing + 0.5f;
  svx::Renderer renderer(singleVoxel(plane));
  svx::Camera camera = rayCamera({ 5.0f, 0.5f, 0.5f }, { -1, 0, 0 });
  // The near plane 0.25 into the front value: a quarter of it is cut away.
  camera.clipNear = 5.0f - 1.5f + 0.25f;
  glm::vec4 p = renderer.render(camera, twoMaterials(), unshaded()).rgba[0];
  EXPECT_NEAR(p.r, opacity(FrontTau, frontLength - 0.25f), 1e-4f);
  EXPECT_NEAR(p.b, (1 - opacity(FrontTau, frontLength - 0.25f)) * opacity(BackTau, backLength), 1e-4f);
  // The far plane at the crossing: the back value is cut away.
  camera.clipNear = 0.0f;
  camera.clipFar = 5.0f - crossing;
  p = renderer.render(camera, twoMaterials(), unshaded()).rgba[0];
  EXPECT_NEAR(p.r, opacity(FrontTau, frontLength), 1e-4f);
  EXPECT_NEAR(p.b, 0.0f, 1e-4f);
  // A camera that maps its rays (the world 3 times the data along x): the range is in the
  // world's depths, the opacity accumulated over the data's lengths.
  camera = rayCamera({ 15.0f, 0.5f, 0.5f }, { -1, 0, 0 });
  camera.mapsRays = true;
  camera.toData = glm::mat3(glm::vec3(1.0f / 3.0f, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1));
  camera.clipNear = 3.0f * (5.0f - 1.5f + 0.25f);
  p = renderer.render(camera, twoMaterials(), unshaded()).rgba[0];
  EXPECT_NEAR(p.r, opacity(FrontTau, frontLength - 0.25f), 1e-4f);
}

TEST(RayCaster, AverageAndAdditiveBlendingSumTheSamplesOpacityTimesValue)
{
  // VTK's average intensity and additive blends through the face-on split voxel: per sample of
  // the step h, opacity over h times the value normalised to the code range, summed (additive)
  // or averaged over the samples (average); a gray, opaque pixel.
  const svx::Plane plane{ { 1, 0, 0 }, 0.0f };
  const float crossing = storedCrossing(plane);
  const float backLength = crossing + 0.5f, frontLength = 1.5f - crossing;
  const float h = 0.25f;
  const auto sample = [&](float tau, int code) { return opacity(tau, h) * static_cast<float>(code) / 255.0f; };
  const float sum = backLength / h * sample(BackTau, 2) + frontLength / h * sample(FrontTau, 1);
  for (const svx::BlendMode blend : { svx::BlendMode::Additive, svx::BlendMode::Average })
  {
    svx::Renderer renderer(singleVoxel(plane));
    svx::RenderSettings s = unshaded();
    s.blend = blend;
    s.blending.step = h;
    const glm::vec4 p = renderer.render(rayCamera({ -5.0f, 0.5f, 0.5f }, { 1, 0, 0 }), twoMaterials(), s).rgba[0];
    const float expected = blend == svx::BlendMode::Additive ? sum : sum / ((backLength + frontLength) / h);
    EXPECT_NEAR(p.r, expected, 1e-5f) << static_cast<int>(blend);
    EXPECT_EQ(p.r, p.g);
    EXPECT_EQ(p.a, 1.0f);
  }
  // The average takes only the codes of its range: the front value alone.
  svx::Renderer renderer(singleVoxel(plane));
  svx::RenderSettings s = unshaded();
  s.blend = svx::BlendMode::Average;
  s.blending.step = h;
  s.blending.averageLow = 1;
  s.blending.averageHigh = 1;
  const glm::vec4 p = renderer.render(rayCamera({ -5.0f, 0.5f, 0.5f }, { 1, 0, 0 }), twoMaterials(), s).rgba[0];
  EXPECT_NEAR(p.r, sample(FrontTau, 1), 1e-5f);
}

TEST(RayCaster, IsosurfaceBlendingCompositesEachCrossing)
{
  // Through the face-on split voxel the values go from 2 (back) to 1 (front): an isovalue of
  // 1.5 is crossed once, at the plane, and draws its colour (code 2's, the nearest) with its
  // opacity over one unit distance; an isovalue that no value reaches draws nothing.
  const svx::Plane plane{ { 1, 0, 0 }, 0.0f };
  for (const float isovalue : { 1.5f, 3.0f })
  {
    svx::Renderer renderer(singleVoxel(plane));
    svx::RenderSettings s = unshaded();
    s.blend = svx::BlendMode::Isosurface;
    s.blending.isoCount = 1;
    s.blending.isoValues[0] = isovalue;
    const glm::vec4 p = renderer.render(rayCamera({ -5.0f, 0.5f, 0.5f }, { 1, 0, 0 }), twoMaterials(), s).rgba[0];
    const float expected = isovalue < 2.0f ? opacity(BackTau, 1.0f) : 0.0f;
    EXPECT_NEAR(p.a, expected, 1e-5f) << isovalue;
    EXPECT_NEAR(p.b, expected, 1e-5f) << isovalue;
    EXPECT_EQ(p.r, 0.0f) << isovalue;
  }
}

TEST(RayCaster, EdgeOnStaysOnOneSide)
{
  const svx::Plane plane{ { 1, 0, 0 }, 0.0f };
  // Parallel to the plane, 2 world units through the front half (world x 1.0) or the back (0.0).
  const glm::vec4 front = castOne(plane, { 1.0f, -5.0f, 0.5f }, { 0, 1, 0 });
  EXPECT_NEAR(front.a, opacity(FrontTau, 2), 1e-5f);
  EXPECT_NEAR(front.b, 0.0f, 1e-6f);
  const glm::vec4 back = castOne(plane, { 0.0f, 0.5f, -5.0f }, { 0, 0, 1 });
  EXPECT_NEAR(back.a, opacity(BackTau, 2), 1e-5f);
  EXPECT_NEAR(back.r, 0.0f, 1e-6f);
}

TEST(RayCaster, PlaneCrossedOutsideTheCellGivesOneValue)
{
  // The plane x = 0.9 of the block (world 1.3); a ray entering the bottom face at world x = -0.4
  // and rising 2 for every 1 across leaves through the top face at x = 0.6: the plane lies
  // beyond t_out one way and before t_in the other, so the whole segment, sqrt(5) long, is back.
  const svx::Plane plane{ { 1, 0, 0 }, -0.4f };
  const glm::vec3 direction = glm::normalize(glm::vec3(1, 2, 0));
  const glm::vec4 up = castOne(plane, glm::vec3(-0.4f, -0.5f, 0.5f) - 3.0f * direction, direction);
  EXPECT_NEAR(up.a, opacity(BackTau, std::sqrt(5.0f)), 1e-4f);
  EXPECT_NEAR(up.r, 0.0f, 1e-6f);
  const glm::vec4 down = castOne(plane, glm::vec3(0.6f, 1.5f, 0.5f) + 3.0f * direction, -direction);
  EXPECT_NEAR(down.a, up.a, 1e-5f);
  EXPECT_NEAR(down.r, 0.0f, 1e-6f);
}

TEST(RayCaster, ObliquePlaneSplitsTheSegmentWhereItIsCrossed)
{
  // Plane normal (1, 1, 0)/sqrt(2) through the block centre; a ray along +x at world y = 0.25
  // (block 0.375) crosses it at block x = 0.625 (world 0.75): 1.25 of back, then 0.75 of front.
  const svx::Plane plane{ glm::normalize(glm::vec3(1, 1, 0)), 0.0f };
  const glm::vec4 c = castOne(plane, { -5.0f, 0.25f, 0.5f }, { 1, 0, 0 });
  EXPECT_NEAR(c.a, 1.0f - std::exp(-(BackTau * 1.25f + FrontTau * 0.75f)), 2e-3f);
  EXPECT_NEAR(c.b, opacity(BackTau, 1.25f), 2e-3f);
}

TEST(RayCaster, SplitVoxelsAreShadedWithTheirPlaneAndUniformOnesNot)
{
  // Face-on, the headlight meets the plane's normal head-on: colour (ka + kd) rgb + ks per
  // material; the same ray through a uniform voxel gets the colour unshaded.
  const svx::Plane plane{ { 1, 0, 0 }, 0.0f };
  svx::RenderSettings shaded = unshaded();
  shaded.shading.enabled = true;
  const glm::vec3 from(5.0f, 0.5f, 0.5f), direction(-1, 0, 0);
  svx::Renderer split(singleVoxel(plane));
  const svx::RenderedImage lit = split.render(rayCamera(from, direction), twoMaterials(), shaded);
  const svx::RenderedImage flat = split.render(rayCamera(from, direction), twoMaterials(), unshaded());
  const svx::Shading& s = shaded.shading;
  const float cosine = std::abs(svx::decodePlane(svx::encodePlane(plane)).normal.x);
  const float gain = s.ambient + s.diffuse * cosine;
  const float highlight = s.specular * std::pow(cosine, s.specularPower);
  // Each material's weight is its share of the opacity: weight * (gain rgb + highlight).
  const float redWeight = flat.rgba[0].r, blueWeight = flat.rgba[0].b;
  EXPECT_NEAR(lit.rgba[0].r, gain * redWeight + highlight * (redWeight + blueWeight), 1e-5f);
  EXPECT_NEAR(lit.rgba[0].b, gain * blueWeight + highlight * (redWeight + blueWeight), 1e-5f);
  EXPECT_NEAR(lit.rgba[0].a, flat.rgba[0].a, 1e-6f);

  auto volume = std::make_shared<svx::SplitVoxelVolume>();
  volume->info.dims = svx::Dims(2);
  volume->info.codec = svx::ValueCodec::forIntensity(svx::ScalarType::UInt8, 0, 255);
  svx::SplitVoxelLevel level;
  level.blockSize = 2;
  level.dims = svx::Dims(1);
  level.voxels = { svx::makeUniformVoxel(1) };
  volume->levels.push_back(level);
  svx::Renderer uniform(svx::memorySource(volume));
  const glm::vec4 u = uniform.render(rayCamera(from, direction), twoMaterials(), shaded).rgba[0];
  EXPECT_NEAR(u.r, opacity(FrontTau, 2), 1e-5f);
  EXPECT_NEAR(u.a, opacity(FrontTau, 2), 1e-5f);
}

TEST(RayCaster, SphereSilhouetteMatchesTheDisk)
{
  // An opaque labelled ball of radius 20 voxels, seen along -z by parallel and perspective
  // cameras: pixels reaching opacity 0.5 form its disk, within part of a cell.
  svx::Renderer renderer(labelledBall(64, 20.0f, 8));
  svx::TransferFunctionTable table;
  table.resize(2);
  table.set(1, glm::vec3(1.0f), 5.0f);
  for (bool parallel : { true, false })
  {
    const int size = 61;
    svx::Camera camera = svx::lookAt({ 31.5f, 31.5f, 300.0f }, glm::vec3(31.5f), { 0, 1, 0 }, 15.0f, size, size);
    camera.parallel = parallel;
    camera.parallelScale = 32.0f;
    for (int level : { 1, 2, 3 })
    {
      svx::RenderSettings settings;
      settings.cut.forcedLevel = level;
      const svx::RenderedImage image = renderer.render(camera, table, settings);
      int both = 0, either = 0;
      for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
        {
          const svx::Ray ray = camera.pixelRay(x, y);
          // Distance of the ray (a line) from the ball's centre.
          const glm::vec3 toCentre = glm::vec3(31.5f) - ray.origin;
          const float distance = glm::length(toCentre - glm::dot(toCentre, ray.direction) * ray.direction);
          const bool disk = distance < 20.0f;
          const bool drawn = image.rgba[static_cast<size_t>(y) * size + x].a >= 0.5f;
          both += disk && drawn;
          either += disk || drawn;
        }
      const double iou = static_cast<double>(both) / either;
      std::cout << "[ figures  ] ball silhouette, " << (parallel ? "parallel" : "perspective") << ", level " << level
                << ": IoU " << iou << ", " << image.cutBricks << " bricks, " << image.bricksTouched << " touched\n";
      // The outline may be off by part of a cell (2^level voxels) on a radius of 20 voxels.
      EXPECT_GT(iou, level == 1 ? 0.9 : (level == 2 ? 0.85 : 0.6));
    }
  }
}

TEST(RayCaster, SameImageForAnyThreadCount)
{
  const svx::Dims dims(48, 40, 36);
  const std::vector<uint8_t> head = svx::makeSheppLogan(dims);
  svx::OctreeOptions octree;
  octree.brickSize = 8;
  auto volume =
    std::make_shared<svx::SplitVoxelVolume>(svx::buildOctree(head.data(), dims, svx::VolumeKind::Intensity, octree));
  svx::Renderer renderer(svx::memorySource(volume));
  svx::TransferFunctionTable table;
  table.resize(256);
  for (int c = 40; c < 256; ++c)
  {
    table.set(static_cast<uint16_t>(c), glm::vec3(c / 255.0f, 0.5f, 1.0f - c / 255.0f), 0.02f * (c - 40) / 215.0f);
  }
  const svx::Camera camera = svx::lookAt({ 90, 70, 80 }, { 24, 20, 18 }, { 0, 0, 1 }, 30.0f, 37, 29);
  svx::RenderSettings one;
  one.task.threads = 1;
  svx::RenderSettings two = one;
  two.task.threads = 2;
  const svx::RenderedImage a = renderer.render(camera, table, one);
  const svx::RenderedImage b = renderer.render(camera, table, two);
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  double total = 0.0;
  for (size_t i = 0; i < a.rgba.size(); ++i)
  {
    ASSERT_EQ(a.rgba[i], b.rgba[i]) << "pixel " << i;
    ASSERT_EQ(a.hitDepth[i], b.hitDepth[i]) << "pixel " << i;
    total += a.rgba[i].a;
  }
  EXPECT_GT(total, 10.0) << "the head must show";
}

TEST(CutSelection, ToleranceAndTransferFunctionChooseTheLeaves)
{
  const svx::Dims dims(64);
  const std::vector<uint8_t> scene = svx::makeShapesScene(dims);
  svx::OctreeOptions octree;
  octree.brickSize = 8;
  auto volume =
    std::make_shared<svx::SplitVoxelVolume>(svx::buildOctree(scene.data(), dims, svx::VolumeKind::Labels, octree));
  const auto source = svx::memorySource(volume);
  const svx::OctreeIndex index(*source, svx::Representation::Split);
  EXPECT_EQ(index.finestLevel(), 1);
  EXPECT_EQ(index.coarsestLevel(), 3);
  svx::TransferFunctionTable all;
  all.resize(7);
  for (uint16_t c = 1; c < 7; ++c)
  {
    all.set(c, glm::vec3(1.0f), 1.0f);
  }
  const svx::Camera camera = svx::lookAt({ 32, 32, 200 }, glm::vec3(32), { 0, 1, 0 }, 30.0f, 200, 200);
  const glm::vec3 origin(0.0f), spacing(1.0f);
  svx::CutRequest coarse;
  coarse.pixelTolerance = 1000.0f;
  const svx::Cut root = svx::selectCut(index, camera, origin, spacing, svx::VisibleCodes(all), coarse);
  ASSERT_EQ(root.leaves.size(), 1u);
  EXPECT_EQ(root.leaves[0].level, 3);
  svx::CutRequest fine;
  fine.pixelTolerance = 0.01f;
  const svx::Cut finest = svx::selectCut(index, camera, origin, spacing, svx::VisibleCodes(all), fine);
  for (const svx::CutLeaf& leaf : finest.leaves)
  {
    EXPECT_EQ(leaf.level, 1);
  }
  EXPECT_GT(finest.leaves.size(), 8u);
  // Only the thin plate (label 5) visible: bricks without it, at every level below, are skipped.
  svx::TransferFunctionTable plate;
  plate.resize(7);
  plate.set(5, glm::vec3(1.0f), 1.0f);
  const svx::Cut platesOnly = svx::selectCut(index, camera, origin, spacing, svx::VisibleCodes(plate), fine);
  EXPECT_LT(platesOnly.leaves.size(), finest.leaves.size());
  EXPECT_GT(platesOnly.leaves.size(), 0u);
  svx::TransferFunctionTable none;
  none.resize(7);
  EXPECT_TRUE(svx::selectCut(index, camera, origin, spacing, svx::VisibleCodes(none), fine).leaves.empty());
  svx::CutRequest forced;
  forced.forcedLevel = 2;
  for (const svx::CutLeaf& leaf : svx::selectCut(index, camera, origin, spacing, svx::VisibleCodes(all), forced).leaves)
  {
    EXPECT_EQ(leaf.level, 2);
  }
  forced.forcedLevel = 0;
  EXPECT_THROW(svx::selectCut(index, camera, origin, spacing, svx::VisibleCodes(all), forced), std::invalid_argument);
}

TEST(RayCaster, AFarCameraSeesWhatANearOneSees)
{
  // Parallel rays are the same lines whether they start 300 or 40000 voxels away; from 40000,
  // a fixed nudge of 1e-4 is below one unit in the last place of t (0.004), which once stopped
  // rays from advancing. Both images must be the same, up to rounding.
  svx::Renderer renderer(labelledBall(32, 10.0f, 4));
  svx::TransferFunctionTable table;
  table.resize(2);
  table.set(1, glm::vec3(1.0f), 0.2f);
  const glm::vec3 direction = glm::normalize(glm::vec3(1.0f, 0.7f, 0.3f));
  std::vector<glm::vec4> images[2];
  int i = 0;
  for (float distance : { 300.0f, 40000.0f })
  {
    svx::Camera camera =
      svx::lookAt(glm::vec3(15.5f) - distance * direction, glm::vec3(15.5f), { 0, 0, 1 }, 15.0f, 41, 41);
    camera.parallel = true;
    camera.parallelScale = 16.0f;
    images[i++] = renderer.render(camera, table, svx::RenderSettings{}).rgba;
  }
  float worst = 0.0f;
  for (size_t p = 0; p < images[0].size(); ++p)
  {
    worst = std::max(worst, std::abs(images[0][p].a - images[1][p].a));
  }
  EXPECT_LT(worst, 0.02f);
}
