#include "GeneratedVolumes.h"

#include "Commands.h"

#include "svx/input/Phantoms.h"

#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace svxtool
{

vtkSmartPointer<vtkImageData> generateVolume(const std::string& name, const svx::Dims& dims, double noise)
{
  std::vector<uint8_t> values;
  if (name == "shapes")
  {
    values = svx::makeShapesScene(dims);
  }
  else if (name == "phantom")
  {
    values = svx::makeSheppLogan(dims, noise);
  }
  else
  {
    throw CommandError{ "unknown generated volume '" + name + "' (expected shapes or phantom)" };
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims.x, dims.y, dims.z);
  vtkNew<vtkUnsignedCharArray> array;
  array->SetName(name == "shapes" ? "labels" : "density");
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  image->GetPointData()->SetScalars(array);
  return image;
}

void streamGeneratedVolume(const std::string& name, const svx::Dims& dims, double noise, const std::string& path)
{
  if (name != "shapes" && name != "phantom")
  {
    throw CommandError{ "unknown generated volume '" + name + "' (expected shapes or phantom)" };
  }
  const std::filesystem::path raw = std::filesystem::path(path).replace_extension(".raw");
  const auto fail = [&](const std::string& what)
  {
    std::error_code ignored;
    std::filesystem::remove(raw, ignored);
    std::filesystem::remove(path, ignored);
    throw CommandError{ "cannot write " + what + " (is the disk full, or the folder read-only?)" };
  };
  {
    std::ofstream out(raw, std::ios::binary);
    if (!out)
    {
      fail(raw.string());
    }
    // Slabs of about 64 MiB.
    const size_t slice = static_cast<size_t>(dims.x) * static_cast<size_t>(dims.y);
    const int slabSlices = static_cast<int>(std::max<size_t>(1, (size_t(64) << 20) / slice));
    std::vector<uint8_t> slab;
    for (int z0 = 0; z0 < dims.z; z0 += slabSlices)
    {
      const int z1 = std::min(dims.z, z0 + slabSlices);
      slab.resize(slice * static_cast<size_t>(z1 - z0));
      if (name == "shapes")
      {
        svx::makeShapesSlab(dims, z0, z1, slab.data());
      }
      else
      {
        svx::makeSheppLoganSlab(dims, z0, z1, noise, slab.data());
      }
      out.write(reinterpret_cast<const char*>(slab.data()), static_cast<std::streamsize>(slab.size()));
      if (!out)
      {
        out.close();
        fail(raw.string());
      }
    }
    out.close();
    if (!out)
    {
      fail(raw.string());
    }
  }
  std::ofstream header(path);
  header << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
            "CompressedData = False\nTransformMatrix = 1 0 0 0 1 0 0 0 1\nOffset = 0 0 0\n"
            "CenterOfRotation = 0 0 0\nElementSpacing = 1 1 1\nDimSize = "
         << dims.x << " " << dims.y << " " << dims.z
         << "\nElementType = MET_UCHAR\nElementDataFile = " << raw.filename().string() << "\n";
  header.close();
  if (!header)
  {
    fail(path);
  }
}

std::string generatedKind(const std::string& name)
{
  return name == "shapes" ? "labels" : "intensity";
}

} // namespace svxtool
