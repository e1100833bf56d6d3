#include "vtkSplitVoxelResampler.h"

#include "vtkSplitVoxelImageData.h"
#include "vtkSplitVoxelPipeline.h"
#include "vtkSplitVoxelScalarTypes.h"

#include "svx/encoding/VolumeEncoding.h"
#include "svx/octree/VolumeSource.h"
#include "svx/resample/Resample.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <vector>

vtkStandardNewMacro(vtkSplitVoxelResampler);

int vtkSplitVoxelResampler::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkSplitVoxelImageData");
  return 1;
}

int vtkSplitVoxelResampler::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkSplitVoxelPipeline::SetSampledGeometry(
    inputVector[0]->GetInformationObject(0), outputVector->GetInformationObject(0), this->SamplingRate);
  return 1;
}

int vtkSplitVoxelResampler::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkSplitVoxelPipeline::RequestWholeExtent(inputVector[0]->GetInformationObject(0));
  return 1;
}

int vtkSplitVoxelResampler::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkSplitVoxelImageData* input = vtkSplitVoxelImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (!input || !input->HasSplitVoxels())
  {
    vtkErrorMacro("the input holds no split voxels (connect a vtkSplitVoxelConverter or a split-voxel reader)");
    return 0;
  }
  const svx::VolumeSource& volume = *input->GetVolumeSource();
  const svx::Representation representation = static_cast<svx::Representation>(this->Representation);
  int level = this->Level;
  if (level < 0)
  {
    level = 30;
    for (const svx::LevelSummary& l : volume.levels())
    {
      level = l.representation == representation ? std::min(level, l.level) : level;
    }
  }
  if (!volume.find(representation, level))
  {
    // Say which levels there are: a pyramid missing altogether is a store without baselines.
    int lowest = 30, highest = -1;
    for (const svx::LevelSummary& l : volume.levels())
    {
      if (l.representation == representation)
      {
        lowest = std::min(lowest, l.level);
        highest = std::max(highest, l.level);
      }
    }
    const std::string name = svx::representationName(representation);
    vtkErrorMacro("the volume has no " << name << " level "
                                       << (this->Level < 0 ? std::string("at all") : std::to_string(level))
                                       << (highest >= 0 ? " (its " + name + " levels: " + std::to_string(lowest) +
                                                " to " + std::to_string(highest) + ")"
                                              : representation == svx::Representation::Split
                                              ? std::string()
                                              : std::string(" (convert with Baselines on to build the pyramids)")));
    return 0;
  }
  // Only the requested extent is sampled, so that a view of a region at a high rate is cheap.
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int extent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  output->SetExtent(extent);
  output->SetSpacing(outInfo->Get(vtkDataObject::SPACING()));
  output->SetOrigin(outInfo->Get(vtkDataObject::ORIGIN()));
  const svx::Dims first(extent[0], extent[2], extent[4]);
  const svx::Dims count(extent[1] - extent[0] + 1, extent[3] - extent[2] + 1, extent[5] - extent[4] + 1);
  if (glm::any(glm::lessThan(count, svx::Dims(1))))
  {
    return 1;
  }

  svx::TaskOptions options;
  options.threads = this->NumberOfThreads;
  options.progress = [this](double fraction)
  {
    this->UpdateProgress(0.9 * fraction);
    return !this->GetAbortExecute();
  };
  vtkSmartPointer<vtkDataArray> scalars = vtkSmartPointer<vtkDataArray>::Take(
    vtkDataArray::CreateDataArray(vtkSplitVoxelScalarTypes::ToVTK(volume.info().scalarType)));
  try
  {
    std::vector<uint16_t> codes(svx::voxelCount(count));
    if (representation == svx::Representation::Split)
    {
      svx::resampleRegion(*volume.splitLevel(level), this->SamplingRate, first, count, codes.data(), options);
    }
    else
    {
      svx::resampleRegion(*volume.valueLevel(representation, level), representation, this->SamplingRate, first, count,
        codes.data(), options);
    }
    scalars->SetName(input->GetScalarsName());
    scalars->SetNumberOfTuples(static_cast<vtkIdType>(codes.size()));
    if (scalars->GetNumberOfTuples() != static_cast<vtkIdType>(codes.size()))
    {
      throw std::bad_alloc();
    }
    vtkSplitVoxelScalarTypes::Dispatch(scalars->GetDataType(),
      [&](auto zero)
      {
        using T = decltype(zero);
        svx::decodeCodes(codes.data(), codes.size(), volume.info().codec, static_cast<T*>(scalars->GetVoidPointer(0)));
      });
  }
  catch (const svx::Cancelled&)
  {
    return 1;
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro("an output of " << count.x << " x " << count.y << " x " << count.z
                                  << " samples does not fit in memory; lower the sampling rate or request a "
                                     "smaller extent");
    return 0;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("resampling failed: " << e.what());
    return 0;
  }
  output->GetPointData()->SetScalars(scalars);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSplitVoxelResampler::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SamplingRate: " << this->SamplingRate << "\n";
  os << indent << "Level: " << this->Level << "\n";
  os << indent << "Representation: " << this->Representation << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
