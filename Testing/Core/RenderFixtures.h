/**
 * @file RenderFixtures.h
 * @brief What the renderer's tests share: a small Shepp-Logan head in 8^3 bricks, a transfer
 * function of semi-transparent shells, an orbit of near and far views, and a comparison of
 * images bit for bit.
 */
#pragma once

#include "svx/input/Phantoms.h"
#include "svx/octree/Conversion.h"
#include "svx/octree/VolumeSource.h"
#include "svx/render/Renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace svx::fixtures
{

inline const Dims HeadDims(96, 88, 80);

inline OctreeOptions smallBricks()
{
  OctreeOptions octree;
  octree.brickSize = 8;
  octree.baselines = true;
  return octree;
}

inline std::shared_ptr<const VolumeSource> head()
{
  static const std::vector<uint8_t> values = makeSheppLogan(HeadDims);
  return memorySource(std::make_shared<SplitVoxelVolume>(
    buildOctree(values.data(), HeadDims, VolumeKind::Intensity, smallBricks())));
}

inline TransferFunctionTable shells()
{
  TransferFunctionTable table;
  table.resize(256);
  for (int c = 30; c < 256; ++c)
  {
    table.set(static_cast<uint16_t>(c), glm::vec3(c / 255.0f, 0.6f, 1.0f - c / 255.0f), 0.15f * (c - 30) / 225.0f);
  }
  return table;
}

/// Views orbiting the head, near ones (fine cuts of a part) between far ones (coarse cuts).
inline std::vector<Camera> orbit()
{
  std::vector<Camera> cameras;
  const glm::vec3 centre(48, 44, 40);
  for (int k = 0; k < 4; ++k)
  {
    const float a = 1.6f * static_cast<float>(k);
    const float distance = k % 2 ? 70.0f : 400.0f;
    const glm::vec3 eye = centre + distance * glm::normalize(glm::vec3(std::cos(a), std::sin(a), k % 2 ? 0.4f : -0.4f));
    cameras.push_back(lookAt(eye, centre, { 0, 0, 1 }, 40.0f, 80, 60));
  }
  return cameras;
}

inline void expectSameImage(const RenderedImage& a, const RenderedImage& b, const std::string& what)
{
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  for (size_t i = 0; i < a.rgba.size(); ++i)
  {
    ASSERT_EQ(a.rgba[i], b.rgba[i]) << what << ", pixel " << i;
    ASSERT_EQ(a.hitDepth[i], b.hitDepth[i]) << what << ", pixel " << i;
    ASSERT_EQ(a.hitCode[i], b.hitCode[i]) << what << ", pixel " << i;
  }
}

} // namespace svx::fixtures
