// The smooth reconstruction of split levels against analytic answers: uniform cells blend
// linearly between cell centres, a kept plane or a split neighbour stops the blend, the edge
// ramp keeps the step's integral, labels are never blended, and shading follows the gradient's
// strength.
#include "svx/octree/VolumeSource.h"
#include "svx/render/Renderer.h"
#include "svx/render/Lighting.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{
/// A row of level-1 cells along x (a 2n x 2 x 2 voxel volume, world origin 0, spacing 1).
std::shared_ptr<const svx::VolumeSource> row(const std::vector<svx::SplitVoxel>& cells, svx::ValueCodec codec)
{
  auto volume = std::make_shared<svx::SplitVoxelVolume>();
  volume->info.dims = svx::Dims(2 * static_cast<int>(cells.size()), 2, 2);
  volume->info.codec = std::move(codec);
  svx::SplitVoxelLevel level;
  level.blockSize = 2;
  level.dims = svx::Dims(static_cast<int>(cells.size()), 1, 1);
  level.voxels = cells;
  volume->levels.push_back(level);
  return svx::memorySource(volume);
}

svx::ValueCodec intensities()
{
  return svx::ValueCodec::forIntensity(svx::ScalarType::UInt8, 0, 255);
}

/// White, with extinction tau(code) for every code.
template<class Tau>
svx::TransferFunctionTable table(Tau tau)
{
  svx::TransferFunctionTable t;
  t.resize(256);
  for (int c = 0; c < 256; ++c)
  {
    t.set(static_cast<uint16_t>(c), glm::vec3(1.0f), tau(c));
  }
  return t;
}

/// Visible only for codes in [lo, hi].
svx::TransferFunctionTable band(int lo, int hi)
{
  return table([=](int c) { return c >= lo && c <= hi ? 1.0f : 0.0f; });
}

svx::RenderSettings smooth(float edgeWidth = 2.0f)
{
  svx::RenderSettings s;
  s.reconstruction.split = svx::SplitReconstruction::Smooth;
  s.reconstruction.edgeWidth = edgeWidth;
  s.shading.enabled = false;
  s.earlyTermination = 1.0f;
  return s;
}

/// The pixel of a 1 x 1 parallel camera looking along +x through the row's middle (voxel y, z
/// = 1, the centres of the cells in y and z).
svx::RenderedImage alongX(const std::shared_ptr<const svx::VolumeSource>& volume,
  const svx::TransferFunctionTable& transfer, const svx::RenderSettings& settings)
{
  svx::Camera c = svx::lookAt({ -5.0f, 0.5f, 0.5f }, { 0.0f, 0.5f, 0.5f }, { 0, 1, 0 }, 30.0f, 1, 1);
  c.parallel = true;
  c.parallelScale = 1e-3f;
  svx::Renderer renderer(volume);
  return renderer.render(c, transfer, settings);
}

svx::SplitVoxel uniform(uint16_t code)
{
  return svx::makeUniformVoxel(code);
}
} // namespace

TEST(SplitField, UniformCellsBlendLinearlyBetweenCellCentres)
{
  // Cells 20, 60, 100, 140: along x the field is linear between the centres (voxels 1, 3, 5,
  // 7) and constant in the outer half cells. With tau = k code^2 the optical depth is
  // k (1 * 20^2 + sum over the three spans of 2 (a^2 + ab + b^2) / 3 + 1 * 140^2) = k 65600,
  // against k 2 (20^2 + 60^2 + 100^2 + 140^2) = k 67200 for constant cells.
  const auto volume = row({ uniform(20), uniform(60), uniform(100), uniform(140) }, intensities());
  const float k = 1.0f / 65600.0f;
  const auto transfer = table([=](int c) { return k * static_cast<float>(c * c); });
  // The samples fall at fixed places along the ray (parts of a voxel at 2 samples per cell
  // edge, here from voxel 0), not where the field has its kinks (the outer cells' centres,
  // voxels 1 and 7, where it turns constant): the midpoint rule is then 0.6 % off in optical
  // depth. At 4 samples per cell the parts end on the kinks.
  svx::RenderSettings dense = smooth();
  dense.reconstruction.samplesPerCell = 4.0f;
  const float blended = alongX(volume, transfer, dense).rgba[0].a;
  EXPECT_NEAR(blended, 1.0f - std::exp(-1.0f), 1e-3f);
  EXPECT_NEAR(alongX(volume, transfer, smooth()).rgba[0].a, 1.0f - std::exp(-1.0f), 5e-3f);
  svx::RenderSettings constant = smooth();
  constant.reconstruction.split = svx::SplitReconstruction::Constant;
  EXPECT_NEAR(alongX(volume, transfer, constant).rgba[0].a, 1.0f - std::exp(-67200.0f * k), 1e-4f);
}

TEST(SplitField, AKeptPlaneStopsTheBlend)
{
  // 50 | 150: blended, the values between them show; with the boundary plane that the first
  // cell kept on its face, each cell keeps its own value and nothing in [60, 140] appears.
  const auto transfer = band(60, 140);
  const auto open = row({ uniform(50), uniform(150) }, intensities());
  EXPECT_GT(alongX(open, transfer, smooth()).rgba[0].a, 0.2f);
  const svx::Plane face{ { 1, 0, 0 }, -0.5f }; // local x = 1, the cell on its back side
  const auto closed = row({ svx::makeUniformVoxel(50, face), uniform(150) }, intensities());
  ASSERT_TRUE(closed->splitLevel(1)->voxels[0].hasPlane());
  EXPECT_EQ(alongX(closed, transfer, smooth()).rgba[0].a, 0.0f);
}

