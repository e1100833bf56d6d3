#include "MeshSurfacePlanes.h"

#include "../fit/PlaneVolume.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace svx::vdb
{

namespace
{
/// The point of triangle abc nearest p (Ericson, Real-Time Collision Detection, 5.1.5).
glm::dvec3 closestOnTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c)
{
  const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0)
    return a;
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3)
    return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
    return a + ab * (d1 / (d1 - d3));
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6)
    return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
    return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}
} // namespace

/// One mesh in the cells' units (voxel v spans [v, v + 1)), its triangles in buckets of
/// Bucket units by their bounds, searched ring by ring around a point.
struct MeshSurfacePlanes::Surface
{
  static constexpr double Bucket = 4.0;
  std::vector<glm::dvec3> points;
  std::vector<glm::ivec3> triangles;
  std::unordered_map<uint64_t, std::vector<uint32_t>> buckets;

  static uint64_t key(const glm::ivec3& b)
  {
    return (uint64_t(uint32_t(b.x) & 0x1fffff) << 42) | (uint64_t(uint32_t(b.y) & 0x1fffff) << 21) |
      uint64_t(uint32_t(b.z) & 0x1fffff);
  }
  static glm::ivec3 bucketOf(const glm::dvec3& p) { return glm::ivec3(glm::floor(p / Bucket)); }

  /// The nearest point and its triangle, searched within `reach` units; false beyond.
  bool nearest(const glm::dvec3& p, double reach, glm::dvec3& at, glm::dvec3& normal) const
  {
    const glm::ivec3 home = bucketOf(p);
    double best = std::numeric_limits<double>::max();
    const int rings = static_cast<int>(std::ceil(reach / Bucket)) + 1;
    for (int r = 0; r <= rings; ++r)
    {
      for (int z = -r; z <= r; ++z)
        for (int y = -r; y <= r; ++y)
          for (int x = -r; x <= r; ++x)
          {
            if (std::max({ std::abs(x), std::abs(y), std::abs(z) }) != r)
            {
              continue; // the shell of ring r only
            }
            const auto it = buckets.find(key(home + glm::ivec3(x, y, z)));
            if (it == buckets.end())
            {
              continue;
            }
            for (uint32_t t : it->second)
            {
              const glm::ivec3& tri = triangles[t];
              const glm::dvec3 q =
                closestOnTriangle(p, points[size_t(tri.x)], points[size_t(tri.y)], points[size_t(tri.z)]);
              const double d = glm::length(p - q);
              if (d < best)
              {
                best = d;
                at = q;
                normal = glm::cross(
                  points[size_t(tri.y)] - points[size_t(tri.x)], points[size_t(tri.z)] - points[size_t(tri.x)]);
              }
            }
          }
      // Everything nearer than the rings searched so far has been seen.
      if (best <= r * Bucket)
      {
        break;
      }
    }
    return best <= reach;
  }
};

MeshSurfacePlanes::MeshSurfacePlanes(
  std::shared_ptr<const MeshVoxelizer> labels, const std::vector<TriangleMesh>& meshes)
  : Labels(std::move(labels))
{
  const VoxelGrid& grid = Labels->grid();
  for (size_t m = 0; m < meshes.size(); ++m)
  {
    // Only a closed mesh's surface is its label's boundary: a sealed scan's runs where the
    // closing filled its holes and narrow hollows, and a surface-only one is a sheet.
    if (m >= Labels->reports().size())
    {
      break;
    }
    // By label; a label shared by several meshes has the last one's.
    const size_t label = Labels->label(m);
    Surfaces.resize(std::max(Surfaces.size(), label + 1));
    if (!Labels->reports()[m].closed)
    {
      Surfaces[label] = nullptr;
      continue;
    }
    const TriangleMesh& mesh = meshes[m];
    auto s = std::make_unique<Surface>();
    s->points.reserve(mesh.points.size());
    for (const glm::vec3& p : mesh.points)
    {
      s->points.push_back((glm::dvec3(p) - grid.origin) / grid.voxelSize + 0.5);
    }
    s->triangles = mesh.triangles;
    for (size_t t = 0; t < s->triangles.size(); ++t)
    {
      const glm::ivec3& tri = s->triangles[t];
      const glm::dvec3 &a = s->points[size_t(tri.x)], &b = s->points[size_t(tri.y)], &c = s->points[size_t(tri.z)];
      const glm::ivec3 lo = Surface::bucketOf(glm::min(a, glm::min(b, c)));
      const glm::ivec3 hi = Surface::bucketOf(glm::max(a, glm::max(b, c)));
      for (int z = lo.z; z <= hi.z; ++z)
        for (int y = lo.y; y <= hi.y; ++y)
          for (int x = lo.x; x <= hi.x; ++x)
          {
            s->buckets[Surface::key(glm::ivec3(x, y, z))].push_back(static_cast<uint32_t>(t));
          }
    }
    Surfaces[label] = std::move(s);
  }
}

