#include "vtkSplitVoxelReader.h"

#include "vtkSplitVoxelImageData.h"
#include "vtkSplitVoxelPipeline.h"

#include "svx/store/Store.h"
#include "svx/store/StoreReader.h"
#include "svx/octree/VolumeSource.h"

#include "vtkDemandDrivenPipeline.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"


vtkStandardNewMacro(vtkSplitVoxelReader);

vtkSplitVoxelReader::vtkSplitVoxelReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkSplitVoxelImageData* vtkSplitVoxelReader::GetOutput()
{
  return vtkSplitVoxelImageData::SafeDownCast(this->GetOutputDataObject(0));
}

int vtkSplitVoxelReader::CanReadFile(const char* fileName)
{
  try
  {
    return fileName && svx::looksLikeSqlite(fileName) && svx::readStoreInfo(fileName).schemaVersion > 0;
  }
  catch (const std::exception&)
  {
    return 0;
  }
}

vtkTypeBool vtkSplitVoxelReader::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    vtkInformation* outInfo = outputVector->GetInformationObject(0);
    if (!vtkSplitVoxelImageData::GetData(outInfo))
    {
      vtkNew<vtkSplitVoxelImageData> output;
      outInfo->Set(vtkDataObject::DATA_OBJECT(), output);
    }
    return 1;
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

int vtkSplitVoxelReader::RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (this->FileName.empty())
  {
    vtkErrorMacro("no file name set");
    return 0;
  }
  try
  {
    const svx::StoreInfo info = svx::readStoreInfo(this->FileName);
    this->StoreComplete = info.complete;
    if (!info.complete && !this->ReadIncomplete)
    {
      vtkErrorMacro(<< this->FileName
                    << ": the store is incomplete (its conversion did not finish; run it again "
                       "to resume)");
      return 0;
    }
    const svx::VolumeInfo& v = info.volume;
    vtkInformation* outInfo = outputVector->GetInformationObject(0);
    const int extent[6] = { 0, v.dims.x - 1, 0, v.dims.y - 1, 0, v.dims.z - 1 };
    const double spacing[3] = { v.spacing.x, v.spacing.y, v.spacing.z };
    const double origin[3] = { v.origin.x, v.origin.y, v.origin.z };
    outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
    outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
    outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
    outInfo->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
    return 1;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
}

int vtkSplitVoxelReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkSplitVoxelImageData* output = vtkSplitVoxelImageData::GetData(outputVector);
  try
  {
    std::shared_ptr<const svx::VolumeSource> source = svx::storeSource(this->FileName,
      this->ReadIncomplete ? svx::StoreReader::Incomplete::ReadWhatIsThere : svx::StoreReader::Incomplete::Refuse);
    const auto [piece, pieces] = vtkSplitVoxelPipeline::RequestedPiece(outputVector->GetInformationObject(0));
    output->SetVolumeSource(std::move(source));
    output->SetPieceOfVolume(piece, pieces);
    return 1;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    output->Initialize();
    return 0;
  }
}

void vtkSplitVoxelReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "ReadIncomplete: " << this->ReadIncomplete << "\n";
  os << indent << "StoreComplete: " << this->StoreComplete << "\n";
}
