/**
 * @file MetaImageHeader.h
 * @brief Reading a MetaImage header, so that an uncompressed .mhd/.mha can be streamed through
 * vtkImageReader: VTK 9.2's vtkMetaImageReader cannot read sub-extents (it writes past its
 * output), which would make a converter hold the whole volume.
 */
#pragma once

#include "vtkImageReader.h"
#include "vtkSmartPointer.h"

#include <string>

namespace svxtool
{

/// A vtkImageReader set up to read the voxels of an uncompressed, single-file, single-channel,
/// axis-aligned 3-D MetaImage, or null when the file is anything else (compressed, a list of
/// slices, rotated, ...), which vtkMetaImageReader then reads whole.
vtkSmartPointer<vtkImageReader> streamingMetaImageReader(const std::string& path);

} // namespace svxtool
