#include "MorphologicalClosing.h"

#include <openvdb/math/Proximity.h>
#include <openvdb/tools/LevelSetUtil.h>
#include <openvdb/tools/MeshToVolume.h>

#include <cmath>
#include <limits>
#include <optional>

namespace svx::vdb
{

namespace
{
using openvdb::BoolGrid;
using openvdb::Coord;
using openvdb::CoordBBox;
using openvdb::Int32Grid;
using openvdb::Vec3d;
using openvdb::Vec3I;
using openvdb::Vec3s;

/// A voxel the surface passes through is nearer it than half its diagonal.
constexpr float SurfaceVoxel = 0.866f;

const Coord FaceSteps[6] = { Coord(1, 0, 0), Coord(-1, 0, 0), Coord(0, 1, 0), Coord(0, -1, 0), Coord(0, 0, 1),
  Coord(0, 0, -1) };

/// The voxels within `distance` of the surface, from its unsigned distance.
BoolGrid::Ptr below(const openvdb::FloatGrid& udf, float distance)
{
  BoolGrid::Ptr mask = BoolGrid::create(false);
  auto to = mask->getAccessor();
  for (auto it = udf.cbeginValueOn(); it; ++it)
  {
    if (*it < distance)
    {
      to.setValueOn(it.getCoord());
    }
  }
  return mask;
}

/// The shell voxels at least `radius` from the outside (the voxels `enclosed` leaves out): the
/// shell eroded from without, by a propagation of each voxel's nearest outside voxel from
/// face neighbour to face neighbour within the shell (Danielsson's vector distance). The
/// outside's boundary lies between voxels: `beyond` says how far past it an outside voxel is
/// (the unsigned distance less the radius), which the distance through that voxel loses. With
/// the cavity they make the mesh's morphological closing. `deeper` counts those more than a
/// voxel further in (an open surface's shell leaves none: its middle is the radius from the
/// outside on both sides).
BoolGrid::Ptr innerShell(
  const BoolGrid& shell, const BoolGrid& enclosed, const openvdb::FloatGrid& beyond, int radius, size_t& deeper)
{
  using openvdb::Vec3i;
  const Vec3i none(std::numeric_limits<int>::max());
  openvdb::Vec3IGrid::Ptr nearest = openvdb::Vec3IGrid::create(none);
  auto near = nearest->getAccessor();
  auto inShell = shell.getConstAccessor();
  auto inEnclosed = enclosed.getConstAccessor();
  const auto distance2 = [](const Coord& c, const Vec3i& s)
  {
    const int64_t dx = c.x() - s.x(), dy = c.y() - s.y(), dz = c.z() - s.z();
    return dx * dx + dy * dy + dz * dz;
  };
  std::vector<Coord> front;
  for (auto it = shell.cbeginValueOn(); it; ++it)
  {
    const Coord c = it.getCoord();
    for (const Coord& s : FaceSteps)
    {
      if (!inEnclosed.isValueOn(c + s))
      {
        near.setValue(c, Vec3i((c + s).x(), (c + s).y(), (c + s).z()));
        front.push_back(c);
        break;
      }
    }
  }
  // Reach no further than the radius: what lies beyond stays inside.
  const int64_t reach = static_cast<int64_t>(radius + 3) * (radius + 3);
  while (!front.empty())
  {
    std::vector<Coord> next;
    for (const Coord& c : front)
    {
      const Vec3i s = near.getValue(c);
      for (const Coord& step : FaceSteps)
      {
        const Coord n = c + step;
        if (!inShell.isValueOn(n))
        {
          continue;
        }
        const int64_t d = distance2(n, s);
        const Vec3i held = near.getValue(n);
        if (d <= reach && (held == none || d < distance2(n, held)))
        {
          near.setValue(n, s);
          next.push_back(n);
        }
      }
    }
    front.swap(next);
  }
  // Within the radius of the outside's boundary, a ball of the radius rolled outside covers the
  // voxel: it is outside the closing.
  auto past = beyond.getConstAccessor();
  BoolGrid::Ptr inside = BoolGrid::create(false);
  auto to = inside->getAccessor();
  deeper = 0;
  for (auto it = shell.cbeginValueOn(); it; ++it)
  {
    const Vec3i s = near.getValue(it.getCoord());
    const double depth = s == none
      ? radius + 2.0
      : std::sqrt(static_cast<double>(distance2(it.getCoord(), s))) - past.getValue(Coord(s.x(), s.y(), s.z()));
    if (depth > radius)
    {
      to.setValueOn(it.getCoord());
      deeper += depth > radius + 1.0 ? 1 : 0;
    }
  }
  return inside;
}

/// The unsigned distance to the mesh (in voxels), `band` voxels from its surface; with the
/// triangle nearest each voxel where `nearest` is given.
openvdb::FloatGrid::Ptr unsignedDistance(
  const std::vector<Vec3s>& points, const std::vector<Vec3I>& triangles, float band, Int32Grid* nearest = nullptr)
{
  const openvdb::tools::QuadAndTriangleDataAdapter<Vec3s, Vec3I> mesh(points, triangles);
  const openvdb::math::Transform::Ptr xform = openvdb::math::Transform::createLinearTransform(1.0);
  return openvdb::tools::meshToVolume<openvdb::FloatGrid>(
    mesh, *xform, band, band, openvdb::tools::UNSIGNED_DISTANCE_FIELD, nearest);
}

/// The closing at full resolution (see the file's comment).
BoolGrid::Ptr closeAtFullResolution(
  const std::vector<Vec3s>& points, const std::vector<Vec3I>& triangles, int radius, MeshReport& report)
{
  const float r = static_cast<float>(radius);
  openvdb::FloatGrid::Ptr udf = unsignedDistance(points, triangles, r + 2.0f);
  BoolGrid::Ptr shell = below(*udf, r);
  // The shell as a level set (negative inside it): what it encloses is its walls and the cavity.
  for (auto it = udf->beginValueOn(); it; ++it)
  {
    it.setValue(*it - r);
  }
  BoolGrid::Ptr enclosed = openvdb::tools::extractEnclosedRegion(*udf, 0.0f);
  BoolGrid::Ptr interior = enclosed->deepCopy();
  interior->tree().topologyDifference(shell->tree()); // the cavity
  size_t deeper = 0;
  const size_t cavity = static_cast<size_t>(interior->tree().activeVoxelCount());
  interior->tree().topologyUnion(innerShell(*shell, *enclosed, *udf, radius, deeper)->tree());
  for (auto it = udf->beginValueOn(); it; ++it)
  {
    it.setValue(*it + r);
  }
  BoolGrid::Ptr skin = below(*udf, SurfaceVoxel);
  if ((cavity + deeper) * 10 < static_cast<size_t>(skin->tree().activeVoxelCount()))
  {
    // No cavity and hardly a voxel more than a voxel deep: the shell's middle sheet of an open
    // surface. The holes were too wide to seal.
    report.surfaceOnly = true;
    return skin;
  }
  report.sealed = true;
  return interior;
}

/// The voxels of a grid coarser by `factor` (see CoarseSide) as voxels of the full grid.
BoolGrid::Ptr finer(const BoolGrid& coarse, int factor)
{
  BoolGrid::Ptr fine = BoolGrid::create(false);
  for (auto it = coarse.cbeginValueOn(); it; ++it)
  {
    const CoordBBox b = it.getBoundingBox();
    const Coord lo(b.min().x() * factor, b.min().y() * factor, b.min().z() * factor);
    const Coord hi(b.max().x() * factor, b.max().y() * factor, b.max().z() * factor);
    fine->tree().sparseFill(CoordBBox(lo, hi + Coord(factor - 1)), true, true);
  }
  return fine;
}

/// Whether a voxel of the full grid is inside a closing made on a grid coarser by `factor`:
/// coarse voxel c covers the voxels factor c .. factor c + factor - 1, its centre at factor c +
/// (factor - 1) / 2; inside where the coarse voxels about it weigh at least a half (trilinear
/// weights).
class CoarseSide
{
public:
  CoarseSide(const BoolGrid& coarse, int factor)
    : Inside(coarse.getConstAccessor())
    , Factor(factor)
  {
  }

