// Meshes into labels through OpenVDB, against closed forms: a closed sphere's voxels count its
// polyhedron's volume (divergence theorem) within 1 %, and every voxel centre further than a
// voxel from the surface is labelled as a point-in-sphere test says; a hole narrower than twice
// the closing radius is sealed (the same volume), a wider one leaves the surface alone; where
// spheres overlap the later wins; slabs of any thickness give the same labels; bad meshes are
// clear errors.
#include "TestMeshes.h"
#include "svx/vdb/MeshVoxelizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

namespace
{
using svx::test::sphere;
using svx::vdb::TriangleMesh;

/// The volume a closed mesh encloses (divergence theorem), whatever its orientation.
double enclosedVolume(const TriangleMesh& m)
{
  double v = 0.0;
  for (const glm::ivec3& t : m.triangles)
  {
    v += glm::dot(glm::dvec3(m.points[t.x]), glm::cross(glm::dvec3(m.points[t.y]), glm::dvec3(m.points[t.z])));
  }
  return std::abs(v) / 6.0;
}

/// A 64^3 grid of half-unit voxels from (-4, -4, -4).
svx::vdb::VoxelGrid halfUnitGrid()
{
  svx::vdb::VoxelGrid g;
  g.origin = glm::dvec3(-4.0);
  g.voxelSize = 0.5;
  g.dims = svx::Dims(64);
  return g;
}

std::vector<uint16_t> labels(const svx::vdb::MeshVoxelizer& v)
{
  const svx::Dims d = v.grid().dims;
  std::vector<uint16_t> out(static_cast<size_t>(d.x) * d.y * d.z);
  v.labelSlab(0, d.z, out.data());
  return out;
}

size_t count(const std::vector<uint16_t>& l, uint16_t label)
{
  return static_cast<size_t>(std::count(l.begin(), l.end(), label));
}

const glm::vec3 Centre(12.0f, 11.0f, 12.5f);
constexpr float Radius = 10.0f; // 20 voxels
} // namespace

TEST(MeshVoxelizer, AClosedSphereIsItsVolumeAndItsPoints)
{
  const TriangleMesh ball = sphere(Centre, Radius);
  const svx::vdb::MeshVoxelizer v({ ball }, halfUnitGrid());
  ASSERT_EQ(v.reports().size(), 1u);
  EXPECT_EQ(v.reports()[0].boundaryEdges, 0u);
  EXPECT_TRUE(v.reports()[0].closed);
  const std::vector<uint16_t> l = labels(v);
  const double voxelVolume = 0.125;
  const double volume = static_cast<double>(count(l, 1)) * voxelVolume;
  std::cout << "[ figures  ] closed: " << volume / enclosedVolume(ball) << " of its volume\n";
  EXPECT_NEAR(volume / enclosedVolume(ball), 1.0, 0.01);
  EXPECT_EQ(v.reports()[0].voxels, count(l, 1));
  // Voxel centres at random, away from the surface: inside as the distance to the centre says.
  std::mt19937 random(7);
  std::uniform_int_distribution<int> any(0, 63);
  int checked = 0;
  for (int k = 0; k < 20000; ++k)
  {
    const svx::Dims i(any(random), any(random), any(random));
    const glm::vec3 p = glm::vec3(-4.0f) + 0.5f * glm::vec3(i);
    const float d = glm::length(p - Centre) - Radius;
    if (std::abs(d) > 0.5f) // a voxel
    {
      EXPECT_EQ(l[svx::linearIndex(svx::Dims(64), i.x, i.y, i.z)], d < 0.0f ? 1 : 0) << i.x << " " << i.y << " " << i.z;
      ++checked;
    }
  }
  EXPECT_GT(checked, 15000);
}

