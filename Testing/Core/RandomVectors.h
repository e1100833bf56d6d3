// Random directions for the tests of planes.
#pragma once

#include <glm/glm.hpp>

#include <random>

namespace svx::test
{

/// A direction drawn uniformly over the sphere.
inline glm::vec3 randomUnitVector(std::mt19937& random)
{
  std::normal_distribution<float> normal;
  glm::vec3 v;
  do
  {
    v = glm::vec3(normal(random), normal(random), normal(random));
  } while (glm::length(v) < 1e-3f);
  return glm::normalize(v);
}

} // namespace svx::test
