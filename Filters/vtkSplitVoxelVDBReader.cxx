#include "vtkSplitVoxelVDBReader.h"

#include "vtkSplitVoxelPipeline.h"

#include "svx/vdb/VdbFile.h"

#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"

#include <filesystem>

vtkStandardNewMacro(vtkSplitVoxelVDBReader);

namespace
{
int vtkTypeOf(svx::ScalarType type)
{
  return type == svx::ScalarType::Int32 ? VTK_INT : VTK_FLOAT;
}
} // namespace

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
    // Nothing of a grid read before stays once another is asked for (a failed read reports none).
    in.Grid.reset();
    this->GridClass.clear();
    this->Background = 0.0;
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
  const double origin[3] = { grid.origin().x, grid.origin().y, grid.origin().z };
  const double spacing[3] = { grid.spacing().x, grid.spacing().y, grid.spacing().z };
  vtkSplitVoxelPipeline::SetBoxInformation(
    outputVector->GetInformationObject(0), &d.x, origin, spacing, vtkTypeOf(grid.scalarType()));
  return 1;
}

int vtkSplitVoxelVDBReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (!this->Internal->Grid)
  {
    return 0;
  }
  const svx::vdb::VdbGridReader& grid = *this->Internal->Grid;
  try
  {
    vtkSplitVoxelPipeline::ReadUpdateExtent(outputVector->GetInformationObject(0), vtkTypeOf(grid.scalarType()),
      grid.name().c_str(),
      [&](const int lo[3], const int hi[3], void* out)
      { grid.readBox(glm::ivec3(lo[0], lo[1], lo[2]), glm::ivec3(hi[0], hi[1], hi[2]), out); });
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("cannot read " << this->FileName << ": " << e.what());
    return 0;
  }
  return 1;
}

void vtkSplitVoxelVDBReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "GridName: " << (this->GridName.empty() ? "(the first float grid)" : this->GridName) << "\n";
}
