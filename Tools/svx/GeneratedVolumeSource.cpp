#include "GeneratedVolumeSource.h"

#include "Commands.h"

#include "svx/input/Phantoms.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <sstream>

namespace svxtool
{

vtkStandardNewMacro(GeneratedVolumeSource);

GeneratedVolumeSource::GeneratedVolumeSource()
{
  this->SetNumberOfInputPorts(0);
}

void GeneratedVolumeSource::SetVolume(const std::string& name, const svx::Dims& dims, double noise)
{
  if (name != "shapes" && name != "phantom")
  {
    throw CommandError{ "unknown generated volume '" + name + "' (expected shapes or phantom)" };
  }
  this->Name = name;
  this->Dims = dims;
  this->Noise = noise;
  this->Modified();
}

int GeneratedVolumeSource::RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, this->Dims.x - 1, 0, this->Dims.y - 1, 0, this->Dims.z - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(CAN_PRODUCE_SUB_EXTENT(), 1);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, 1);
  return 1;
}

int GeneratedVolumeSource::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  int extent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  // Whole slices of the asked z range: what the slab makers make.
  const int z0 = std::max(0, extent[4]);
  const int z1 = std::min(this->Dims.z, extent[5] + 1);
  output->SetExtent(0, this->Dims.x - 1, 0, this->Dims.y - 1, z0, z1 - 1);
  vtkNew<vtkUnsignedCharArray> values;
  values->SetName(this->Name == "shapes" ? "labels" : "density");
  values->SetNumberOfTuples(static_cast<vtkIdType>(this->Dims.x) * this->Dims.y * std::max(0, z1 - z0));
  if (z1 > z0)
  {
    if (this->Name == "shapes")
    {
      svx::makeShapesSlab(this->Dims, z0, z1, values->GetPointer(0));
    }
    else
    {
      svx::makeSheppLoganSlab(this->Dims, z0, z1, this->Noise, values->GetPointer(0));
    }
  }
  output->GetPointData()->SetScalars(values);
  return 1;
}

bool parseGeneratedName(const std::string& path, std::string& name, svx::Dims& dims)
{
  const std::string prefix = "generated:";
  if (path.compare(0, prefix.size(), prefix) != 0)
  {
    return false;
  }
  const std::string rest = path.substr(prefix.size());
  const size_t colon = rest.find(':');
  name = rest.substr(0, colon);
  std::istringstream size(colon == std::string::npos ? "" : rest.substr(colon + 1));
  int x = 0, y = 0, z = 0;
  char by = 0;
  size >> x;
  if (size >> by)
  {
    size >> y >> by >> z;
  }
  else
  {
    y = z = x;
  }
  if (x < 1 || y < 1 || z < 1 || x > 65536 || y > 65536 || z > 65536)
  {
    throw CommandError{ path + ": expected generated:shapes:SIZE or generated:phantom:SIZE, SIZE being N or XxYxZ" };
  }
  dims = svx::Dims(x, y, z);
  return true;
}

} // namespace svxtool