MeshSurfacePlanes::~MeshSurfacePlanes() = default;

std::optional<Plane> MeshSurfacePlanes::plane(const glm::dvec3& corner, double size, double back, double front) const
{
  // The surface between the two: the later mesh's.
  const int label = static_cast<int>(std::max(back, front));
  if (label < 1 || label >= static_cast<int>(Surfaces.size()) || !Surfaces[size_t(label)] || back == front)
  {
    return std::nullopt;
  }
  const glm::dvec3 centre = corner + 0.5 * size;
  glm::dvec3 at, facing;
  if (!Surfaces[size_t(label)]->nearest(centre, 0.87 * size, at, facing) || glm::length(facing) == 0.0)
  {
    return std::nullopt; // the surface does not cross this cell
  }
  const double distance = glm::length(centre - at);
  glm::dvec3 n = distance > 1e-6 * size ? (centre - at) / distance : glm::normalize(facing);
  const glm::ivec3 lo = glm::max(glm::ivec3(glm::floor(corner)), glm::ivec3(0));
  const glm::ivec3 hi = glm::min(glm::ivec3(glm::floor(corner + size)), Labels->grid().dims);
  if (!glm::all(glm::lessThan(lo, hi)))
  {
    return std::nullopt;
  }
  std::vector<uint16_t> labels(voxelCount(hi - lo));
  Labels->labelBox(lo, hi, labels.data());
  // Which way: from the back label's voxels towards the front's (their barycentres).
  glm::dvec3 sums[2] = { glm::dvec3(0.0), glm::dvec3(0.0) };
  size_t counts[2] = { 0, 0 };
  size_t i = 0;
  for (int z = lo.z; z < hi.z; ++z)
    for (int y = lo.y; y < hi.y; ++y)
      for (int x = lo.x; x < hi.x; ++x, ++i)
      {
        const int side = labels[i] == front ? 1 : labels[i] == back ? 0 : -1;
        if (side >= 0)
        {
          sums[side] += glm::dvec3(x, y, z);
          ++counts[side];
        }
      }
  if (counts[0] == 0 || counts[1] == 0)
  {
    return std::nullopt;
  }
  if (glm::dot(n, sums[1] / double(counts[1]) - sums[0] / double(counts[0])) < 0.0)
  {
    n = -n;
  }
  const glm::vec3 normal(n);
  if (size <= 2.0)
  {
    // The tangent plane: n . (x - 0.5) + d = 0 through `at`, in the cell's frame.
    return Plane{ normal, static_cast<float>(-glm::dot(n, (at - corner) / size - 0.5)) };
  }
  // Voxels outside the grid count as background.
  size_t behind = counts[0];
  const double all = size * size * size;
  if (back == 0.0)
  {
    behind += static_cast<size_t>(all) - labels.size();
  }
  return Plane{ normal, offsetForVolume(normal, double(behind) / all) };
}

} // namespace svx::vdb