TEST(MeshVoxelizer, HolesNarrowerThanTheClosingAreSealedWiderOnesLeaveTheSurface)
{
  const TriangleMesh closed = sphere(Centre, Radius);
  // A hole of radius 0.1 R = 2 voxels (4 wide): sealed by a closing radius of 4 voxels.
  const TriangleMesh small = sphere(Centre, Radius, 0.995f);
  // Of radius 0.6 R = 12 voxels: too wide.
  const TriangleMesh wide = sphere(Centre, Radius, 0.8f);
  svx::vdb::VoxelizeOptions options;
  options.closingRadius = 4;
  const svx::vdb::MeshVoxelizer v({ small, wide }, halfUnitGrid(), options);
  const std::vector<uint16_t> l = labels(v);
  EXPECT_EQ(count(l, 2), v.reports()[1].voxels); // the later, over the first where they meet
  const svx::vdb::MeshReport& sealed = v.reports()[0];
  const svx::vdb::MeshReport& open = v.reports()[1];
  EXPECT_GT(sealed.boundaryEdges, 0u);
  EXPECT_FALSE(sealed.closed);
  EXPECT_TRUE(sealed.sealed);
  const double ratio = static_cast<double>(sealed.voxels) * 0.125 / enclosedVolume(closed);
  std::cout << "[ figures  ] sealed: " << ratio << " of the closed sphere's volume; open: " << open.voxels
            << " voxels of skin\n";
  // Within a quarter voxel of the surface, on average.
  const double layer = 0.25 * 4.0 * 3.14159265 * (2.0 * Radius) * (2.0 * Radius) * 0.125 / enclosedVolume(closed);
  EXPECT_NEAR(ratio, 1.0, layer);
  EXPECT_TRUE(open.surfaceOnly);
  EXPECT_FALSE(open.sealed);
  // A skin about a voxel thick: the sphere's area in voxels, give or take.
  const double area = 4.0 * 3.14159265 * (2.0 * Radius) * (2.0 * Radius);
  EXPECT_GT(static_cast<double>(open.voxels), 0.5 * area * 0.8);
  EXPECT_LT(static_cast<double>(open.voxels), 3.0 * area);
  // The same on a grid coarser by 2.
  options.fullResolutionClosing = 2;
  const svx::vdb::MeshVoxelizer coarse({ small, wide }, halfUnitGrid(), options);
  EXPECT_TRUE(coarse.reports()[0].sealed);
  EXPECT_NEAR(static_cast<double>(coarse.reports()[0].voxels) * 0.125 / enclosedVolume(closed), 1.0, layer);
  EXPECT_TRUE(coarse.reports()[1].surfaceOnly);
  EXPECT_EQ(coarse.reports()[1].voxels, open.voxels);
}

/// An axis-aligned box from lo to hi, its faces split in two triangles; `open` leaves out the
/// top face (a hole as wide as the box).
TriangleMesh box(const glm::vec3& lo, const glm::vec3& hi, bool open = false)
{
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
  {
    m.points.emplace_back(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
  }
  const int faces[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 },
    { 1, 3, 7, 5 } };
  for (int f = 0; f < 6; ++f)
  {
    if (open && f == 1)
    {
      continue;
    }
    m.triangles.emplace_back(faces[f][0], faces[f][1], faces[f][2]);
    m.triangles.emplace_back(faces[f][0], faces[f][2], faces[f][3]);
  }
  return m;
}

TEST(MeshVoxelizer, ThinPartsOfAMeshWithHolesKeepTheirThickness)
{
  // A plate 3 voxels thick (1.5 units), thinner than the closing's diameter; one triangle of a
  // side face is left out (a hole), so it goes through the closing.
  TriangleMesh plate = box(glm::vec3(2.1f, 2.1f, 10.1f), glm::vec3(22.1f, 22.1f, 11.6f));
  plate.triangles.pop_back();
  svx::vdb::VoxelizeOptions options;
  options.closingRadius = 4;
  const svx::vdb::MeshVoxelizer v({ plate }, halfUnitGrid(), options);
  const svx::vdb::MeshReport& r = v.reports()[0];
  EXPECT_EQ(count(labels(v), 1), r.voxels);
  EXPECT_TRUE(r.sealed);
  const double expected = 20.0 * 20.0 * 1.5;
  std::cout << "[ figures  ] thin plate with a hole: " << r.voxels * 0.125 / expected << " of its volume\n";
  EXPECT_NEAR(r.voxels * 0.125 / expected, 1.0, 0.05);
  // Closed on a grid coarser by 2, where the plate is a voxel and a half thick.
  options.fullResolutionClosing = 2;
  const svx::vdb::MeshVoxelizer coarse({ plate }, halfUnitGrid(), options);
  const svx::vdb::MeshReport& c = coarse.reports()[0];
  EXPECT_TRUE(c.sealed);
  std::cout << "[ figures  ] closed on a grid 2 coarser: " << c.voxels * 0.125 / expected << " of its volume\n";
  EXPECT_NEAR(c.voxels * 0.125 / expected, 1.0, 0.05);
}

