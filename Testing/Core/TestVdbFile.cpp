// VDB files as volumes: a grid written slab by slab (slabs that cut OpenVDB's 8³ leaves) and
// read back is the same box, spacing, origin and values, bit for bit, whole or in sub-boxes; a
// level set that OpenVDB itself makes reads with its sign where a sphere says; bad files and
// grids are clear errors, and a failed write leaves no file.
#include "svx/vdb/VdbFile.h"

#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/LevelSetSphere.h>

#include "SameVolumes.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

namespace
{
using svx::ScalarType;
using svx::vdb::VdbError;
using svx::vdb::VdbGridLayout;
using svx::vdb::VdbGridReader;
using svx::vdb::VdbGridWriter;

std::filesystem::path scratch(const std::string& name)
{
  const auto dir = std::filesystem::temp_directory_path() / ("svx_vdb_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

/// Zeros on a border and in a ball, random values elsewhere (some of them zero too).
template<class T>
std::vector<T> volume(const svx::Dims& d, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pick(-500, 500);
  std::vector<T> v(svx::voxelCount(d), T(0));
  for (int z = 2; z < d.z - 3; ++z)
    for (int y = 1; y < d.y - 2; ++y)
      for (int x = 3; x < d.x - 1; ++x)
      {
        const glm::vec3 p = glm::vec3(x, y, z) - glm::vec3(d) * 0.5f;
        if (glm::length(p) > 6.0f)
        {
          v[x + size_t(d.x) * (y + size_t(d.y) * z)] = std::is_integral_v<T> ? T(pick(rng)) : T(pick(rng) * 0.37f);
        }
      }
  return v;
}

template<class T>
void writeInSlabs(const VdbGridLayout& layout, const std::vector<T>& values, int slab, const std::string& path)
{
  VdbGridWriter writer(layout);
  const size_t slice = size_t(layout.dims.x) * layout.dims.y;
  for (int z = 0; z < layout.dims.z; z += slab)
  {
    writer.addSlab(z, std::min(z + slab, layout.dims.z), values.data() + slice * z);
  }
  writer.write(path);
}

template<class T>
void expectRoundTrip(ScalarType type, const std::string& name)
{
  VdbGridLayout layout;
  layout.name = name;
  layout.type = type;
  layout.dims = svx::Dims(37, 29, 21);
  layout.origin = glm::dvec3(-3.5, 10.0, 0.125);
  layout.spacing = glm::dvec3(0.5, 0.25, 2.0);
  const std::vector<T> values = volume<T>(layout.dims, 7);
  const std::string path = scratch(name + ".vdb").string();
  writeInSlabs(layout, values, 5, path);

  const VdbGridReader reader(path, name);
  EXPECT_EQ(reader.name(), name);
  EXPECT_EQ(reader.scalarType(), type);
  EXPECT_EQ(reader.dims(), layout.dims);
  EXPECT_EQ(reader.origin(), layout.origin);
  EXPECT_EQ(reader.spacing(), layout.spacing);
  std::vector<T> back(values.size());
  reader.readBox(glm::ivec3(0), layout.dims, back.data());
  EXPECT_EQ(back, values);

  const glm::ivec3 lo(4, 9, 3), hi(30, 11, 20);
  std::vector<T> part(svx::voxelCount(hi - lo));
  reader.readBox(lo, hi, part.data());
  EXPECT_EQ(svx::test::boxMismatches(values, layout.dims, lo, hi, part), 0u);
}

/// Writes grids with OpenVDB itself.
void writeGrids(const std::string& path, const openvdb::GridPtrVec& grids)
{
  openvdb::io::File file(path);
  file.write(grids);
  file.close();
}

std::string errorOf(const std::string& path, const std::string& grid = "")
{
  try
  {
    VdbGridReader reader(path, grid);
  }
  catch (const VdbError& e)
  {
    return e.what();
  }
  return "";
}
} // namespace

TEST(VdbFile, FloatGridRoundTripIsExact)
{
  expectRoundTrip<float>(ScalarType::Float32, "density");
}

TEST(VdbFile, Int32GridRoundTripIsExact)
{
  expectRoundTrip<int32_t>(ScalarType::Int32, "labels");
}

TEST(VdbFile, ALevelSetFromOpenVdbReadsWithItsSign)
{
  openvdb::initialize();
  const float radius = 20.0f, voxel = 0.5f;
  auto sphere = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(radius, openvdb::Vec3f(1, 2, 3), voxel);
  sphere->setName("surface");
  auto velocity = openvdb::Vec3SGrid::create();
  velocity->setName("v");
  const std::string path = scratch("sphere.vdb").string();
  writeGrids(path, { velocity, sphere });

  const auto grids = svx::vdb::listVdbGrids(path);
  ASSERT_EQ(grids.size(), 2u);
  for (const auto& g : grids)
  {
    EXPECT_EQ(g.gridClass, g.name == "surface" ? "level set" : "unknown");
    EXPECT_EQ(g.scalar, g.name == "surface");
  }

  const VdbGridReader reader(path); // the first float grid
  EXPECT_EQ(reader.name(), "surface");
  EXPECT_EQ(reader.gridClass(), "level set");
  EXPECT_EQ(reader.spacing(), glm::dvec3(voxel));
  const svx::Dims d = reader.dims();
  // The active band reaches about three voxels past the surface on each side.
  EXPECT_NEAR(d.x * voxel, 2 * radius + 6 * voxel, 2 * voxel);
  std::vector<float> phi(svx::voxelCount(d));
  reader.readBox(glm::ivec3(0), d, phi.data());
  size_t wrong = 0, inside = 0;
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x)
      {
        const glm::dvec3 p = reader.origin() + glm::dvec3(x, y, z) * reader.spacing();
        const double r = glm::length(p - glm::dvec3(1, 2, 3));
        const float v = phi[x + size_t(d.x) * (y + size_t(d.y) * z)];
        inside += v < 0;
        wrong += std::abs(r - radius) > voxel && (v < 0) != (r < radius);
      }
  EXPECT_EQ(wrong, 0u);
  const double ball = 4.0 / 3.0 * M_PI * std::pow(radius / voxel, 3);
  EXPECT_NEAR(inside / ball, 1.0, 0.01);
}

TEST(VdbFile, BadFilesAndGridsAreClearErrors)
{
  openvdb::initialize();
  EXPECT_NE(errorOf(scratch("missing.vdb").string()).find("no such file"), std::string::npos);
  const std::string text = scratch("text.vdb").string();
  std::ofstream(text) << "not a grid\n";
  EXPECT_NE(errorOf(text).find("not an OpenVDB file"), std::string::npos);

  auto labels = openvdb::Int32Grid::create(0);
  labels->setName("labels");
  labels->tree().setValue(openvdb::Coord(1, 2, 3), 4);
  auto vectors = openvdb::Vec3SGrid::create();
  vectors->setName("v");
  const std::string ints = scratch("ints.vdb").string();
  writeGrids(ints, { labels, vectors });
  const std::string none = errorOf(ints);
  EXPECT_NE(none.find("no float grid"), std::string::npos) << none;
  EXPECT_NE(none.find("'labels' (int32)"), std::string::npos) << none;
  EXPECT_NE(errorOf(ints, "density").find("no grid named 'density'"), std::string::npos);
  EXPECT_NE(errorOf(ints, "v").find("holds vec3s values"), std::string::npos);
  EXPECT_EQ(errorOf(ints, "labels"), "");

  auto empty = openvdb::FloatGrid::create(0.0f);
  const std::string blank = scratch("empty.vdb").string();
  writeGrids(blank, { empty });
  EXPECT_NE(errorOf(blank).find("no active voxels"), std::string::npos);

  auto turned = openvdb::FloatGrid::create(0.0f);
  turned->tree().setValue(openvdb::Coord(0), 1.0f);
  turned->transform().postRotate(0.3, openvdb::math::Z_AXIS);
  const std::string rotated = scratch("rotated.vdb").string();
  writeGrids(rotated, { turned });
  EXPECT_NE(errorOf(rotated).find("not a positive scale"), std::string::npos);
}

TEST(VdbFile, AFailedWriteLeavesNoFile)
{
  VdbGridLayout layout;
  layout.dims = svx::Dims(4);
  const std::vector<float> values(64, 1.0f);
  const auto folder = scratch("no_such_folder");
  std::filesystem::remove_all(folder);
  EXPECT_THROW(writeInSlabs(layout, values, 4, (folder / "out.vdb").string()), VdbError);
  EXPECT_FALSE(std::filesystem::exists(folder));
  // A write that succeeds leaves only its file.
  const auto path = scratch("kept.vdb");
  writeInSlabs(layout, values, 4, path.string());
  EXPECT_TRUE(std::filesystem::is_regular_file(path));
  for (const auto& entry : std::filesystem::directory_iterator(path.parent_path()))
  {
    EXPECT_EQ(entry.path().string().find(".partial-"), std::string::npos) << entry.path();
  }
  EXPECT_THROW(VdbGridWriter(VdbGridLayout{}), std::invalid_argument);
}
