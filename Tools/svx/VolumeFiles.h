/**
 * @file VolumeFiles.h
 * @brief Reading and writing volumes with VTK's readers and writers, chosen by extension, with
 * VTK's error messages turned into CommandError.
 */
#pragma once

#include "vtkImageData.h"
#include "vtkSmartPointer.h"

#include <string>

namespace svxtool
{

/// Routes VTK's error and warning text through svx, so that a failing reader gives one clear
/// message instead of VTK's multi-line report.
void captureVtkMessages();

/// The extensions readVolume takes, for help texts.
const char* volumeExtensions();

/// Reads .vti, .mha/.mhd, .nii/.nii.gz, .nrrd/.nhdr or legacy .vtk image files.
vtkSmartPointer<vtkImageData> readVolume(const std::string& path);

/// Writes .vti, .mha/.mhd or .nii/.nii.gz.
void writeVolume(const std::string& path, vtkImageData* image);

/// Throws CommandError with the VTK error text collected since the last call, if any.
void throwIfVtkFailed(const std::string& what);

} // namespace svxtool