TEST(SplitField, ASplitNeighbourGivesTheValueOfItsSide)
{
  // A split cell (back 50 below local x = 0.25, front 150 above) beside a uniform 150: the
  // uniform cell blends with the split cell's front value, the split cell keeps its sides
  // apart; with a sharp plane (edge width 0) nothing in [60, 140] appears anywhere.
  const svx::SplitVoxel split = svx::makeSplitVoxel({ { 1, 0, 0 }, -0.25f }, 150, 50);
  ASSERT_TRUE(split.isSplit());
  const auto volume = row({ split, uniform(150) }, intensities());
  EXPECT_EQ(alongX(volume, band(60, 140), smooth(0.0f)).rgba[0].a, 0.0f);
  // The ramp joins the two sides across the plane, and only there.
  EXPECT_GT(alongX(volume, band(60, 140), smooth(1.0f)).rgba[0].a, 0.3f);
}

TEST(SplitField, TheEdgeRampKeepsTheStepsIntegral)
{
  // A plane through the cell centre, 0 behind and 200 in front: for extinction linear in the
  // value, the ramp (symmetric about the plane) gathers the step's optical depth,
  // k (1 * 0 + 1 * 200) = 1 for k = 1/200.
  const svx::SplitVoxel split = svx::makeSplitVoxel({ { 1, 0, 0 }, 0.0f }, 200, 0);
  const auto volume = row({ split }, intensities());
  const auto transfer = table([](int c) { return static_cast<float>(c) / 200.0f; });
  const float expected = 1.0f - std::exp(-1.0f);
  for (float width : { 0.0f, 0.5f, 1.0f })
  {
    for (auto reconstruction : { svx::SplitReconstruction::Constant, svx::SplitReconstruction::Smooth })
    {
      svx::RenderSettings s = smooth(width);
      s.reconstruction.split = reconstruction;
      EXPECT_NEAR(alongX(volume, transfer, s).rgba[0].a, expected, 5e-3f) << "edge width " << width;
    }
  }
}

TEST(SplitField, LabelsAreNeverBlended)
{
  // Labels 1 | 3 side by side: label 2 never appears, and every hit is a label of the cells.
  const auto codec = svx::ValueCodec::forLabels({ 0, 1, 2, 3 });
  const auto volume = row({ uniform(codec.encode(1)), uniform(codec.encode(3)) }, codec);
  const uint16_t two = codec.encode(2);
  EXPECT_EQ(alongX(volume, band(two, two), smooth()).rgba[0].a, 0.0f);
  const svx::RenderedImage all = alongX(volume, band(1, 3), smooth());
  EXPECT_GT(all.rgba[0].a, 0.5f);
  EXPECT_EQ(all.hitCode[0], codec.encode(1));
}

TEST(Lighting, ShadingFollowsTheGradientsStrength)
{
  svx::Shading s;
  s.fullShadingGradient = 16.0f;
  const glm::vec3 normal(1, 0, 0), eye(1, 0, 0), inverseSpacing(1.0f);
  const float shaded = s.ambient + s.diffuse;
  // Half the full strength: half way between unshaded and shaded.
  const svx::raycast::Light half = svx::raycast::lightAt(normal, 8.0f, inverseSpacing, eye, s);
  EXPECT_NEAR(half.diffuse, 0.5f + 0.5f * shaded, 1e-6f);
  EXPECT_NEAR(half.specular, 0.5f * s.specular, 1e-6f);
  const svx::raycast::Light full = svx::raycast::lightAt(normal, 40.0f, inverseSpacing, eye, s);
  EXPECT_NEAR(full.diffuse, shaded, 1e-6f);
  const svx::raycast::Light none = svx::raycast::lightAt(normal, 0.0f, inverseSpacing, eye, s);
  EXPECT_EQ(none.diffuse, 1.0f);
  EXPECT_EQ(none.specular, 0.0f);
  s.fullShadingGradient = 0.0f; // VTK's rule: any direction shades fully
  EXPECT_NEAR(svx::raycast::lightAt(normal, 1e-3f, inverseSpacing, eye, s).diffuse, shaded, 1e-6f);
}

TEST(SplitField, HomogeneousCellsStayUnshadedAndSlopesAreShaded)
{
  const auto transfer = table([](int) { return 0.05f; });
  svx::RenderSettings lit = smooth();
  lit.shading.enabled = true;
  lit.shading.specular = 0.0f;
  const svx::RenderSettings flat = smooth();
  const auto even = row({ uniform(100), uniform(100), uniform(100) }, intensities());
  EXPECT_FLOAT_EQ(alongX(even, transfer, lit).rgba[0].r, alongX(even, transfer, flat).rgba[0].r);
  // A slope of 40 codes per voxel along the ray, above the full-shading strength of 255/16:
  // lit head-on, without specular, the slope's samples take ambient + diffuse = 0.8 of their
  // colour; only the flat outer half cells stay unshaded.
  const auto slope = row({ uniform(20), uniform(100), uniform(180) }, intensities());
  EXPECT_LT(alongX(slope, transfer, lit).rgba[0].r, 0.9f * alongX(slope, transfer, flat).rgba[0].r);
}