  bool inside(const Coord& v)
  {
    const double half = 0.5 * (Factor - 1);
    const Vec3d x((v.x() - half) / Factor, (v.y() - half) / Factor, (v.z() - half) / Factor);
    const Coord c0(
      static_cast<int>(std::floor(x.x())), static_cast<int>(std::floor(x.y())), static_cast<int>(std::floor(x.z())));
    const Vec3d t = x - c0.asVec3d();
    double weight = 0.0;
    for (int corner = 0; corner < 8; ++corner)
    {
      const Coord d(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
      if (Inside.isValueOn(c0 + d))
      {
        weight += (d.x() ? t.x() : 1.0 - t.x()) * (d.y() ? t.y() : 1.0 - t.y()) * (d.z() ? t.z() : 1.0 - t.z());
      }
    }
    return weight >= 0.5;
  }

private:
  BoolGrid::ConstAccessor Inside;
  int Factor;
};

void setInside(BoolGrid::Accessor& mask, const Coord& v, bool inside)
{
  if (inside)
  {
    mask.setValueOn(v, true);
  }
  else
  {
    mask.setValueOff(v, false);
  }
}

/// The closing at full resolution from one made on a grid coarser by `factor` (see the file's
/// comment). The band's voxels: those further than 2 factor + 1 voxels from the surface take
/// the coarse closing's side; the others (but for the voxels the surface passes through) take
/// the side of the nearest of those, through face neighbours none nearer the surface than half
/// a voxel (a face step across the surface has an end that near it: the side does not cross
/// it); those none reaches are enclosed by the surface, inside. A voxel the surface passes
/// through takes the side of the voxels a step further from the triangle nearest it, but for
/// a sheet (outside on both sides), which keeps it.
BoolGrid::Ptr refine(const IndexMesh& m, const BoolGrid& coarse, int factor, const BoolGrid* inner)
{
  constexpr float Crossing = 0.5f;
  const float band = 2.0f * factor + 2.0f;
  const Int32Grid::Ptr nearest = Int32Grid::create(0);
  const openvdb::FloatGrid::Ptr udf = unsignedDistance(m.points, m.triangles, band, nearest.get());
  BoolGrid::Ptr inside = finer(coarse, factor);
  auto in = inside->getAccessor();
  BoolGrid::Ptr reached = BoolGrid::create(false);
  auto done = reached->getAccessor();
  CoarseSide side(coarse, factor);
  std::vector<Coord> front;
  std::optional<BoolGrid::ConstAccessor> closedNear;
  if (inner)
  {
    closedNear.emplace(inner->getConstAccessor());
  }
  for (auto it = udf->cbeginValueOn(); it; ++it)
  {
    const Coord v = it.getCoord();
    if (*it >= band - 1.0f)
    {
      setInside(in, v, side.inside(v));
      done.setValueOn(v);
      front.push_back(v);
    }
    else if (closedNear && *it > Crossing && closedNear->isValueOn(v))
    {
      in.setValueOn(v, true); // inside, but no side to spread: a sheet's voxels are in it too
      done.setValueOn(v);
    }
  }
  auto distance = udf->getConstAccessor();
  while (!front.empty())
  {
    std::vector<Coord> next;
    for (const Coord& c : front)
    {
      const bool label = in.isValueOn(c);
      for (const Coord& step : FaceSteps)
      {
        const Coord n = c + step;
        float d = 0.0f;
        if (!done.isValueOn(n) && distance.probeValue(n, d) && d > Crossing)
        {
          done.setValueOn(n);
          setInside(in, n, label);
          next.push_back(n);
        }
      }
    }
    front.swap(next);
  }
  for (auto it = udf->cbeginValueOn(); it; ++it)
  {
    if (*it > Crossing && !done.isValueOn(it.getCoord()))
    {
      in.setValueOn(it.getCoord(), true); // enclosed by the surface
    }
  }
  reached.reset();
  auto triangle = nearest->getConstAccessor();
  // The direction from the nearest point of the surface to a voxel (zero on the surface).
  const auto awayFromSurface = [&](const Coord& v)
  {
    const Vec3I& t = m.triangles[static_cast<size_t>(triangle.getValue(v))];
    Vec3d uvw;
    Vec3d away = v.asVec3d() -
      openvdb::math::closestPointOnTriangleToPoint(
        Vec3d(m.points[t[0]]), Vec3d(m.points[t[1]]), Vec3d(m.points[t[2]]), v.asVec3d(), uvw);
    return away.normalize(1e-6) ? away : Vec3d(0.0);
  };
  // The side of the first voxel a step or more along `direction` further than half a voxel
  // from the surface (none in 3 voxels: inside).
  const auto sideAlong = [&](const Coord& v, const Vec3d& direction)
  {
    for (double s = 1.0; s <= 3.0; s += 0.5)
    {
      const Coord q = Coord::round(v.asVec3d() + direction * s);
      float d = 0.0f;
      if (q != v && (!distance.probeValue(q, d) || d > Crossing))
      {
        return in.isValueOn(q);
      }
    }
    return true;
  };
  // A voxel the surface passes through is outside when the voxels beyond it on its side are
  // and those across the surface are inside; when both are outside, the surface is a sheet
  // here (a scan's hollow shell), whose voxels are kept.
  std::vector<std::pair<Coord, bool>> surfaceVoxels;
  for (auto it = udf->cbeginValueOn(); it; ++it)
  {
    if (*it >= SurfaceVoxel || (*it > Crossing && in.isValueOn(it.getCoord())))
    {
      continue;
    }
    const Coord v = it.getCoord();
    const Vec3d away = awayFromSurface(v);
    const bool onSurface = away == Vec3d(0.0);
    surfaceVoxels.emplace_back(v, onSurface || sideAlong(v, away) || !sideAlong(v, -away));
  }
  for (const auto& [v, isInside] : surfaceVoxels)
  {
    setInside(in, v, isInside);
  }
  return inside;
}
} // namespace

BoolGrid::Ptr closeMorphologically(const IndexMesh& mesh, int radius, int fullResolutionRadius, MeshReport& report)
{
  radius = std::max(radius, 1);
  fullResolutionRadius = std::max(fullResolutionRadius, 1);
  const int factor = (radius + fullResolutionRadius - 1) / fullResolutionRadius;
  if (factor <= 1)
  {
    return closeAtFullResolution(mesh.points, mesh.triangles, radius, report);
  }
  std::vector<Vec3s> coarsePoints;
  coarsePoints.reserve(mesh.points.size());
  const float half = 0.5f * static_cast<float>(factor - 1);
  for (const Vec3s& p : mesh.points)
  {
    coarsePoints.push_back((p - Vec3s(half)) / static_cast<float>(factor));
  }
  MeshReport coarseReport;
  const BoolGrid::Ptr coarse =
    closeAtFullResolution(coarsePoints, mesh.triangles, std::max(radius / factor, 1), coarseReport);
  coarsePoints = {};
  // The closing at the largest radius closed at full resolution: it keeps the parts too thin for
  // the coarser grid, and is all there is when the coarser grid seals nothing (the holes too
  // wide, or the mesh too thin for it): its skin then if it seals nothing either.
  BoolGrid::Ptr near = closeAtFullResolution(mesh.points, mesh.triangles, fullResolutionRadius, report);
  if (coarseReport.surfaceOnly)
  {
    return near;
  }
  if (!report.sealed)
  {
    near.reset();
  }
  report.sealed = true;
  report.surfaceOnly = false;
  BoolGrid::Ptr inside = refine(mesh, *coarse, factor, near.get());
  if (near)
  {
    inside->tree().topologyUnion(near->tree());
  }
  return inside;
}

} // namespace svx::vdb
