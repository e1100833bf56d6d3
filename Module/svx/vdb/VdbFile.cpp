#include "VdbFile.h"

#include "GridFile.h"

#include "../InputFile.h"

#include <openvdb/io/File.h>
#include <openvdb/tools/Dense.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <system_error>
#include <variant>

namespace svx::vdb
{

namespace
{
using openvdb::Coord;
using openvdb::CoordBBox;

/// Where svx keeps a grid's box, so that borders of background survive a round trip.
constexpr const char* BoxMinKey = "svx_box_min";
constexpr const char* BoxMaxKey = "svx_box_max";

bool isScalar(const std::string& valueType)
{
  return valueType == "float" || valueType == "double" || valueType == "int32";
}

bool isFloat(const std::string& valueType)
{
  return valueType == "float" || valueType == "double";
}

std::unique_ptr<openvdb::io::File> openFile(const std::string& path)
{
  initializeOpenVdb();
  if (const std::string problem = inputFileProblem(path); !problem.empty())
  {
    throw VdbError("cannot read " + path + ": " + problem);
  }
  auto file = std::make_unique<openvdb::io::File>(path);
  try
  {
    file->open(false); // no delayed loading: a damaged file fails here, not at a later read
  }
  catch (const openvdb::Exception& e)
  {
    throw VdbError("cannot read " + path + ": not an OpenVDB file (" + e.what() + ")");
  }
  return file;
}

std::string gridList(const std::vector<VdbGridInfo>& grids)
{
  if (grids.empty())
  {
    return "the file has no grids";
  }
  std::string list = "its grids: ";
  for (size_t i = 0; i < grids.size(); ++i)
  {
    list += (i ? ", " : "") + ("'" + grids[i].name + "' (" + grids[i].valueType + ")");
  }
  return list;
}

CoordBBox boxOf(const openvdb::GridBase& grid)
{
  const auto lo = grid.getMetadata<openvdb::Vec3IMetadata>(BoxMinKey);
  const auto hi = grid.getMetadata<openvdb::Vec3IMetadata>(BoxMaxKey);
  if (lo && hi)
  {
    const CoordBBox box(Coord(lo->value()), Coord(hi->value()));
    if (!box.empty())
    {
      return box;
    }
  }
  return grid.evalActiveVoxelBoundingBox();
}

template<class DenseValue, class GridT>
void copyBox(const GridT& grid, const CoordBBox& box, void* out)
{
  openvdb::tools::Dense<DenseValue, openvdb::tools::LayoutXYZ> dense(box, static_cast<DenseValue*>(out));
  openvdb::tools::copyToDense(grid, dense);
}
} // namespace

void initializeOpenVdb()
{
  static std::once_flag initialised;
  std::call_once(initialised, [] { openvdb::initialize(); });
}

void recordBox(openvdb::GridBase& grid, const Dims& dims)
{
  grid.insertMeta(BoxMinKey, openvdb::Vec3IMetadata(openvdb::Vec3i(0, 0, 0)));
  grid.insertMeta(BoxMaxKey, openvdb::Vec3IMetadata(openvdb::Vec3i(dims.x - 1, dims.y - 1, dims.z - 1)));
}

void writeGridsAtomically(const std::string& path, const openvdb::GridCPtrVec& grids)
{
  initializeOpenVdb();
  static std::atomic<unsigned> serial{ 0 };
  const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
  const std::string partial = path + ".partial-" + std::to_string(stamp) + "-" + std::to_string(serial++);
  try
  {
    openvdb::io::File file(partial);
    file.setCompression(openvdb::io::COMPRESS_ZIP | openvdb::io::COMPRESS_ACTIVE_MASK);
    file.write(grids);
    file.close();
  }
  catch (const openvdb::Exception& e)
  {
    std::error_code ec;
    std::filesystem::remove(partial, ec);
    throw VdbError("cannot write " + path + ": " + e.what());
  }
  std::error_code ec;
  std::filesystem::rename(partial, path, ec);
  if (ec)
  {
    std::filesystem::remove(partial, ec);
    throw VdbError("cannot write " + path + ": " + ec.message());
  }
}

std::vector<VdbGridInfo> listVdbGrids(const std::string& path)
{
  const auto file = openFile(path);
  const openvdb::GridPtrVecPtr metadata = file->readAllGridMetadata();
  std::vector<VdbGridInfo> grids;
  for (const openvdb::GridBase::Ptr& grid : *metadata)
  {
    VdbGridInfo info;
    info.name = grid->getName();
    info.valueType = grid->valueType();
    info.gridClass = openvdb::GridBase::gridClassToString(grid->getGridClass());
    info.scalar = isScalar(info.valueType);
    grids.push_back(info);
  }
  return grids;
}

struct VdbGridReader::Grid
{
  std::variant<openvdb::FloatGrid::Ptr, openvdb::DoubleGrid::Ptr, openvdb::Int32Grid::Ptr> grid;
  Coord corner;
};

VdbGridReader::VdbGridReader(const std::string& path, const std::string& gridName)
  : Loaded(std::make_unique<Grid>())
{
  const std::vector<VdbGridInfo> grids = listVdbGrids(path);
  const VdbGridInfo* chosen = nullptr;
  for (const VdbGridInfo& g : grids)
  {
    if (gridName.empty() ? isFloat(g.valueType) : g.name == gridName)
    {
      chosen = &g;
      break;
    }
  }
  if (!chosen)
  {
    throw VdbError("cannot read " + path + ": " +
      (gridName.empty() ? std::string("no float grid") : "no grid named '" + gridName + "'") + "; " + gridList(grids));
  }
  if (!chosen->scalar)
  {
    throw VdbError("cannot read " + path + ": grid '" + chosen->name + "' holds " + chosen->valueType +
      " values; svx reads float, double and int32 grids");
  }
  const auto file = openFile(path);
  openvdb::GridBase::Ptr grid;
  try
  {
    grid = file->readGrid(chosen->name);
  }
  catch (const openvdb::Exception& e)
  {
    throw VdbError("cannot read " + path + ": grid '" + chosen->name + "': " + e.what());
  }
  Name = chosen->name;
  Class = chosen->gridClass;

  const CoordBBox box = boxOf(*grid);
  if (box.empty())
  {
    throw VdbError("cannot read " + path + ": grid '" + Name + "' has no active voxels");
  }
  const openvdb::Coord extent = box.dim();
  Size = Dims(extent.x(), extent.y(), extent.z());
  Loaded->corner = box.min();

  const openvdb::math::Transform& transform = grid->transform();
  const auto affine = transform.baseMap()->getAffineMap();
  const openvdb::Mat4d m = affine->getMat4();
  if (!transform.isLinear() || !affine->isScaleTranslate() || !(m(0, 0) > 0.0 && m(1, 1) > 0.0 && m(2, 2) > 0.0))
  {
    throw VdbError("cannot read " + path + ": grid '" + Name +
      "' has a transform that is not a positive scale and a translation (rotated, sheared, mirrored or "
      "perspective), which image data cannot hold");
  }
  Spacing = glm::dvec3(m(0, 0), m(1, 1), m(2, 2));
  const openvdb::Vec3d corner = transform.indexToWorld(box.min());
  Origin = glm::dvec3(corner.x(), corner.y(), corner.z());

  if (auto f = openvdb::GridBase::grid<openvdb::FloatGrid>(grid))
  {
    Loaded->grid = f;
    Background = f->background();
    Type = ScalarType::Float32;
  }
  else if (auto d = openvdb::GridBase::grid<openvdb::DoubleGrid>(grid))
  {
    Loaded->grid = d;
    Background = d->background();
    Type = ScalarType::Float32;
  }
  else if (auto i = openvdb::GridBase::grid<openvdb::Int32Grid>(grid))
  {
    Loaded->grid = i;
    Background = i->background();
    Type = ScalarType::Int32;
  }
  else
  {
    throw VdbError("cannot read " + path + ": grid '" + Name + "' is of an unregistered type");
  }
}

VdbGridReader::~VdbGridReader() = default;

void VdbGridReader::readBox(const glm::ivec3& lo, const glm::ivec3& hi, void* out) const
{
  if (glm::any(glm::lessThan(lo, glm::ivec3(0))) || glm::any(glm::greaterThan(hi, Size)) ||
    glm::any(glm::greaterThanEqual(lo, hi)))
  {
    throw std::out_of_range("a box outside grid '" + Name + "'");
  }
  const Coord c = Loaded->corner;
  const CoordBBox box(c + Coord(lo.x, lo.y, lo.z), c + Coord(hi.x - 1, hi.y - 1, hi.z - 1));
  std::visit(
    [&](const auto& grid)
    {
      if (Type == ScalarType::Int32)
      {
        copyBox<int32_t>(*grid, box, out);
      }
      else
      {
        copyBox<float>(*grid, box, out);
      }
    },
    Loaded->grid);
}

struct VdbGridWriter::Grid
{
  std::variant<openvdb::FloatGrid::Ptr, openvdb::Int32Grid::Ptr> grid;
};

VdbGridWriter::VdbGridWriter(const VdbGridLayout& layout)
  : Layout(layout)
  , Built(std::make_unique<Grid>())
{
  if (glm::any(glm::lessThan(layout.dims, Dims(1))))
  {
    throw std::invalid_argument("a VDB grid needs at least one voxel");
  }
  if (!glm::all(glm::greaterThan(layout.spacing, glm::dvec3(0.0))))
  {
    throw std::invalid_argument("a VDB grid needs a positive spacing");
  }
  initializeOpenVdb();
  openvdb::GridBase::Ptr base;
  if (layout.type == ScalarType::Float32)
  {
    auto grid = openvdb::FloatGrid::create(static_cast<float>(layout.background));
    Built->grid = grid;
    base = grid;
  }
  else if (layout.type == ScalarType::Int32)
  {
    auto grid = openvdb::Int32Grid::create(static_cast<int32_t>(layout.background));
    Built->grid = grid;
    base = grid;
  }
  else
  {
    throw std::invalid_argument("VDB grids are written as float or int32 values");
  }
  base->setName(layout.name);
  openvdb::Mat4d m = openvdb::Mat4d::identity();
  m.setToScale(openvdb::Vec3d(layout.spacing.x, layout.spacing.y, layout.spacing.z));
  m.setTranslation(openvdb::Vec3d(layout.origin.x, layout.origin.y, layout.origin.z));
  base->setTransform(openvdb::math::Transform::createLinearTransform(m));
  if (layout.levelSet)
  {
    base->setGridClass(openvdb::GRID_LEVEL_SET);
  }
  else if (layout.type == ScalarType::Float32 && layout.background == 0.0)
  {
    base->setGridClass(openvdb::GRID_FOG_VOLUME);
  }
  recordBox(*base, layout.dims);
}

VdbGridWriter::~VdbGridWriter() = default;

void VdbGridWriter::addSlab(int z0, int z1, const void* values)
{
  if (z0 < 0 || z1 > Layout.dims.z || z0 >= z1)
  {
    throw std::out_of_range("slices outside the VDB grid's box");
  }
  const CoordBBox box(Coord(0, 0, z0), Coord(Layout.dims.x - 1, Layout.dims.y - 1, z1 - 1));
  std::visit(
    [&](const auto& grid)
    {
      using Value = typename std::decay_t<decltype(*grid)>::ValueType;
      // copyFromDense only reads the dense values; its wrapper type wants them mutable.
      openvdb::tools::Dense<Value, openvdb::tools::LayoutXYZ> dense(
        box, const_cast<Value*>(static_cast<const Value*>(values)));
      openvdb::tools::copyFromDense(dense, *grid, Value(0)); // tolerance 0: exact
    },
    Built->grid);
}

void VdbGridWriter::write(const std::string& path) const
{
  std::visit(
    [&](const auto& grid)
    {
      grid->tree().prune();
      writeGridsAtomically(path, { grid });
    },
    Built->grid);
}

} // namespace svx::vdb
