#include "vtkSplitVoxelImageStackReader.h"

#include "vtkSplitVoxelPipeline.h"
#include "vtkSplitVoxelScalarTypes.h"

#include "svx/imageio/ImageStack.h"

#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"

#include <filesystem>

vtkStandardNewMacro(vtkSplitVoxelImageStackReader);

/// The stack opened for a name and the modification times of its folder and file; opened again
/// when any changes (a slice added or removed, a multi-page file rewritten).
struct vtkSplitVoxelImageStackReader::Internals
{
  std::unique_ptr<svx::imageio::ImageStackReader> Stack;
  std::string Key;
};

vtkSplitVoxelImageStackReader::vtkSplitVoxelImageStackReader()
  : Internal(std::make_unique<Internals>())
{
  this->SetNumberOfInputPorts(0);
}

vtkSplitVoxelImageStackReader::~vtkSplitVoxelImageStackReader() = default;

int vtkSplitVoxelImageStackReader::GetNumberOfSlices() const
{
  return this->Internal->Stack ? this->Internal->Stack->dims().z : 0;
}

int vtkSplitVoxelImageStackReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  Internals& in = *this->Internal;
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path name(this->FileName);
  const fs::path folder = fs::is_directory(name, ec) ? name : name.parent_path();
  const auto changed = [&](const fs::path& p) { return fs::last_write_time(p, ec).time_since_epoch().count(); };
  const std::string key = this->FileName + '\n' + std::to_string(changed(folder.empty() ? fs::path(".") : folder)) +
    '\n' + std::to_string(changed(name));
  if (!in.Stack || in.Key != key)
  {
    in.Stack.reset();
    try
    {
      if (this->FileName.empty())
      {
        throw svx::imageio::ImageStackError("no file name set");
      }
      in.Stack = std::make_unique<svx::imageio::ImageStackReader>(this->FileName);
      in.Key = key;
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro(<< e.what());
      return 0;
    }
  }
  const svx::Dims d = in.Stack->dims();
  vtkSplitVoxelPipeline::SetBoxInformation(outputVector->GetInformationObject(0), &d.x, this->DataOrigin,
    this->DataSpacing, vtkSplitVoxelScalarTypes::ToVTK(in.Stack->scalarType()));
  return 1;
}

int vtkSplitVoxelImageStackReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (!this->Internal->Stack)
  {
    return 0;
  }
  const svx::imageio::ImageStackReader& stack = *this->Internal->Stack;
  try
  {
    vtkSplitVoxelPipeline::ReadUpdateExtent(outputVector->GetInformationObject(0),
      vtkSplitVoxelScalarTypes::ToVTK(stack.scalarType()), "Scalars",
      [&](const int lo[3], const int hi[3], void* out)
      { stack.readBox(glm::ivec3(lo[0], lo[1], lo[2]), glm::ivec3(hi[0], hi[1], hi[2]), out); });
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}

void vtkSplitVoxelImageStackReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "DataSpacing: " << this->DataSpacing[0] << " " << this->DataSpacing[1] << " " << this->DataSpacing[2]
     << "\n";
  os << indent << "DataOrigin: " << this->DataOrigin[0] << " " << this->DataOrigin[1] << " " << this->DataOrigin[2]
     << "\n";
}
