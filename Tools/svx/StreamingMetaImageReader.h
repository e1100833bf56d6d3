/**
 * @file StreamingMetaImageReader.h
 * @brief Streaming an uncompressed .mhd/.mha through vtkImageReader: VTK 9.2's
 * vtkMetaImageReader cannot read sub-extents (it writes past its output), which would make a
 * converter hold the whole volume.
 */
#pragma once

#include "svx/input/VolumeHeader.h"

#include "vtkImageReader.h"
#include "vtkSmartPointer.h"

namespace svxtool
{

/// A vtkImageReader set up to read the voxels of a checked MetaImage header (svx/VolumeHeader.h)
/// that is streamable: single-file, single-channel, uncompressed and axis-aligned.
vtkSmartPointer<vtkImageReader> streamingMetaImageReader(const svx::VolumeHeader& header);

} // namespace svxtool
