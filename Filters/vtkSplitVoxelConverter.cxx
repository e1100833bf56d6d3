#include "vtkSplitVoxelConverter.h"

#include "vtkSplitVoxelImageData.h"
#include "vtkSplitVoxelPipeline.h"
#include "vtkSplitVoxelScalarTypes.h"

#include "svx/Conversion.h"

#include "vtkDataArray.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <memory>

vtkStandardNewMacro(vtkSplitVoxelConverter);

vtkSplitVoxelConverter::vtkSplitVoxelConverter()
{
  const svx::FitParameters defaults;
  this->BlockSize = defaults.blockSize;
  this->Overlap = defaults.overlap;
  this->SeparationThreshold = defaults.separationThreshold;
  this->IntensityThreshold = defaults.intensityThreshold;
  this->MaxIterations = defaults.maxIterations;
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkSplitVoxelImageData* vtkSplitVoxelConverter::GetOutput()
{
  return vtkSplitVoxelImageData::SafeDownCast(this->GetOutputDataObject(0));
}

vtkTypeBool vtkSplitVoxelConverter::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // vtkImageAlgorithm leaves data-object creation to the executive, which cannot make our class.
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    return this->RequestDataObject(request, inputVector, outputVector);
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

int vtkSplitVoxelConverter::RequestDataObject(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (!vtkSplitVoxelImageData::GetData(outInfo))
  {
    vtkNew<vtkSplitVoxelImageData> output;
    outInfo->Set(vtkDataObject::DATA_OBJECT(), output);
  }
  return 1;
}

int vtkSplitVoxelConverter::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The output starts at index 0: its origin is the input's first voxel.
  vtkSplitVoxelPipeline::SetSampledGeometry(
    inputVector[0]->GetInformationObject(0), outputVector->GetInformationObject(0), 1);
  return 1;
}

int vtkSplitVoxelConverter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Every block's fit needs its neighbours: convert the whole input at once.
  vtkSplitVoxelPipeline::RequestWholeExtent(inputVector[0]->GetInformationObject(0));
  return 1;
}

int vtkSplitVoxelConverter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkSplitVoxelImageData* output = vtkSplitVoxelImageData::GetData(outputVector);
  if (!input || !output)
  {
    vtkErrorMacro("the input must be a vtkImageData");
    return 0;
  }
  vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector);
  if (!scalars)
  {
    // No array chosen (ParaView leaves the name empty before its input has run).
    scalars = input->GetPointData()->GetScalars();
  }
  if (!scalars)
  {
    vtkErrorMacro("the input has no point scalars to convert (set them active, or choose an array with "
                  "SetInputArrayToProcess)");
    return 0;
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("array '" << (scalars->GetName() ? scalars->GetName() : "") << "' has "
                            << scalars->GetNumberOfComponents() << " components; split voxels take one");
    return 0;
  }
  if (input->GetDirectionMatrix() && !input->GetDirectionMatrix()->IsIdentity())
  {
    vtkWarningMacro("the input's direction matrix is ignored: the output is axis-aligned");
  }
  int dims[3];
  input->GetDimensions(dims);
  if (scalars->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    vtkErrorMacro("array '" << scalars->GetName() << "' does not have one value per point");
    return 0;
  }

  svx::FitParameters params;
  params.blockSize = this->BlockSize;
  params.overlap = this->Overlap;
  params.separationThreshold = this->SeparationThreshold;
  params.intensityThreshold = this->IntensityThreshold;
  params.maxIterations = this->MaxIterations;
  svx::TaskOptions options;
  options.threads = this->NumberOfThreads;
  options.progress = [this](double fraction)
  {
    this->UpdateProgress(fraction);
    return !this->GetAbortExecute();
  };
  const svx::VolumeKind kind = this->Kind == LABELS ? svx::VolumeKind::Labels : svx::VolumeKind::Intensity;

  std::shared_ptr<svx::SplitVoxelVolume> volume;
  try
  {
    const bool supported = vtkSplitVoxelScalarTypes::Dispatch(scalars->GetDataType(),
      [&](auto zero)
      {
        using T = decltype(zero);
        const T* values = static_cast<const T*>(scalars->GetVoidPointer(0));
        volume = std::make_shared<svx::SplitVoxelVolume>(
          svx::convertVolume(values, svx::Dims(dims[0], dims[1], dims[2]), kind, params, options));
      });
    if (!supported)
    {
      vtkErrorMacro("scalar type " << scalars->GetDataTypeAsString() << " is not supported (use 8-, 16- or 32-bit "
                                   << "integers, float or double)");
      return 0;
    }
  }
  catch (const svx::Cancelled&)
  {
    return 1;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("conversion failed: " << e.what());
    return 0;
  }
  double spacing[3];
  double origin[3];
  input->GetSpacing(spacing);
  input->GetOrigin(origin);
  const int* extent = input->GetExtent();
  volume->info.spacing = glm::dvec3(spacing[0], spacing[1], spacing[2]);
  volume->info.origin = glm::dvec3(
    origin[0] + extent[0] * spacing[0], origin[1] + extent[2] * spacing[1], origin[2] + extent[4] * spacing[2]);
  output->SetSplitVoxelVolume(volume);
  output->SetScalarsName(scalars->GetName() ? scalars->GetName() : "Scalars");
  return 1;
}

void vtkSplitVoxelConverter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Kind: " << (this->Kind == LABELS ? "labels" : "intensity") << "\n";
  os << indent << "BlockSize: " << this->BlockSize << "\n";
  os << indent << "Overlap: " << this->Overlap << "\n";
  os << indent << "SeparationThreshold: " << this->SeparationThreshold << "\n";
  os << indent << "IntensityThreshold: " << this->IntensityThreshold << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
