/**
 * @file TestMeshes.h
 * @brief Test helper: meshes with closed forms.
 */
#pragma once

#include "svx/vdb/MeshVoxelizer.h"

#include <cmath>

namespace svx::test
{

/// A UV sphere; triangles whose centre lies above `capZ` times the radius are left out (a
/// round hole at the top).
inline svx::vdb::TriangleMesh sphere(const glm::vec3& centre, float radius, float capZ = 2.0f)
{
  svx::vdb::TriangleMesh m;
  const int nu = 160, nv = 80;
  m.points.push_back(centre + glm::vec3(0, 0, -radius));
  for (int v = 1; v < nv; ++v)
    for (int u = 0; u < nu; ++u)
    {
      const float th = 3.14159265f * v / nv, ph = 6.2831853f * u / nu;
      m.points.push_back(
        centre + radius * glm::vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), -std::cos(th)));
    }
  m.points.push_back(centre + glm::vec3(0, 0, radius));
  const auto id = [&](int v, int u) { return 1 + (v - 1) * nu + u % nu; };
  const auto add = [&](int a, int b, int c)
  {
    if ((m.points[a].z + m.points[b].z + m.points[c].z) / 3.0f - centre.z <= capZ * radius)
    {
      m.triangles.emplace_back(a, b, c);
    }
  };
  for (int u = 0; u < nu; ++u)
  {
    add(0, id(1, u + 1), id(1, u));
    add(id(nv - 1, u), id(nv - 1, u + 1), static_cast<int>(m.points.size()) - 1);
  }
  for (int v = 1; v < nv - 1; ++v)
    for (int u = 0; u < nu; ++u)
    {
      add(id(v, u), id(v, u + 1), id(v + 1, u + 1));
      add(id(v, u), id(v + 1, u + 1), id(v + 1, u));
    }
  return m;
}

} // namespace svx::test
