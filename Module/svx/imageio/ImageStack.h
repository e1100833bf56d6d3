/**
 * @file ImageStack.h
 * @brief Volumes as stacks of 2-D images (TIFF or PNG slices, one per z), through
 * OpenImageIO (issue 12): read any run of slices at a time, or write a volume slice by slice.
 *
 * A stack is named by a folder (its .tif, .tiff and .png files, in the natural order of their
 * names: slice_2 before slice_10), by a printf pattern ("scan/slice_%04d.tif": the files that
 * match, by number, which must follow one another), or by one TIFF file whose pages are the
 * slices (a multi-page TIFF, as microscopes and vtkTIFFWriter write them). Every slice must have the first's size,
 * one channel and its pixel type (8, 16 or 32-bit integers, half, float or double). Rows are
 * stored top first, as images are; y = 0 of the volume is the bottom row, as VTK's own image
 * readers have it, so that a slice read here is the slice vtkTIFFReader gives.
 */
#pragma once

#include "../ScalarType.h"
#include "../Volume.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace svx::imageio
{

/// A stack that cannot be read or written as asked; the message names the file and why.
class ImageStackError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// True when `source` names a stack: a folder, a pattern with %d, or a .tif, .tiff or .png file.
bool isImageStack(const std::string& source);

/// The files of a stack, in z order (one for a multi-page TIFF). Throws ImageStackError when there are none, when a
/// folder mixes extensions, or when a pattern's numbers leave a gap.
std::vector<std::string> imageStackFiles(const std::string& source);

class ImageStackReader
{
public:
  /// Reads every slice's header. Throws ImageStackError naming the first slice that cannot be
  /// read or differs from the first (size, channels, pixel type), or a file of a folder or
  /// pattern that has several pages.
  explicit ImageStackReader(const std::string& source);

  Dims dims() const { return Size; }
  /// Half slices read as Float32.
  ScalarType scalarType() const { return Type; }
  /// Where slice z is: a file and its page.
  const std::string& fileOf(int z) const { return Slices[size_t(z)].file; }

  /// Slices [z0, z1), rows [y0, y1) and columns [x0, x1) (volume coordinates), x fastest,
  /// into out. Safe to call from several threads.
  void readBox(const glm::ivec3& lo, const glm::ivec3& hi, void* out) const;

private:
  struct Slice
  {
    std::string file;
    int page = 0;
  };
  std::vector<Slice> Slices;
  Dims Size{ 0 };
  ScalarType Type = ScalarType::UInt8;
};

/// Writes values (x fastest, dims.x * dims.y * dims.z of `type`) as slices named by a printf
/// pattern (numbered from 0) whose extension chooses the format: .tif/.tiff (any type but
/// int8) or .png (uint8 or uint16). Each slice goes through a temporary file renamed at the
/// end. Throws ImageStackError.
void writeImageStack(const std::string& pattern, const Dims& dims, ScalarType type, const void* values);

} // namespace svx::imageio
