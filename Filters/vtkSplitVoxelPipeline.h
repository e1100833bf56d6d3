/**
 * @file vtkSplitVoxelPipeline.h
 * @brief Pipeline-information steps that the split-voxel algorithms share.
 */
#ifndef vtkSplitVoxelPipeline_h
#define vtkSplitVoxelPipeline_h

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkStreamingDemandDrivenPipeline.h"

namespace vtkSplitVoxelPipeline
{

/// Asks for the input's whole extent (the algorithms need every voxel's neighbours).
inline void RequestWholeExtent(vtkInformation* inInfo)
{
  int extent[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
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

} // namespace vtkSplitVoxelPipeline

#endif
