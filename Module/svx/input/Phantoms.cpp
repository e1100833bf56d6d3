#include "Phantoms.h"

#include "../Parallel.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace svx
{

namespace
{
/// Calls f(i, p) for every voxel of slices [z0, z1), on every core: i its index in the slab,
/// p its centre mapped to [-1, 1]^3.
template<class F>
void forEachVoxel(const Dims& dims, int z0, int z1, const F& f)
{
  parallelForRows(dims.y, z1 - z0, {},
    [&](int y, int dz)
    {
      const int z = z0 + dz;
      for (int x = 0; x < dims.x; ++x)
      {
        const glm::dvec3 p = (glm::dvec3(x, y, z) + 0.5) / glm::dvec3(dims) * 2.0 - 1.0;
        f(linearIndex(dims, x, y, dz), p);
      }
    });
}

/// A standard normal number for each voxel index, the same whatever order voxels are made in
/// (splitmix64 of the seed and the index, then Box-Muller).
double normalAt(uint64_t seed, uint64_t index)
{
  const auto mix = [](uint64_t z)
  {
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  };
  const uint64_t a = mix(seed ^ (index * 2));
  const uint64_t b = mix(seed ^ (index * 2 + 1));
  const double u = (static_cast<double>(a >> 11) + 0.5) * 0x1.0p-53;
  const double v = static_cast<double>(b >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * 3.14159265358979323846 * v);
}

glm::dmat3 rotationZYX(double az, double ay, double ax)
{
  const double cz = std::cos(az), sz = std::sin(az);
  const double cy = std::cos(ay), sy = std::sin(ay);
  const double cx = std::cos(ax), sx = std::sin(ax);
  const glm::dmat3 rz(cz, sz, 0, -sz, cz, 0, 0, 0, 1);
  const glm::dmat3 ry(cy, 0, -sy, 0, 1, 0, sy, 0, cy);
  const glm::dmat3 rx(1, 0, 0, 0, cx, sx, 0, -sx, cx);
  return rz * ry * rx;
}
} // namespace

std::vector<uint8_t> makeShapesScene(const Dims& dims)
{
  std::vector<uint8_t> labels(voxelCount(dims), 0);
  makeShapesSlab(dims, 0, dims.z, labels.data());
  return labels;
}

std::vector<uint8_t> makeSheppLogan(const Dims& dims, double noiseSigma)
{
  std::vector<uint8_t> values(voxelCount(dims), 0);
  makeSheppLoganSlab(dims, 0, dims.z, noiseSigma, values.data());
  return values;
}

void makeShapesSlab(const Dims& dims, int z0, int z1, uint8_t* labels)
{
  const glm::dmat3 boxFrame = glm::transpose(rotationZYX(0.5, 0.3, 0.2));
  const glm::dmat3 plateFrame = glm::transpose(rotationZYX(-0.4, 0.6, 0.0));
  forEachVoxel(dims, z0, z1,
    [&](size_t i, const glm::dvec3& p)
    {
      uint8_t label = 0;
      if (glm::length(p - glm::dvec3(-0.45, -0.4, -0.35)) < 0.32)
      {
        label = 1;
      }
      const glm::dvec3 b = boxFrame * (p - glm::dvec3(0.45, -0.4, -0.3));
      if (std::abs(b.x) < 0.25 && std::abs(b.y) < 0.18 && std::abs(b.z) < 0.22)
      {
        label = 2;
      }
      const glm::dvec3 c = p - glm::dvec3(-0.45, 0.45, 0.0);
      if (std::hypot(c.x, c.z) < 0.18 && std::abs(c.y) < 0.4)
      {
        label = 3;
      }
      const glm::dvec3 t = p - glm::dvec3(0.4, 0.4, 0.35);
      const double ring = std::hypot(t.x, t.y) - 0.3;
      if (std::hypot(ring, t.z) < 0.1)
      {
        label = 4;
      }
      // A plate about 2.5 % of the volume thick: thin structures are the hard case.
      const glm::dvec3 q = plateFrame * (p - glm::dvec3(0.0, 0.0, 0.45));
      if (std::abs(q.z) < 0.025 && std::abs(q.x) < 0.35 && std::abs(q.y) < 0.3)
      {
        label = 5;
      }
      const glm::dvec3 k = p - glm::dvec3(0.0, -0.1, -0.75);
      const double height = 0.5;
      if (k.z > 0.0 && k.z < height && std::hypot(k.x, k.y) < 0.25 * (1.0 - k.z / height))
      {
        label = 6;
      }
      labels[i] = label;
    });
}

void makeSheppLoganSlab(const Dims& dims, int z0, int z1, double noiseSigma, uint8_t* values)
{
  struct Ellipsoid
  {
    double density;
    glm::dvec3 semiAxes;
    glm::dvec3 centre;
    double phi, theta, psi; // Euler angles in degrees
  };
  // The modified 3-D Shepp-Logan phantom (Toft's contrast, Kak and Slaney's 3-D layout).
  const Ellipsoid ellipsoids[] = {
    { 1.0, { 0.6900, 0.920, 0.810 }, { 0.0, 0.0, 0.0 }, 0, 0, 0 },
    { -0.8, { 0.6624, 0.874, 0.780 }, { 0.0, -0.0184, 0.0 }, 0, 0, 0 },
    { -0.2, { 0.1100, 0.310, 0.220 }, { 0.22, 0.0, 0.0 }, -18, 0, 10 },
    { -0.2, { 0.1600, 0.410, 0.280 }, { -0.22, 0.0, 0.0 }, 18, 0, 10 },
    { 0.1, { 0.2100, 0.250, 0.410 }, { 0.0, 0.35, -0.15 }, 0, 0, 0 },
    { 0.1, { 0.0460, 0.046, 0.050 }, { 0.0, 0.1, 0.25 }, 0, 0, 0 },
    { 0.1, { 0.0460, 0.046, 0.050 }, { 0.0, -0.1, 0.25 }, 0, 0, 0 },
    { 0.1, { 0.0460, 0.023, 0.050 }, { -0.08, -0.605, 0.0 }, 0, 0, 0 },
    { 0.1, { 0.0230, 0.023, 0.020 }, { 0.0, -0.606, 0.0 }, 0, 0, 0 },
    { 0.1, { 0.0230, 0.046, 0.020 }, { 0.06, -0.605, 0.0 }, 0, 0, 0 },
  };
  struct Placed
  {
    double density;
    glm::dvec3 inverseAxes;
    glm::dvec3 centre;
    glm::dmat3 rotation;
  };
  std::vector<Placed> placed;
  for (const Ellipsoid& e : ellipsoids)
  {
    const double d2r = 3.14159265358979323846 / 180.0;
    const double phi = e.phi * d2r, theta = e.theta * d2r, psi = e.psi * d2r;
    const double cph = std::cos(phi), sph = std::sin(phi);
    const double cth = std::cos(theta), sth = std::sin(theta);
    const double cps = std::cos(psi), sps = std::sin(psi);
    // z-x-z Euler rotation, rows written out (glm is column-major, hence the transpose).
    const glm::dmat3 rows(cps * cph - cth * sph * sps, cps * sph + cth * cph * sps, sps * sth,
      -sps * cph - cth * sph * cps, -sps * sph + cth * cph * cps, cps * sth, sth * sph, -sth * cph, cth);
    placed.push_back({ e.density, 1.0 / e.semiAxes, e.centre, glm::transpose(rows) });
  }
  const auto densityAt = [&](const glm::dvec3& p)
  {
    double density = 0.0;
    for (const Placed& e : placed)
    {
      const glm::dvec3 q = e.rotation * (p - e.centre) * e.inverseAxes;
      density += glm::dot(q, q) <= 1.0 ? e.density : 0.0;
    }
    return density;
  };
  // Half a voxel's diagonal, in the [-1, 1] frame; scaled by an ellipsoid's largest inverse
  // semi-axis it bounds how far, in that ellipsoid's unit frame, a voxel reaches.
  const double reach = glm::length(1.0 / glm::dvec3(dims));
  const auto nearSurface = [&](const glm::dvec3& p)
  {
    for (const Placed& e : placed)
    {
      const double r = glm::length(e.rotation * (p - e.centre) * e.inverseAxes);
      const double widest = std::max(e.inverseAxes.x, std::max(e.inverseAxes.y, e.inverseAxes.z));
      if (std::abs(r - 1.0) <= reach * widest)
      {
        return true;
      }
    }
    return false;
  };
  // A scanner integrates over each voxel: voxels that a surface crosses take the mean density
  // of 4^3 points spread over them (partial volume), so surfaces are smooth, not terraced.
  constexpr int Sub = 4;
  const glm::dvec3 voxel = 2.0 / glm::dvec3(dims);
  const size_t firstVoxel = static_cast<size_t>(dims.x) * static_cast<size_t>(dims.y) * static_cast<size_t>(z0);
  forEachVoxel(dims, z0, z1,
    [&](size_t i, const glm::dvec3& p)
    {
      double density = 0.0;
      if (nearSurface(p))
      {
        for (int k = 0; k < Sub; ++k)
          for (int j = 0; j < Sub; ++j)
            for (int n = 0; n < Sub; ++n)
            {
              density += densityAt(p + ((glm::dvec3(n, j, k) + 0.5) / double(Sub) - 0.5) * voxel);
            }
        density /= double(Sub * Sub * Sub);
      }
      else
      {
        density = densityAt(p);
      }
      double v = density * 255.0;
      if (noiseSigma > 0.0)
      {
        v += noiseSigma * normalAt(20101103u, firstVoxel + i);
      }
      values[i] = static_cast<uint8_t>(std::clamp(std::round(v), 0.0, 255.0));
    });
}

} // namespace svx
