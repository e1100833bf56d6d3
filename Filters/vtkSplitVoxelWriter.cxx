#include "vtkSplitVoxelWriter.h"

#include "vtkSplitVoxelImageData.h"

#include "svx/store/Store.h"
#include "svx/octree/VolumeSource.h"

#include "vtkAlgorithm.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkSplitVoxelWriter);

int vtkSplitVoxelWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkSplitVoxelImageData");
  return 1;
}

void vtkSplitVoxelWriter::WriteData()
{
  auto* input = vtkSplitVoxelImageData::SafeDownCast(this->GetInput());
  if (this->FileName.empty())
  {
    vtkErrorMacro("no file name set");
    return;
  }
  if (!input || !input->HasSplitVoxels())
  {
    vtkErrorMacro("the input holds no split voxels");
    return;
  }
  try
  {
    svx::TaskOptions options;
    options.progress = [this](double fraction)
    {
      this->UpdateProgress(fraction);
      return !this->GetAbortExecute();
    };
    svx::writeStore(this->FileName, *input->GetVolumeSource(), options);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
  }
}

void vtkSplitVoxelWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
