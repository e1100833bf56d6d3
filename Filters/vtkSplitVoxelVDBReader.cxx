#include "vtkSplitVoxelVDBReader.h"

#include "svx/vdb/VdbFile.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <filesystem>

vtkStandardNewMacro(vtkSplitVoxelVDBReader);

/// The grid loaded for a file, name and modification time; reloaded when any changes.
struct vtkSplitVoxelVDBReader::Internals
{
  std::unique_ptr<svx::vdb::VdbGridReader> Grid;
  std::string Key;
};

vtkSplitVoxelVDBReader::vtkSplitVoxelVDBReader()
  : Internal(std::make_unique<Internals>())
{
  this->SetNumberOfInputPorts(0);
}

vtkSplitVoxelVDBReader::~vtkSplitVoxelVDBReader() = default;

int vtkSplitVoxelVDBReader::CanReadFile(const char* fileName)
{
  try
  {
    return fileName && !svx::vdb::listVdbGrids(fileName).empty();
  }
  catch (const std::exception&)
  {
    return 0;
  }
}

int vtkSplitVoxelVDBReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  Internals& in = *this->Internal;
  std::error_code ec;
  const auto modified = std::filesystem::last_write_time(this->FileName, ec).time_since_epoch().count();
  const std::string key = this->FileName + '\n' + this->GridName + '\n' + std::to_string(modified);
  if (!in.Grid || in.Key != key)
  {
    in.Grid.reset();
    try
    {
      if (this->FileName.empty())
      {
        throw svx::vdb::VdbError("no file name set");
      }
      in.Grid = std::make_unique<svx::vdb::VdbGridReader>(this->FileName, this->GridName);
      in.Key = key;
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro(<< e.what());
      return 0;
    }
  }
  const svx::vdb::VdbGridReader& grid = *in.Grid;
  this->GridClass = grid.gridClass();
  this->Background = grid.background();
  const svx::Dims d = grid.dims();
  const int extent[6] = { 0, d.x - 1, 0, d.y - 1, 0, d.z - 1 };
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), grid.origin().x, grid.origin().y, grid.origin().z);
  outInfo->Set(vtkDataObject::SPACING(), grid.spacing().x, grid.spacing().y, grid.spacing().z);
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  vtkDataObject::SetPointDataActiveScalarInfo(
    outInfo, grid.scalarType() == svx::ScalarType::Int32 ? VTK_INT : VTK_FLOAT, 1);
  return 1;
}

int vtkSplitVoxelVDBReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (!this->Internal->Grid)
  {
    return 0;
  }
  const svx::vdb::VdbGridReader& grid = *this->Internal->Grid;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  int extent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  output->SetExtent(extent);
  output->SetOrigin(grid.origin().x, grid.origin().y, grid.origin().z);
  output->SetSpacing(grid.spacing().x, grid.spacing().y, grid.spacing().z);
  vtkSmartPointer<vtkDataArray> values = vtkSmartPointer<vtkDataArray>::Take(
    vtkDataArray::CreateDataArray(grid.scalarType() == svx::ScalarType::Int32 ? VTK_INT : VTK_FLOAT));
  values->SetName(grid.name().c_str());
  const glm::ivec3 lo(extent[0], extent[2], extent[4]), hi(extent[1] + 1, extent[3] + 1, extent[5] + 1);
  if (glm::any(glm::greaterThanEqual(lo, hi)))
  {
    return 1; // an empty extent: nothing to read
  }
  try
  {
    values->SetNumberOfTuples(static_cast<vtkIdType>(svx::voxelCount(hi - lo)));
    grid.readBox(lo, hi, values->GetVoidPointer(0));
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("cannot read " << this->FileName << ": " << e.what());
    return 0;
  }
  output->GetPointData()->SetScalars(values);
  return 1;
}

void vtkSplitVoxelVDBReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "GridName: " << (this->GridName.empty() ? "(the first float grid)" : this->GridName) << "\n";
}
