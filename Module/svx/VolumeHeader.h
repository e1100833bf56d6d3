/**
 * @file VolumeHeader.h
 * @brief The headers of MetaImage (.mha/.mhd) and NRRD (.nrrd/.nhdr) volumes, parsed and checked
 * before any reader trusts them: dimensions positive and within what VTK can index, a scalar
 * type the core takes, and (for raw data) a data file that holds every voxel the header
 * promises. A header that lies is an error naming the file, never a short read or an
 * allocation of what the file does not hold.
 */
#pragma once

#include "ScalarType.h"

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
  bool bigEndian = false;
  std::array<double, 3> spacing{ 1, 1, 1 };
  std::array<double, 3> origin{ 0, 0, 0 };
  /// MetaImage only: false for what a plain raw reader cannot take (a list of slice files, a
  /// rotated grid); such files go to a full reader after the checks.
  bool streamable = true;

  /// Bytes of the voxels, raw.
  uint64_t dataBytes() const;
};

/// Parses header text (the start of the file, voxels may follow). `path` names the file in
/// messages and locates a separate data file. Throws VolumeHeaderError.
VolumeHeader parseMetaImageHeader(const std::string& text, const std::string& path);
VolumeHeader parseNrrdHeader(const std::string& text, const std::string& path);

/// Reads the header of a .mha/.mhd/.nrrd/.nhdr file (chosen by `nrrd`) and checks it against
/// its data file: present, a regular file, and as large as the voxels need when raw.
VolumeHeader readVolumeHeader(const std::string& path, bool nrrd);

} // namespace svx
