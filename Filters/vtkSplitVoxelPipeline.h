/**
 * @file vtkSplitVoxelPipeline.h
 * @brief Private helpers of the Filters module, not installed: pipeline-information steps that
 * the split-voxel algorithms share.
 */
#ifndef vtkSplitVoxelPipeline_h
#define vtkSplitVoxelPipeline_h

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <utility>

namespace vtkSplitVoxelPipeline
{

/// Asks for the input's whole extent (the algorithms need every voxel's neighbours).
inline void RequestWholeExtent(vtkInformation* inInfo)
{
  int extent[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
}

/// The piece an output is asked for, and of how many: 0 of 1 unless the request says.
inline std::pair<int, int> RequestedPiece(vtkInformation* outInfo)
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  return { outInfo->Has(SDDP::UPDATE_PIECE_NUMBER()) ? outInfo->Get(SDDP::UPDATE_PIECE_NUMBER()) : 0,
    outInfo->Has(SDDP::UPDATE_NUMBER_OF_PIECES()) ? outInfo->Get(SDDP::UPDATE_NUMBER_OF_PIECES()) : 1 };
}

/// The output grid of `rate` samples per input voxel edge, indexed from 0: sample j lies at
/// (j + 0.5) / rate voxels from the first voxel's lower face, so rate 1 is the input grid.
inline void SetSampledGeometry(vtkInformation* inInfo, vtkInformation* outInfo, int rate)
{
  int extent[6];
  double spacing[3] = { 1, 1, 1 };
  double origin[3] = { 0, 0, 0 };
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  if (inInfo->Has(vtkDataObject::SPACING()))
  {
    inInfo->Get(vtkDataObject::SPACING(), spacing);
  }
  if (inInfo->Has(vtkDataObject::ORIGIN()))
  {
    inInfo->Get(vtkDataObject::ORIGIN(), origin);
  }
  int outExtent[6];
  double outSpacing[3];
  double outOrigin[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    const int voxels = extent[2 * axis + 1] - extent[2 * axis] + 1;
    outExtent[2 * axis] = 0;
    outExtent[2 * axis + 1] = voxels * rate - 1;
    outSpacing[axis] = spacing[axis] / rate;
    const double firstVoxel = origin[axis] + extent[2 * axis] * spacing[axis];
    outOrigin[axis] = firstVoxel + (0.5 / rate - 0.5) * spacing[axis];
  }
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), outExtent, 6);
  outInfo->Set(vtkDataObject::SPACING(), outSpacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), outOrigin, 3);
}

/// What a reader of a box of voxels (a VDB grid, an image stack) announces: the whole extent,
/// from 0, its geometry and scalar type, and that it produces any sub-extent.
inline void SetBoxInformation(
  vtkInformation* outInfo, const int dims[3], const double origin[3], const double spacing[3], int vtkType)
{
  const int extent[6] = { 0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, vtkType, 1);
}

/// Fills the output of a box reader with its update extent: scalars of vtkType named `name`,
/// x fastest, that read(lo, hi, pointer) writes for the voxels [lo, hi) (it may throw).
template<class Read>
void ReadUpdateExtent(vtkInformation* outInfo, int vtkType, const char* name, Read&& read)
{
  vtkImageData* output = vtkImageData::GetData(outInfo);
  int extent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  output->SetExtent(extent);
  output->SetOrigin(outInfo->Get(vtkDataObject::ORIGIN()));
  output->SetSpacing(outInfo->Get(vtkDataObject::SPACING()));
  const vtkSmartPointer<vtkDataArray> values =
    vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(vtkType));
  values->SetName(name);
  const int lo[3] = { extent[0], extent[2], extent[4] };
  const int hi[3] = { extent[1] + 1, extent[3] + 1, extent[5] + 1 };
  if (lo[0] < hi[0] && lo[1] < hi[1] && lo[2] < hi[2])
  {
    values->SetNumberOfTuples(vtkIdType(hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]));
    read(lo, hi, values->GetVoidPointer(0));
  }
  output->GetPointData()->SetScalars(values);
}

} // namespace vtkSplitVoxelPipeline

#endif
