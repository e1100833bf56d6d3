// The embedded default volumes: the shapes and the phantom hold what they are said to hold.
#include "svx/input/Phantoms.h"

#include <gtest/gtest.h>

#include <set>

TEST(Phantoms, ShapesSceneHoldsEveryLabel)
{
  const svx::Dims dims(64);
  const std::vector<uint8_t> scene = svx::makeShapesScene(dims);
  const std::set<uint8_t> labels(scene.begin(), scene.end());
  EXPECT_EQ(labels, (std::set<uint8_t>{ 0, 1, 2, 3, 4, 5, 6 }));
  // The sphere (radius 0.32 of the half-width) is centred at (-0.45, -0.4, -0.35).
  const glm::ivec3 centre = glm::ivec3((glm::dvec3(-0.45, -0.4, -0.35) + 1.0) * 32.0);
  EXPECT_EQ(scene[svx::linearIndex(dims, centre.x, centre.y, centre.z)], 1);
  EXPECT_EQ(scene[svx::linearIndex(dims, 0, 0, 0)], 0);
}

TEST(Phantoms, SheppLoganHasSkullBrainAndBackground)
{
  const svx::Dims dims(64);
  const std::vector<uint8_t> head = svx::makeSheppLogan(dims, 0.0);
  const auto at = [&](double x, double y, double z)
  {
    const glm::ivec3 v((glm::dvec3(x, y, z) + 1.0) * 32.0);
    return head[svx::linearIndex(dims, v.x, v.y, v.z)];
  };
  EXPECT_EQ(at(0.0, 0.95, 0.0), 0);   // outside the head
  EXPECT_EQ(at(0.0, 0.9, 0.0), 255);  // skull: density 1
  EXPECT_EQ(at(0.0, -0.3, -0.5), 51); // brain: 1 - 0.8 = 0.2
  EXPECT_EQ(at(0.22, 0.0, 0.0), 0);   // left ventricle: 0.2 - 0.2
  const std::vector<uint8_t> noisy = svx::makeSheppLogan(dims, 3.0);
  EXPECT_EQ(noisy, svx::makeSheppLogan(dims, 3.0)) << "the noise has a fixed seed";
  EXPECT_NE(noisy, head);
}
