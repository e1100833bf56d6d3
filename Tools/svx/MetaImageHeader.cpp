#include "MetaImageHeader.h"

#include "vtkType.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace svxtool
{

namespace
{
std::string trim(const std::string& s)
{
  const size_t b = s.find_first_not_of(" \t\r");
  const size_t e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

std::vector<double> numbers(const std::string& s)
{
  std::istringstream in(s);
  std::vector<double> out;
  double v = 0.0;
  while (in >> v)
  {
    out.push_back(v);
  }
  return out;
}

int vtkTypeOf(const std::string& element)
{
  static const std::map<std::string, int> types = { { "MET_UCHAR", VTK_UNSIGNED_CHAR }, { "MET_CHAR", VTK_SIGNED_CHAR },
    { "MET_USHORT", VTK_UNSIGNED_SHORT }, { "MET_SHORT", VTK_SHORT }, { "MET_UINT", VTK_UNSIGNED_INT },
    { "MET_INT", VTK_INT }, { "MET_FLOAT", VTK_FLOAT }, { "MET_DOUBLE", VTK_DOUBLE } };
  const auto it = types.find(element);
  return it == types.end() ? VTK_VOID : it->second;
}

bool isTrue(const std::string& value)
{
  return value == "True" || value == "true" || value == "1";
}
} // namespace

vtkSmartPointer<vtkImageReader> streamingMetaImageReader(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::map<std::string, std::string> header;
  std::string line;
  // The header ends with ElementDataFile; in a .mha the voxels follow right after that line.
  while (std::getline(in, line) && header.size() < 200)
  {
    const size_t eq = line.find('=');
    if (eq == std::string::npos)
    {
      return nullptr;
    }
    header[trim(line.substr(0, eq))] = trim(line.substr(eq + 1));
    if (trim(line.substr(0, eq)) == "ElementDataFile")
    {
      break;
    }
  }
  const auto get = [&](const std::string& key)
  {
    const auto it = header.find(key);
    return it == header.end() ? std::string() : it->second;
  };
  const std::vector<double> dims = numbers(get("DimSize"));
  const int type = vtkTypeOf(get("ElementType"));
  const std::string dataFile = get("ElementDataFile");
  const std::string channels = get("ElementNumberOfChannels");
  const std::string transform = get("TransformMatrix");
  if (get("NDims") != "3" || dims.size() != 3 || type == VTK_VOID || dataFile.empty() || dataFile == "LIST" ||
    dataFile.find('%') != std::string::npos || isTrue(get("CompressedData")) ||
    (!channels.empty() && channels != "1") ||
    (!transform.empty() && numbers(transform) != std::vector<double>{ 1, 0, 0, 0, 1, 0, 0, 0, 1 }))
  {
    return nullptr;
  }
  auto reader = vtkSmartPointer<vtkImageReader>::New();
  if (dataFile == "LOCAL")
  {
    reader->SetFileName(path.c_str());
    reader->SetHeaderSize(static_cast<unsigned long>(in.tellg()));
  }
  else
  {
    const std::filesystem::path raw = std::filesystem::path(path).parent_path() / dataFile;
    reader->SetFileName(raw.string().c_str());
    const std::string headerSize = get("HeaderSize");
    if (!headerSize.empty() && headerSize != "0")
    {
      if (headerSize == "-1")
      {
        return nullptr;
      }
      reader->SetHeaderSize(static_cast<unsigned long>(std::stoul(headerSize)));
    }
  }
  reader->SetFileDimensionality(3);
  reader->SetDataScalarType(type);
  reader->SetNumberOfScalarComponents(1);
  reader->SetDataExtent(
    0, static_cast<int>(dims[0]) - 1, 0, static_cast<int>(dims[1]) - 1, 0, static_cast<int>(dims[2]) - 1);
  // MetaImage stores rows bottom-up, as VTK does.
  reader->SetFileLowerLeft(1);
  const std::vector<double> spacing =
    numbers(get("ElementSpacing").empty() ? get("ElementSize") : get("ElementSpacing"));
  if (spacing.size() == 3)
  {
    reader->SetDataSpacing(spacing[0], spacing[1], spacing[2]);
  }
  std::vector<double> origin = numbers(get("Offset"));
  if (origin.empty())
  {
    origin = numbers(get("Origin").empty() ? get("Position") : get("Origin"));
  }
  if (origin.size() == 3)
  {
    reader->SetDataOrigin(origin[0], origin[1], origin[2]);
  }
  const std::string msb =
    get("ElementByteOrderMSB").empty() ? get("BinaryDataByteOrderMSB") : get("ElementByteOrderMSB");
  if (isTrue(msb))
  {
    reader->SetDataByteOrderToBigEndian();
  }
  else
  {
    reader->SetDataByteOrderToLittleEndian();
  }
  reader->GetOutput(); // creates the output port's data object
  return reader;
}

} // namespace svxtool