TEST(MeshVoxelizer, TheLaterMeshWinsAndSlabsAgree)
{
  const TriangleMesh a = sphere(Centre, Radius);
  const TriangleMesh b = sphere(Centre + glm::vec3(8.0f, 0.0f, 0.0f), 6.0f);
  const svx::vdb::MeshVoxelizer v({ a, b }, halfUnitGrid());
  const std::vector<uint16_t> whole = labels(v);
  // The overlap goes to b: its voxels are all labelled 2.
  EXPECT_EQ(count(whole, 2), v.reports()[1].voxels);
  EXPECT_LT(count(whole, 1), v.reports()[0].voxels);
  std::vector<uint16_t> slabs(whole.size());
  for (int z = 0; z < 64; z += 3)
  {
    const int z1 = std::min(z + 3, 64);
    v.labelSlab(z, z1, slabs.data() + static_cast<size_t>(z) * 64 * 64);
  }
  EXPECT_EQ(whole, slabs);
  EXPECT_GT(v.memoryBytes(), 0u);
}

TEST(MeshVoxelizer, BadMeshesAreClearErrors)
{
  TriangleMesh empty;
  empty.points.push_back(glm::vec3(0.0f));
  EXPECT_THROW(svx::vdb::MeshVoxelizer({ empty }, halfUnitGrid()), std::invalid_argument);
  TriangleMesh outOfRange = sphere(Centre, Radius);
  outOfRange.triangles.emplace_back(0, 1, static_cast<int>(outOfRange.points.size()));
  EXPECT_THROW(svx::vdb::MeshVoxelizer({ outOfRange }, halfUnitGrid()), std::invalid_argument);
  svx::vdb::VoxelGrid none = halfUnitGrid();
  none.dims = svx::Dims(0, 4, 4);
  EXPECT_THROW(svx::vdb::MeshVoxelizer({ sphere(Centre, Radius) }, none), std::invalid_argument);
  svx::vdb::VoxelizeOptions labels;
  labels.labels = { 3, 3 }; // two labels for one mesh
  EXPECT_THROW(svx::vdb::MeshVoxelizer({ sphere(Centre, Radius) }, halfUnitGrid(), labels), std::invalid_argument);
  labels.labels = { 0 }; // the label of the outside
  EXPECT_THROW(svx::vdb::MeshVoxelizer({ sphere(Centre, Radius) }, halfUnitGrid(), labels), std::invalid_argument);
  const svx::vdb::MeshVoxelizer v({ sphere(Centre, Radius) }, halfUnitGrid());
  std::vector<uint16_t> out(64 * 64);
  EXPECT_THROW(v.labelSlab(63, 65, out.data()), std::out_of_range);
}

