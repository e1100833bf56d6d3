/**
 * @file PlaneVolume.h
 * @brief How much of a cell lies behind a plane, and the plane of a given normal that leaves a
 * given share behind it: so that a plane turned to another normal keeps the labels' volumes.
 */
#pragma once

#include "../encoding/PlaneCode.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace svx
{

/// The share of the unit cell where n . (x - 0.5) + d < 0 (the back side), integrated along
/// the normal's largest axis on a 24 x 24 grid of columns across the other two.
inline double volumeBehind(const Plane& plane)
{
  const glm::dvec3 n(plane.normal);
  const glm::dvec3 a = glm::abs(n);
  const int k = a.x >= a.y && a.x >= a.z ? 0 : a.y >= a.z ? 1 : 2;
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  constexpr int G = 24;
  double sum = 0.0;
  for (int u = 0; u < G; ++u)
  {
    for (int v = 0; v < G; ++v)
    {
      // Back side along axis k: n_k (x_k - 0.5) < -(d + n_i (x_i - 0.5) + n_j (x_j - 0.5)).
      const double rest = plane.offset + n[i] * ((u + 0.5) / G - 0.5) + n[j] * ((v + 0.5) / G - 0.5);
      const double edge = 0.5 - rest / n[k]; // where the plane crosses the column
      sum += n[k] > 0.0 ? std::clamp(edge, 0.0, 1.0) : 1.0 - std::clamp(edge, 0.0, 1.0);
    }
  }
  return sum / (G * G);
}

/// The offset of the plane of this normal that leaves `share` of the cell behind it.
inline float offsetForVolume(const glm::vec3& normal, double share)
{
  double lo = -plane_code::OffsetRange, hi = plane_code::OffsetRange; // volumeBehind falls from 1 to 0
  for (int step = 0; step < 24; ++step)
  {
    const double mid = 0.5 * (lo + hi);
    (volumeBehind(Plane{ normal, static_cast<float>(mid) }) > share ? lo : hi) = mid;
  }
  return static_cast<float>(0.5 * (lo + hi));
}

} // namespace svx
