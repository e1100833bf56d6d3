// libFuzzer target: the MetaImage, NRRD and legacy VTK header parsers (svx/VolumeHeader.h) on any text. A
// VolumeHeaderError is their answer to a bad header; a crash, a sanitizer report, another
// exception or an accepted header that breaks the parsers' promises is a finding.
#include "svx/input/VolumeHeader.h"

#include <cstdlib>
#include <limits>
#include <string>

namespace
{
void require(bool condition)
{
  if (!condition)
  {
    std::abort(); // libFuzzer keeps the input as a crash
  }
}

/// What an accepted header promises: positive dimensions within VTK's int extents, a voxel
/// count whose bytes fit in 63 bits, a sane number of components and offset.
void checkPromises(const svx::VolumeHeader& h)
{
  unsigned __int128 bytes = static_cast<unsigned>(svx::scalarTypeBytes(h.type)) * static_cast<unsigned>(h.components);
  for (const int64_t d : h.dims)
  {
    require(d >= 1 && d <= std::numeric_limits<int32_t>::max());
    bytes *= static_cast<uint64_t>(d);
  }
  require(bytes <= static_cast<unsigned __int128>(std::numeric_limits<int64_t>::max()));
  require(h.dataBytes() == static_cast<uint64_t>(bytes));
  require(h.components >= 1 && h.components <= 256);
  require(h.dataOffset >= -1);
  // Raw: every byte; text: two a value but the last; compressed or elsewhere: nothing known.
  const uint64_t values = h.dataBytes() / static_cast<uint64_t>(svx::scalarTypeBytes(h.type));
  require(h.minimumDataBytes() == (h.raw ? h.dataBytes() : h.text ? 2 * values - 1 : 0));
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  if (size == 0)
  {
    return 0;
  }
  // The first byte picks the format; the rest is the start of the file.
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try
  {
    switch (data[0] % 3)
    {
      case 0:
        checkPromises(svx::parseMetaImageHeader(text, "fuzz/volume.mhd"));
        break;
      case 1:
        checkPromises(svx::parseNrrdHeader(text, "fuzz/volume.nrrd"));
        break;
      default:
        checkPromises(svx::parseLegacyVtkHeader(text, "fuzz/volume.vtk"));
        break;
    }
  }
  catch (const svx::VolumeHeaderError&)
  {
  }
  return 0;
}
