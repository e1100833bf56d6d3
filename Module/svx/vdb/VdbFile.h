/**
 * @file VdbFile.h
 * @brief OpenVDB files as volumes (issue 12): one scalar grid of a .vdb read as a box of
 * voxels, any sub-box at a time, and a box of voxels written as a grid, a slab at a time.
 *
 * A grid's box is the one svx wrote (kept in the grid's metadata, so that a file written and
 * read back is the same volume, borders of background included), or else the bounding box of
 * its active voxels. Voxel i of the box has its centre at origin + i * spacing. Values outside
 * the active voxels are what OpenVDB holds there: the background, or a tile's value (a level
 * set's inside). Only axis-aligned transforms (a scale and a translation) fit image data.
 */
#pragma once

#include "../ScalarType.h"
#include "../Volume.h"

#include <glm/glm.hpp>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace svx::vdb
{

/// A file that cannot be read or written as asked; the message names the file and why.
class VdbError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// A grid as a file lists it.
struct VdbGridInfo
{
  std::string name;
  std::string valueType; ///< OpenVDB's name: "float", "double", "int32", "vec3s", ...
  std::string gridClass; ///< "fog volume", "level set", "staggered" or "unknown"
  bool scalar = false;   ///< float, double or int32: a grid svx reads
};

/// The grids of a .vdb file, in file order. Throws VdbError.
std::vector<VdbGridInfo> listVdbGrids(const std::string& path);

/// One scalar grid of a file, loaded (sparse: memory grows with its active voxels).
class VdbGridReader
{
public:
  /// An empty name takes the first float (or double) grid. Throws VdbError for an unreadable
  /// file, no such grid, a grid that is not scalar, no float grid, a grid with no active
  /// voxels, or a transform that is not a positive scale and a translation.
  explicit VdbGridReader(const std::string& path, const std::string& gridName = "");
  ~VdbGridReader();
  VdbGridReader(const VdbGridReader&) = delete;
  VdbGridReader& operator=(const VdbGridReader&) = delete;

  const std::string& name() const { return Name; }
  const std::string& gridClass() const { return Class; }
  /// Float32 for float and double grids, Int32 for int32 ones.
  ScalarType scalarType() const { return Type; }
  Dims dims() const { return Size; }
  glm::dvec3 origin() const { return Origin; }
  glm::dvec3 spacing() const { return Spacing; }
  double background() const { return Background; }

  /// The values of voxels [lo, hi) of the box, x fastest, into out: floats or int32s as
  /// scalarType() says. Safe to call from several threads.
  void readBox(const glm::ivec3& lo, const glm::ivec3& hi, void* out) const;

private:
  struct Grid;
  std::unique_ptr<Grid> Loaded;
  std::string Name;
  std::string Class;
  ScalarType Type = ScalarType::Float32;
  Dims Size{ 0 };
  glm::dvec3 Origin{ 0.0 };
  glm::dvec3 Spacing{ 1.0 };
  double Background = 0.0;
};

/// What a written grid is.
struct VdbGridLayout
{
  std::string name = "density";
  ScalarType type = ScalarType::Float32; ///< Float32 or Int32
  bool levelSet = false;                 ///< "level set" class, else "fog volume" (floats) or unknown
  Dims dims{ 0 };
  glm::dvec3 origin{ 0.0 };
  glm::dvec3 spacing{ 1.0 };
  double background = 0.0; ///< voxels of this value are left inactive
};

/// A grid built from dense slabs, then written to a file: memory grows with the voxels
/// that differ from the background, not with the box.
class VdbGridWriter
{
public:
  /// Throws std::invalid_argument for an empty box, a type other than Float32 or Int32, or a
  /// spacing that is not positive.
  explicit VdbGridWriter(const VdbGridLayout& layout);
  ~VdbGridWriter();
  VdbGridWriter(const VdbGridWriter&) = delete;
  VdbGridWriter& operator=(const VdbGridWriter&) = delete;

  /// The slices [z0, z1): dims.x * dims.y * (z1 - z0) floats or int32s, x fastest.
  void addSlab(int z0, int z1, const void* values);

  /// Writes the grid, zip-compressed, through a temporary file beside `path` renamed at the
  /// end: a failure leaves no file and never a partial one. Throws VdbError.
  void write(const std::string& path) const;

private:
  struct Grid;
  VdbGridLayout Layout;
  std::unique_ptr<Grid> Built;
};

} // namespace svx::vdb