TEST(MeshVoxelizer, ALargeClosingOnACoarserGridKeepsTheSurfaceAndSealsTheSame)
{
  // A sphere of 60 voxels with a hole of 6 (12 wide) sealed by a closing radius of 16, on a grid
  // coarser by 4: against the sphere itself, and by the hole against the closing at full
  // resolution.
  svx::vdb::VoxelGrid grid;
  grid.dims = svx::Dims(140);
  const glm::vec3 centre(70.3f, 69.6f, 70.1f);
  const float radius = 60.0f;
  TriangleMesh holed = sphere(centre, radius, 0.995f);
  // Beside it, a square sheet of the same mesh (a scan's hollow shell, seen edge on): its voxels
  // stay, a layer rays cannot pass.
  const int first = static_cast<int>(holed.points.size());
  for (const glm::vec2 corner :
    { glm::vec2(131.5f, 40.0f), glm::vec2(139.0f, 40.0f), glm::vec2(139.0f, 100.0f), glm::vec2(131.5f, 100.0f) })
  {
    holed.points.emplace_back(corner.x, corner.y, 70.37f);
  }
  holed.triangles.emplace_back(first, first + 1, first + 2);
  holed.triangles.emplace_back(first, first + 2, first + 3);
  svx::vdb::VoxelizeOptions full;
  full.closingRadius = 16;
  full.fullResolutionClosing = 16;
  svx::vdb::VoxelizeOptions coarse = full;
  coarse.fullResolutionClosing = 4;
  const svx::vdb::MeshVoxelizer exact({ holed }, grid, full);
  const svx::vdb::MeshVoxelizer twoLevels({ holed }, grid, coarse);
  ASSERT_TRUE(exact.reports()[0].sealed);
  ASSERT_TRUE(twoLevels.reports()[0].sealed);
  const std::vector<uint16_t> a = labels(exact), b = labels(twoLevels);
  size_t lidDiffers = 0, wrong = 0, checked = 0, skinWrong[2] = { 0, 0 }, sheet = 0, sheetFull = 0;
  for (int z = 0; z < 140; ++z)
    for (int y = 0; y < 140; ++y)
      for (int x = 0; x < 140; ++x)
      {
        const size_t i = svx::linearIndex(grid.dims, x, y, z);
        const glm::vec3 p(x, y, z);
        if (x > 130)
        {
          sheet += b[i] == 1 ? 1 : 0;
          sheetFull += a[i] == 1 ? 1 : 0;
          continue; // the sheet
        }
        if (p.z - centre.z > 0.9f * radius)
        {
          lidDiffers += a[i] != b[i] ? 1 : 0;
          continue;
        }
        const float d = glm::length(p - centre) - radius;
        const uint16_t truth = d < 0.0f ? 1 : 0;
        if (std::abs(d) > 0.5f)
        {
          ++checked;
          wrong += b[i] != truth ? 1 : 0;
        }
        else
        {
          skinWrong[0] += a[i] != truth ? 1 : 0;
          skinWrong[1] += b[i] != truth ? 1 : 0;
        }
      }
  const double area = 4.0 * 3.14159265 * radius * radius;
  const double volume = enclosedVolume(sphere(centre, radius));
  std::cout << "[ figures  ] closing 16, at full resolution / on a grid 4 coarser: "
            << exact.reports()[0].voxels / volume << " / " << twoLevels.reports()[0].voxels / volume
            << " of the sphere's volume; " << skinWrong[0] << " / " << skinWrong[1]
            << " voxels within half a voxel of it on the wrong side; " << wrong << " of " << checked
            << " further (coarser grid); by the hole, " << lidDiffers << " voxels differ\n";
  EXPECT_EQ(wrong, 0u);
  EXPECT_LT(static_cast<double>(skinWrong[1]), 0.02 * area);
  EXPECT_NEAR(static_cast<double>(count(b, 1) - sheet) / volume, 1.0, 0.002);
  EXPECT_LT(static_cast<double>(lidDiffers), 0.01 * area);
  size_t open = 0;
  for (int y = 42; y <= 98; ++y)
    for (int x = 133; x <= 137; ++x)
    {
      bool covered = false;
      for (int z = 69; z <= 71; ++z)
      {
        covered = covered || b[svx::linearIndex(grid.dims, x, y, z)] == 1;
      }
      open += covered ? 0 : 1;
    }
  EXPECT_EQ(open, 0u) << "columns through the sheet with no voxel of it";
}
