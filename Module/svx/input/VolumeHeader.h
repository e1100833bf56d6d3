/**
 * @file VolumeHeader.h
 * @brief The headers of MetaImage (.mha/.mhd), NRRD (.nrrd/.nhdr) and legacy VTK structured
 * points (.vtk) volumes, parsed and checked
 * before any reader trusts them: dimensions positive and within what VTK can index, a scalar
 * type the core takes, and (for raw data) a data file that holds every voxel the header
 * promises. A header that lies is an error naming the file, never a short read or an
 * allocation of what the file does not hold.
 */
#pragma once

#include "../ScalarType.h"

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace svx
{

/// A header that is malformed, or that the data it points to contradicts.
class VolumeHeaderError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

struct VolumeHeader
{
  std::array<int64_t, 3> dims{ 0, 0, 0 };
  ScalarType type = ScalarType::UInt8;
  int components = 1;
  /// Where the voxels are: the header's own file when they follow it, else the data file
  /// named by the header, relative to the header's folder.
  std::string dataFile;
  /// Bytes before the first voxel in dataFile; -1: the voxels are the last bytes of the file.
  int64_t dataOffset = 0;
  /// False when the voxels are compressed or in text (only a full reader can check them).
  bool raw = true;
  /// The voxels are numbers in text: each takes two bytes at least (a digit, a separator).
  bool text = false;
  bool bigEndian = false;
  std::array<double, 3> spacing{ 1, 1, 1 };
  std::array<double, 3> origin{ 0, 0, 0 };
  /// MetaImage only: false for what a plain raw reader cannot take (a list of slice files, a
  /// rotated grid); such files go to a full reader after the checks.
  bool streamable = true;

  /// Bytes of the voxels, raw.
  uint64_t dataBytes() const;
  /// The fewest bytes the data file must hold after dataOffset: every raw voxel, or for text
  /// one digit and one separator a value; 0 when compressed.
  uint64_t minimumDataBytes() const;
};

/// Parses header text (the start of the file, voxels may follow). `path` names the file in
/// messages and locates a separate data file. Throws VolumeHeaderError.
VolumeHeader parseMetaImageHeader(const std::string& text, const std::string& path);
VolumeHeader parseNrrdHeader(const std::string& text, const std::string& path);
/// Legacy VTK: DATASET STRUCTURED_POINTS with DIMENSIONS and POINT_DATA that agree, and SCALARS
/// of a supported type; the voxels follow the LOOKUP_TABLE line.
VolumeHeader parseLegacyVtkHeader(const std::string& text, const std::string& path);

enum class VolumeFormat
{
  MetaImage,
  Nrrd,
  LegacyVtk
};

/// Reads the header of a volume file and checks it against its data file: present, a regular
/// file, and at least as large as minimumDataBytes says.
VolumeHeader readVolumeHeader(const std::string& path, VolumeFormat format);

} // namespace svx
