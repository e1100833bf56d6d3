#include "GeneratedVolumes.h"

#include "Commands.h"

#include "svx/input/Phantoms.h"

#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>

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

std::string generatedKind(const std::string& name)
{
  return name == "shapes" ? "labels" : "intensity";
}

} // namespace svxtool
