#include "VolumeHeader.h"

#include "../InputFile.h"

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

namespace svx
{

namespace fs = std::filesystem;

namespace
{
/// VTK indexes extents with int.
constexpr int64_t LargestDimension = std::numeric_limits<int32_t>::max();
/// A header is text at the start of its file; anything longer is not a header.
constexpr size_t LargestHeader = 1 << 20;

/// Throws; what a header said is quoted printable.
[[noreturn]] void fail(const std::string& path, const std::string& what)
{
  throw VolumeHeaderError(path + ": " + printable(what));
}

std::string trim(const std::string& s)
{
  const size_t b = s.find_first_not_of(" \t\r");
  const size_t e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

std::vector<std::string> words(const std::string& s)
{
  std::istringstream in(s);
  std::vector<std::string> out;
  std::string w;
  while (in >> w)
  {
    out.push_back(w);
  }
  return out;
}

/// A whole word as an integer, or fail naming the field.
int64_t integer(const std::string& path, const std::string& field, const std::string& word)
{
  errno = 0;
  char* end = nullptr;
  const long long value = std::strtoll(word.c_str(), &end, 10);
  if (word.empty() || end != word.c_str() + word.size() || errno == ERANGE)
  {
    fail(path, field + " '" + word + "' is not an integer");
  }
  return value;
}

/// Numbers separated by spaces, commas or parentheses ("1 2 3", "(1,2,3)").
std::vector<double> reals(const std::string& s)
{
  std::string spaced = s;
  for (char& c : spaced)
  {
    if (c == '(' || c == ')' || c == ',')
    {
      c = ' ';
    }
  }
  std::vector<double> out;
  for (const std::string& w : words(spaced))
  {
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (*end != '\0')
    {
      return {};
    }
    out.push_back(v);
  }
  return out;
}

std::array<double, 3> triple(const std::vector<double>& v, const std::array<double, 3>& otherwise)
{
  return v.size() == 3 ? std::array<double, 3>{ v[0], v[1], v[2] } : otherwise;
}

/// Dimensions from the words of a size field: positive, each within VTK's int extents, and
/// with a voxel count whose bytes fit in 63 bits.
std::array<int64_t, 3> dimensions(const std::string& path, const std::string& field,
  const std::vector<std::string>& sizes, int components, ScalarType type)
{
  std::array<int64_t, 3> dims{ 1, 1, 1 };
  uint64_t bytes = static_cast<uint64_t>(scalarTypeBytes(type)) * static_cast<uint64_t>(components);
  for (size_t a = 0; a < sizes.size(); ++a)
  {
    const int64_t n = integer(path, field, sizes[a]);
    if (n < 1)
    {
      fail(path, field + " '" + sizes[a] + "': every dimension must be at least 1");
    }
    if (n > LargestDimension)
    {
      fail(path, field + " '" + sizes[a] + "' exceeds the largest dimension VTK can index (" +
          std::to_string(LargestDimension) + ")");
    }
    if (bytes > static_cast<uint64_t>(std::numeric_limits<int64_t>::max()) / static_cast<uint64_t>(n))
    {
      fail(path, field + ": the voxels would take more than 2^63 bytes");
    }
    bytes *= static_cast<uint64_t>(n);
    dims[a] = n;
  }
  return dims;
}

std::string supportedTypes(const std::map<std::string, ScalarType>& names)
{
  std::string list;
  for (const auto& [name, type] : names)
  {
    list += (list.empty() ? "" : ", ") + name;
  }
  return list;
}

std::string folderOf(const std::string& path)
{
  return fs::path(path).parent_path().string();
}

std::string beside(const std::string& path, const std::string& name)
{
  const fs::path p(name);
  return p.is_absolute() ? name : (fs::path(folderOf(path)) / p).string();
}
} // namespace

uint64_t VolumeHeader::dataBytes() const
{
  return static_cast<uint64_t>(dims[0]) * static_cast<uint64_t>(dims[1]) * static_cast<uint64_t>(dims[2]) *
    static_cast<uint64_t>(components) * static_cast<uint64_t>(scalarTypeBytes(type));
}

uint64_t VolumeHeader::minimumDataBytes() const
{
  if (raw)
  {
    return dataBytes();
  }
  // Two bytes a value, less the last separator; dataBytes() / typeBytes values, which fits.
  return text ? 2 * (dataBytes() / static_cast<uint64_t>(scalarTypeBytes(type))) - 1 : 0;
}

VolumeHeader parseMetaImageHeader(const std::string& text, const std::string& path)
{
  std::map<std::string, std::string> fields;
  size_t at = 0;
  bool ended = false;
  while (at < text.size() && !ended)
  {
    const size_t newline = text.find('\n', at);
    const std::string line = text.substr(at, newline == std::string::npos ? std::string::npos : newline - at);
    at = newline == std::string::npos ? text.size() : newline + 1;
    if (trim(line).empty())
    {
      continue;
    }
    const size_t eq = line.find('=');
    if (eq == std::string::npos)
    {
      fail(path, "not a MetaImage header (line '" + trim(line).substr(0, 40) + "' is not 'Key = Value')");
    }
    const std::string key = trim(line.substr(0, eq));
    fields[key] = trim(line.substr(eq + 1));
    // The header ends with ElementDataFile; in a .mha the voxels follow that line.
    ended = key == "ElementDataFile";
  }
  if (!ended)
  {
    fail(path, "not a MetaImage header (no ElementDataFile line)");
  }
  const auto get = [&](const std::string& key)
  {
    const auto it = fields.find(key);
    return it == fields.end() ? std::string() : it->second;
  };
  const auto either = [&](const std::string& a, const std::string& b) { return get(a).empty() ? get(b) : get(a); };

  VolumeHeader h;
  const std::string ndims = get("NDims");
  if (ndims != "3" && ndims != "2")
  {
    fail(path, "NDims '" + ndims + "': only 3-D volumes (or a single 2-D slice) can be converted");
  }
  static const std::map<std::string, ScalarType> types = { { "MET_UCHAR", ScalarType::UInt8 },
    { "MET_CHAR", ScalarType::Int8 }, { "MET_USHORT", ScalarType::UInt16 }, { "MET_SHORT", ScalarType::Int16 },
    { "MET_UINT", ScalarType::UInt32 }, { "MET_INT", ScalarType::Int32 }, { "MET_FLOAT", ScalarType::Float32 },
    { "MET_DOUBLE", ScalarType::Float64 } };
  const std::string element = get("ElementType");
  const auto type = types.find(element);
  if (type == types.end())
  {
    fail(path, "ElementType '" + element + "' is not supported (supported: " + supportedTypes(types) + ")");
  }
  h.type = type->second;
  const std::string channels = get("ElementNumberOfChannels");
  if (!channels.empty())
  {
    const int64_t c = integer(path, "ElementNumberOfChannels", channels);
    if (c < 1 || c > 256)
    {
      fail(path, "ElementNumberOfChannels '" + channels + "' must be between 1 and 256");
    }
    h.components = static_cast<int>(c);
  }
  const std::vector<std::string> sizes = words(get("DimSize"));
  if (sizes.size() != static_cast<size_t>(ndims == "3" ? 3 : 2))
  {
    fail(path, "DimSize '" + get("DimSize") + "' does not give NDims = " + ndims + " dimensions");
  }
  h.dims = dimensions(path, "DimSize", sizes, h.components, h.type);
  h.raw = !(either("CompressedData", "BinaryDataCompressed") == "True" ||
    either("CompressedData", "BinaryDataCompressed") == "true");
  h.bigEndian = either("ElementByteOrderMSB", "BinaryDataByteOrderMSB") == "True" ||
    either("ElementByteOrderMSB", "BinaryDataByteOrderMSB") == "true";
  h.spacing = triple(reals(either("ElementSpacing", "ElementSize")), h.spacing);
  h.origin = triple(reals(get("Offset").empty() ? either("Origin", "Position") : get("Offset")), h.origin);
  const std::string transform = get("TransformMatrix");
  h.streamable = h.raw && h.components == 1 &&
    (transform.empty() || reals(transform) == std::vector<double>{ 1, 0, 0, 0, 1, 0, 0, 0, 1 });

  const std::string dataFile = get("ElementDataFile");
  if (dataFile == "LOCAL")
  {
    h.dataFile = path;
    h.dataOffset = static_cast<int64_t>(at);
  }
  else if (dataFile == "LIST" || dataFile.find('%') != std::string::npos || words(dataFile).size() != 1)
  {
    // Slices in several files: the full reader checks them.
    h.dataFile.clear();
    h.raw = false;
    h.streamable = false;
  }
  else
  {
    h.dataFile = beside(path, dataFile);
    const std::string headerSize = get("HeaderSize");
    h.dataOffset = headerSize.empty() ? 0 : integer(path, "HeaderSize", headerSize);
    if (h.dataOffset < -1)
    {
      fail(path, "HeaderSize '" + headerSize + "' must be -1 or more");
    }
  }
  return h;
}

VolumeHeader parseNrrdHeader(const std::string& text, const std::string& path)
{
  if (text.compare(0, 7, "NRRD000") != 0 || text.size() < 9 || text[7] < '1' || text[7] > '5')
  {
    fail(path, "not a NRRD file (it does not start with NRRD0001 to NRRD0005)");
  }
  std::map<std::string, std::string> fields;
  size_t at = text.find('\n');
  bool ended = false; // a blank line ends the header; the voxels may follow it
  while (at != std::string::npos && at < text.size())
  {
    ++at;
    const size_t newline = text.find('\n', at);
    const std::string line = text.substr(at, newline == std::string::npos ? std::string::npos : newline - at);
    at = newline == std::string::npos ? text.size() : newline;
    if (trim(line).empty())
    {
      ended = newline != std::string::npos;
      at = ended ? newline + 1 : text.size();
      break;
    }
    if (line[0] == '#')
    {
      continue;
    }
    if (line.find(":=") != std::string::npos)
    {
      continue; // key/value pairs: free text
    }
    const size_t colon = line.find(": ");
    if (colon == std::string::npos)
    {
      fail(path, "malformed NRRD header line '" + trim(line).substr(0, 40) + "'");
    }
    std::string key = line.substr(0, colon);
    for (char& c : key)
    {
      c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    fields[key == "datafile" ? "data file" : key] = trim(line.substr(colon + 2));
  }
  const auto get = [&](const std::string& key)
  {
    const auto it = fields.find(key);
    return it == fields.end() ? std::string() : it->second;
  };

  VolumeHeader h;
  static const std::map<std::string, ScalarType> types = { { "uchar", ScalarType::UInt8 },
    { "unsigned char", ScalarType::UInt8 }, { "uint8", ScalarType::UInt8 }, { "uint8_t", ScalarType::UInt8 },
    { "signed char", ScalarType::Int8 }, { "int8", ScalarType::Int8 }, { "int8_t", ScalarType::Int8 },
    { "short", ScalarType::Int16 }, { "short int", ScalarType::Int16 }, { "signed short", ScalarType::Int16 },
    { "signed short int", ScalarType::Int16 }, { "int16", ScalarType::Int16 }, { "int16_t", ScalarType::Int16 },
    { "ushort", ScalarType::UInt16 }, { "unsigned short", ScalarType::UInt16 },
    { "unsigned short int", ScalarType::UInt16 }, { "uint16", ScalarType::UInt16 },
    { "uint16_t", ScalarType::UInt16 }, { "int", ScalarType::Int32 }, { "signed int", ScalarType::Int32 },
    { "int32", ScalarType::Int32 }, { "int32_t", ScalarType::Int32 }, { "uint", ScalarType::UInt32 },
    { "unsigned int", ScalarType::UInt32 }, { "uint32", ScalarType::UInt32 }, { "uint32_t", ScalarType::UInt32 },
    { "float", ScalarType::Float32 }, { "double", ScalarType::Float64 } };
  const auto type = types.find(get("type"));
  if (type == types.end())
  {
    fail(path, "type '" + get("type") + "' is not supported (supported: " + supportedTypes(types) + ")");
  }
  h.type = type->second;
  const std::string dimension = get("dimension");
  std::vector<std::string> sizes = words(get("sizes"));
  if (dimension != "2" && dimension != "3" && dimension != "4")
  {
    fail(path, "dimension '" + dimension + "': only 3-D volumes (a 4-D one with components first, or a single "
                                           "2-D slice) can be converted");
  }
  if (sizes.size() != static_cast<size_t>(dimension[0] - '0'))
  {
    fail(path, "sizes '" + get("sizes") + "' does not give dimension = " + dimension + " sizes");
  }
  if (dimension == "4")
  {
    const int64_t c = integer(path, "sizes", sizes[0]);
    if (c < 1 || c > 256)
    {
      fail(path, "sizes: " + sizes[0] + " components, expected between 1 and 256");
    }
    h.components = static_cast<int>(c);
    sizes.erase(sizes.begin());
  }
  h.dims = dimensions(path, "sizes", sizes, h.components, h.type);
  const std::string encoding = get("encoding");
  if (encoding.empty())
  {
    fail(path, "the header has no encoding field");
  }
  h.raw = encoding == "raw";
  h.text = encoding == "ascii" || encoding == "text" || encoding == "txt";
  h.bigEndian = get("endian") == "big";
  const std::vector<double> spacings = reals(get("spacings"));
  h.spacing = triple(spacings, h.spacing);
  h.origin = triple(reals(get("space origin")), h.origin);

  const std::string dataFile = get("data file");
  int64_t byteSkip = 0;
  if (!get("byte skip").empty())
  {
    byteSkip = integer(path, "byte skip", get("byte skip"));
    if (byteSkip < -1)
    {
      fail(path, "byte skip '" + get("byte skip") + "' must be -1 or more");
    }
  }
  if (dataFile.empty())
  {
    if (!ended)
    {
      fail(path, "the header neither ends with a blank line before its voxels nor names a data file");
    }
    h.dataFile = path;
    h.dataOffset = byteSkip == -1 ? -1 : static_cast<int64_t>(at) + byteSkip;
  }
  else if (dataFile.rfind("LIST", 0) == 0 || words(dataFile).size() != 1)
  {
    h.dataFile.clear();
    h.raw = false;
  }
  else
  {
    h.dataFile = beside(path, dataFile);
    h.dataOffset = byteSkip;
  }
  // Lines to skip make the offset unknown here: the size check then counts bytes only.
  if (!get("line skip").empty() && get("line skip") != "0" && h.dataOffset > 0)
  {
    h.dataOffset = 0;
  }
  h.streamable = false;
  return h;
}

namespace
{
/// A legacy header's point data, whose values start at `offset`: checked against DIMENSIONS.
VolumeHeader pointData(VolumeHeader h, const std::string& path, bool haveDims, int64_t points, size_t offset,
  bool binary)
{
  if (!haveDims || points < 0)
  {
    fail(path, "DIMENSIONS and POINT_DATA must come before the scalars");
  }
  if (static_cast<uint64_t>(points) !=
    static_cast<uint64_t>(h.dims[0]) * static_cast<uint64_t>(h.dims[1]) * static_cast<uint64_t>(h.dims[2]))
  {
    fail(path, "POINT_DATA " + std::to_string(points) + " is not the number of points of DIMENSIONS " +
        std::to_string(h.dims[0]) + " " + std::to_string(h.dims[1]) + " " + std::to_string(h.dims[2]));
  }
  (void)dimensions(path, "DIMENSIONS",
    { std::to_string(h.dims[0]), std::to_string(h.dims[1]), std::to_string(h.dims[2]) }, h.components, h.type);
  h.dataFile = path;
  h.dataOffset = static_cast<int64_t>(offset);
  h.raw = binary;
  h.text = !binary;
  h.bigEndian = true; // legacy binary files are big-endian
  return h;
}
} // namespace

VolumeHeader parseLegacyVtkHeader(const std::string& text, const std::string& path)
{
  if (text.rfind("# vtk DataFile Version", 0) != 0)
  {
    fail(path, "not a legacy VTK file (it does not start with '# vtk DataFile Version')");
  }
  VolumeHeader h;
  h.streamable = false;
  bool binary = false;
  bool haveDims = false;
  int64_t points = -1;
  size_t at = 0;
  int line = 0;
  while (at < text.size())
  {
    const size_t newline = text.find('\n', at);
    if (newline == std::string::npos)
    {
      break;
    }
    const std::string content = trim(text.substr(at, newline - at));
    at = newline + 1;
    ++line;
    if (line <= 2)
    {
      continue; // the version line, the title
    }
    const std::vector<std::string> w = words(content);
    std::string key = w.empty() ? std::string() : w[0];
    for (char& c : key)
    {
      c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
    if (line == 3)
    {
      if (key != "ASCII" && key != "BINARY")
      {
        fail(path, "the third line must say ASCII or BINARY, not '" + content.substr(0, 40) + "'");
      }
      binary = key == "BINARY";
    }
    else if (w.empty())
    {
      continue;
    }
    else if (key == "DATASET" && (w.size() != 2 || w[1] != "STRUCTURED_POINTS"))
    {
      fail(path, "only DATASET STRUCTURED_POINTS is a volume, not '" + content.substr(0, 40) + "'");
    }
    else if (key == "DIMENSIONS")
    {
      if (w.size() != 4)
      {
        fail(path, "DIMENSIONS needs three numbers");
      }
      h.dims = dimensions(path, "DIMENSIONS", { w[1], w[2], w[3] }, 1, ScalarType::Float64);
      haveDims = true;
    }
    else if ((key == "SPACING" || key == "ASPECT_RATIO") && w.size() == 4)
    {
      h.spacing = triple(reals(w[1] + " " + w[2] + " " + w[3]), h.spacing);
    }
    else if (key == "ORIGIN" && w.size() == 4)
    {
      h.origin = triple(reals(w[1] + " " + w[2] + " " + w[3]), h.origin);
    }
    else if (key == "POINT_DATA" && w.size() == 2)
    {
      points = integer(path, "POINT_DATA", w[1]);
    }
    else if (key == "COLOR_SCALARS")
    {
      // Bytes (as numbers in [0, 1] in text), the voxels right after this line.
      if (w.size() != 3)
      {
        fail(path, "COLOR_SCALARS needs a name and a number of components");
      }
      h.type = ScalarType::UInt8;
      const int64_t c = integer(path, "COLOR_SCALARS components", w[2]);
      if (c < 1 || c > 4)
      {
        fail(path, "COLOR_SCALARS with " + w[2] + " components (legacy VTK allows 1 to 4)");
      }
      h.components = static_cast<int>(c);
      return pointData(h, path, haveDims, points, at, binary);
    }
    else if (key == "SCALARS")
    {
      static const std::map<std::string, ScalarType> types = { { "unsigned_char", ScalarType::UInt8 },
        { "char", ScalarType::Int8 }, { "signed_char", ScalarType::Int8 }, { "unsigned_short", ScalarType::UInt16 },
        { "short", ScalarType::Int16 }, { "unsigned_int", ScalarType::UInt32 }, { "int", ScalarType::Int32 },
        { "float", ScalarType::Float32 }, { "double", ScalarType::Float64 } };
      const auto type = w.size() >= 3 ? types.find(w[2]) : types.end();
      if (type == types.end())
      {
        fail(path, "SCALARS type '" + (w.size() >= 3 ? w[2] : std::string()) +
            "' is not supported (supported: " + supportedTypes(types) + ")");
      }
      h.type = type->second;
      if (w.size() >= 4)
      {
        const int64_t c = integer(path, "SCALARS components", w[3]);
        if (c < 1 || c > 4)
        {
          fail(path, "SCALARS with " + w[3] + " components (legacy VTK allows 1 to 4)");
        }
        h.components = static_cast<int>(c);
      }
      // The LOOKUP_TABLE line, then the voxels.
      const size_t next = text.find('\n', at);
      if (next == std::string::npos || words(text.substr(at, next - at)).empty() ||
        words(text.substr(at, next - at))[0] != "LOOKUP_TABLE")
      {
        fail(path, "SCALARS must be followed by a LOOKUP_TABLE line");
      }
      return pointData(h, path, haveDims, points, next + 1, binary);
    }
  }
  fail(path, "no SCALARS of POINT_DATA found in the header (a structured-points volume has them)");
}

VolumeHeader readVolumeHeader(const std::string& path, VolumeFormat format)
{
  if (const std::string problem = inputFileProblem(path); !problem.empty())
  {
    fail(path, problem);
  }
  std::ifstream in(path, std::ios::binary);
  std::string text(LargestHeader, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<size_t>(in.gcount()));
  const VolumeHeader h = format == VolumeFormat::Nrrd ? parseNrrdHeader(text, path)
    : format == VolumeFormat::LegacyVtk                ? parseLegacyVtkHeader(text, path)
                                                       : parseMetaImageHeader(text, path);
  if (h.dataFile.empty())
  {
    return h;
  }
  std::error_code ec;
  if (!fs::exists(h.dataFile, ec))
  {
    fail(path, "its data file " + h.dataFile + " does not exist");
  }
  if (!fs::is_regular_file(h.dataFile, ec))
  {
    fail(path, "its data file " + h.dataFile + " is not a regular file");
  }
  const uint64_t size = fs::file_size(h.dataFile, ec);
  const uint64_t skip = h.dataOffset > 0 ? static_cast<uint64_t>(h.dataOffset) : 0;
  if (ec || size < skip || size - skip < h.minimumDataBytes())
  {
    fail(path, "the header promises " + std::to_string(h.dims[0]) + " x " + std::to_string(h.dims[1]) + " x " +
        std::to_string(h.dims[2]) + " voxels of " + std::to_string(h.components) + " " + scalarTypeName(h.type) +
        " (" + (h.raw ? std::to_string(h.dataBytes()) + " bytes" : "as text, " + std::to_string(h.minimumDataBytes()) +
        " bytes at least") + " after " + std::to_string(skip) + " bytes of header), but " + h.dataFile + " holds " +
        std::to_string(size) + " bytes: it is truncated, or the header is wrong");
  }
  return h;
}

} // namespace svx
